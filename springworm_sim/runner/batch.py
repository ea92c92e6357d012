"""Many rollouts at once: a job list in, one metrics dict per job out, in the same order.

Each job builds its own scene, controller and ``MjData``, so jobs share nothing and the result
of a job does not depend on what runs beside it: a batch gives the same metrics as running the
jobs one by one (a test checks it). The jobs run on the package's one engine, a Dask cluster
(``runner.engine``): worker processes, which sidestep the GIL for the Python controller, or
threads, which overlap where MuJoCo releases the GIL (inside ``mj_step``).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, TypeVar, overload

import mujoco

from springworm_sim.control.gaits import build_gait
from springworm_sim.control.remote import parse_commands
from springworm_sim.faults import Fault
from springworm_sim.interfaces import Controller
from springworm_sim.params import Params, to_dict, with_overrides
from springworm_sim.runner import engine
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import Scene, build_scene
from springworm_sim.sim import metrics
from springworm_sim.sim.simulation import Trajectory

Metrics = dict[str, Any]
"""A rollout's metrics, as the ``springworm rollout`` JSON holds them."""


@dataclass(frozen=True)
class RolloutJob:
    """One headless rollout: a scene, a gait (or a command stream), a payload, a seed."""

    scene: str = "flat"
    gait: str = "forward"
    duration: float = 45.0
    payload: float = 0.0
    seed: int = 0
    overrides: tuple[str, ...] = ()  # GROUP.FIELD=VALUE, applied over ``params``
    params: Params = field(default_factory=Params)
    commands: tuple[str, ...] = ()  # remote-control lines; replaces ``gait`` when given
    faults: tuple[Fault, ...] = ()  # robot faults (``--fault``), watched by the supervisor
    supervise: bool | None = None  # the fault supervisor on (by default, with faults)


@dataclass(frozen=True)
class RolloutRun:
    """A job's rollout: the trajectory, what it ran on (for videos and phase tables) and its
    metrics."""

    scene: Scene
    controller: Controller
    trajectory: Trajectory
    metrics: Metrics


def run_job(job: RolloutJob) -> Metrics:
    """Simulate one job and return its metrics (the ``springworm rollout`` JSON)."""
    params = with_overrides(job.params, list(job.overrides))
    scene = build_scene(job.scene, params, job.payload)
    controller = (
        parse_commands(list(job.commands), params) if job.commands else build_gait(job.gait, params)
    )
    return run_rollout(job, scene, controller).metrics


def run_rollout(
    job: RolloutJob, scene: Scene, controller: Controller, progress: bool = False
) -> RolloutRun:
    """Drive ``scene`` with ``controller`` (both built from ``job``: ``run_job`` builds them,
    ``springworm rollout`` too, to name its options in errors) for the job's duration and seed;
    the metrics name the job's scene, gait and payload, and the scene's parameters."""
    traj = rollout(
        scene,
        controller,
        job.duration,
        progress=progress,
        seed=job.seed,
        faults=job.faults,
        supervise=job.supervise,
    )
    return RolloutRun(
        scene,
        controller,
        traj,
        {
            "scene": job.scene,
            "gait": "remote" if job.commands else job.gait,
            "seed": job.seed,
            **metrics.summarise(traj, scene.surface, controller.direction, scene.crossing),
            "payload_kg": job.payload,
            "mujoco_version": mujoco.__version__,
            "params": to_dict(scene.params),
        },
    )


def default_workers() -> int:
    """The cores this process may use."""
    return (
        len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    )


Job = TypeVar("Job")
Result = TypeVar("Result")


@overload
def run_batch(
    jobs: Sequence[RolloutJob],
    workers: int | None = None,
    processes: bool = False,
    progress: bool = True,
    *,
    scheduler: str | None = None,
) -> list[Metrics]: ...


@overload
def run_batch(
    jobs: Sequence[Job],
    workers: int | None = None,
    processes: bool = False,
    progress: bool = True,
    *,
    fn: Callable[[Job], Result],
    scheduler: str | None = None,
) -> list[Result]: ...


def run_batch(
    jobs: Sequence[Any],
    workers: int | None = None,
    processes: bool = False,
    progress: bool = True,
    fn: Callable[[Any], Any] = run_job,
    scheduler: str | None = None,
) -> list[Any]:
    """Run ``fn`` (by default ``run_job``) on every job on ``workers`` worker processes (or
    threads) of the local Dask cluster, or on the cluster at ``scheduler``, with a progress
    bar; results come back in the order of ``jobs``."""
    workers = workers or default_workers()
    return list(engine.in_order(jobs, fn, workers, processes, scheduler, progress, "rollout"))
