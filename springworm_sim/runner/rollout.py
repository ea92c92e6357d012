"""Headless rollouts: a controller drives the simulation for a while; the trajectory comes back.

Rendering never happens here: ``sim.render.render_video`` replays a recorded trajectory afterwards.
"""

from __future__ import annotations

import time
from collections.abc import Sequence

from tqdm import tqdm

from springworm_sim.control.supervisor import Supervisor
from springworm_sim.faults import Fault
from springworm_sim.interfaces import Controller
from springworm_sim.scenes import Scene
from springworm_sim.sim.simulation import SETTLE_S, Simulation, Trajectory


def rollout(
    scene: Scene,
    controller: Controller,
    duration: float,
    progress: bool = True,
    seed: int = 0,
    until_finished: bool = False,
    faults: Sequence[Fault] = (),
    supervise: bool | None = None,
) -> Trajectory:
    """Simulate ``duration`` seconds of gait (after a settle with both claws on), in whole
    control periods, as the environment does; with ``until_finished``, stop ``SETTLE_S`` after
    a finite controller (a command stream) ends, ``duration`` being then the most it may take.

    ``faults`` are put into the physics (``sim.faults``); with ``supervise`` (by default, when
    there are faults) the controller runs under the fault supervisor, which reports what it
    notices in the trajectory's ``info["faults_detected"]`` and adapts."""
    watch = bool(faults) if supervise is None else supervise
    label = f"{scene.name} {controller.name}"
    sim = Simulation(scene, seed, label=label, faults=faults, monitor=watch)
    supervisor = None
    if watch:
        controller = supervisor = Supervisor(controller, scene.params)
    data, every = sim.data, sim.control_every
    period = every * sim.model.opt.timestep
    start = time.perf_counter()
    bar = tqdm(
        total=None if until_finished else round(SETTLE_S + duration),
        unit="sim s",
        disable=not progress,
        desc=f"{scene.name} {controller.name}",
        leave=False,
    )
    sim.settle()
    shown = 0
    k, periods = 0, max(1, round(duration / period))
    while k < periods:
        cmd = controller(data.time, period, sim.sense())
        sim.apply(cmd.reel_angles, cmd.head_on, cmd.tail_on)
        if until_finished and controller.finished:
            periods = min(periods, k + round(SETTLE_S / period))
        sim.advance(every)
        k += 1
        if int(data.time) > shown:
            bar.update(int(data.time) - shown)
            shown = int(data.time)
    bar.close()
    sim.sense()
    sim.record()  # the final state, which comes after the last sample
    traj = sim.trajectory(time.perf_counter() - start, controller)
    if supervisor is not None:
        traj.info["faults_detected"] = supervisor.detected
    return traj
