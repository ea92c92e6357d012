"""Running the benchmark suite: every scenario under every seed, in parallel, graded.

``run_suite`` runs the scenarios on a process pool (the Python controller holds the GIL, so
processes, not threads, use the cores), and the suite passes only when every check does. A
scenario whose simulation diverges fails, with the reason, and the suite goes on.
"""

from __future__ import annotations

import dataclasses
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from springworm_sim.benchmarks.registry import Scenario
from springworm_sim.benchmarks.results import (
    CheckResult,
    ScenarioResult,
    SeedVerdict,
    SuiteResult,
)
from springworm_sim.params import ParamError, Params, SimulationError
from springworm_sim.runner.batch import Metrics, run_batch, run_job
from springworm_sim.validate import suite_checks

if TYPE_CHECKING:
    from springworm_sim.mission.run import MissionParams


def mission_metrics(
    scene_spec: str, params: Params, seed: int = 0, mission: MissionParams | None = None
) -> Metrics:
    """Plan the route on the scene, drive it and grade it (the ``springworm mission --scope
    sortie`` JSON)."""
    from springworm_sim.mission.route import plan_route
    from springworm_sim.mission.run import fly, reactor_scene
    from springworm_sim.scenes import build_scene

    scene = reactor_scene(build_scene(scene_spec, params))
    run = fly(scene, plan_route(scene.vessel), mission, progress=False, seed=seed)
    return {**run.metrics, "sorties": 1, "commands": run.traj.info["commands"]}


def inspection_metrics(scene_spec: str, params: Params, seed: int = 0) -> Metrics:
    """The whole inspection of the head, every sortie on every core (the ``springworm mission``
    JSON's grade)."""
    from springworm_sim.mission.campaign import inspect_head

    done = inspect_head(scene_spec, params, progress=False, seed=seed, workers=os.cpu_count() or 1)
    joined = done.campaign.joined
    return {**joined.metrics, "commands": joined.traj.info["commands"]}


def run_scenario(
    scenario: Scenario, quick: bool = False, params: Params | None = None, seed: int = 0
) -> ScenarioResult:
    """Run one scenario under one seed and grade it; a diverging simulation fails the scenario
    (with the reason) rather than raising."""
    params = params or Params()
    start = time.perf_counter()
    try:
        checks, rtf, metrics = _graded_run(scenario, quick, params, seed)
    except SimulationError as exc:
        failed = CheckResult("simulation", None, "stable", False, str(exc))
        return _entry(scenario, (failed,), None, {}, start, seed, error=str(exc))
    return _entry(scenario, checks, rtf, metrics, start, seed)


def _graded_run(
    s: Scenario, quick: bool, params: Params, seed: int
) -> tuple[tuple[CheckResult, ...], float | None, Metrics]:
    """The scenario's checks, real-time factor and metrics (the validation bench has neither
    of the last two)."""
    if s.kind == "validation":
        return tuple(CheckResult.of(c) for c in suite_checks(params)), None, {}
    runner = {"mission": mission_metrics, "inspection": inspection_metrics}.get(s.kind)
    metrics = runner(s.scene, params, seed) if runner else run_job(s.job(quick, params, seed))
    return tuple(t.check(metrics) for t in s.checks), metrics["real_time_factor"], metrics


def _entry(
    s: Scenario,
    checks: tuple[CheckResult, ...],
    rtf: float | None,
    metrics: Metrics,
    start: float,
    seed: int,
    error: str | None = None,
) -> ScenarioResult:
    """A scenario's entry in the suite: passed unless a check failed that is not a known
    physical limit; the headline figure's value (else the first check's)."""
    figure = next((c for c in checks if c.metric == s.figure), checks[0])
    return ScenarioResult(
        name=s.name,
        passed=all(c.passed or c.known_limit for c in checks),
        seed=seed,
        real_time_factor=rtf,
        wall_time_s=time.perf_counter() - start,
        figure=s.figure,
        value=figure.value,
        checks=checks,
        metrics={k: v for k, v in metrics.items() if k != "params"},
        known_failure=s.known_failure,
        error=error,
    )


@dataclass(frozen=True)
class _Task:
    """What a worker process needs to run one scenario."""

    scenario: Scenario
    quick: bool
    params: Params = field(default_factory=Params)
    seed: int = 0


def _run_task(task: _Task) -> ScenarioResult:
    """``run_scenario`` in a worker process."""
    return run_scenario(task.scenario, task.quick, task.params, task.seed)


def run_suite(
    scenarios: Sequence[Scenario],
    quick: bool = False,
    params: Params | None = None,
    workers: int | None = None,
    progress: bool = True,
    seeds: int = 1,
    scheduler: str | None = None,
) -> SuiteResult:
    """Run the scenarios in parallel (longest first, so the pool ends together; on the local Dask
    cluster, or the one at ``scheduler``), each under ``seeds`` seeds (0, 1, ...; the validation
    bench has none): a scenario passes only if it passes under every seed, and its entry shows
    the first seed that fails (else seed 0)."""
    if seeds < 1:
        raise ParamError(f"--seeds {seeds}: must be >= 1")
    params = params or Params()
    start = time.perf_counter()
    order = sorted(
        scenarios, key=lambda s: -(s.quick_duration if quick and s.quick_duration else s.duration)
    )
    tasks = [
        _Task(s, quick, params, seed)
        for s in order
        for seed in range(1 if s.kind == "validation" else seeds)
    ]
    done = run_batch(
        tasks, workers, processes=True, progress=progress, fn=_run_task, scheduler=scheduler
    )
    results = tuple(_merge_seeds([r for r in done if r.name == s.name]) for s in scenarios)
    return SuiteResult(results, time.perf_counter() - start, quick, seeds, params)


def _merge_seeds(runs: list[ScenarioResult]) -> ScenarioResult:
    """One entry for a scenario run under several seeds: the first failing seed's (else seed
    0's), passed only if every seed passed, with each seed's verdict and figure."""
    runs = sorted(runs, key=lambda r: r.seed)
    shown = next((r for r in runs if not r.passed), runs[0])
    return dataclasses.replace(
        shown,
        passed=all(r.passed for r in runs),
        seeds=tuple(SeedVerdict(r.seed, r.passed, r.value) for r in runs),
    )
