"""Running a sweep: every job not yet stored, on the package's Dask engine (a local cluster,
or the one at ``scheduler``), each row stored as it finishes; then the summary and the plot.

A job that diverges or raises is stored with its reason and the sweep goes on; a job's result
does not depend on where or beside what it ran, so a sweep on a cluster gives the results of
its jobs run one by one.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from springworm_sim.benchmarks.registry import REGISTRY
from springworm_sim.benchmarks.suite import run_scenario
from springworm_sim.outputs import write_json, write_together
from springworm_sim.params import Params
from springworm_sim.runner import engine
from springworm_sim.runner.batch import default_workers
from springworm_sim.sim.stability import quiet_warnings
from springworm_sim.sweep.plot import plot_sweep
from springworm_sim.sweep.spec import SweepJob, SweepSpec
from springworm_sim.sweep.store import Row, Store, number

SUMMARY, PLOT = "summary.json", "sweep.png"
RESERVED = ("job", "scenario", "seed", "passed", "error", "wall_time_s")  # a row's own columns


@dataclass(frozen=True)
class Task:
    """What a worker needs to run one job."""

    job: SweepJob
    base: Params


def run_task(task: Task) -> Row:
    """One job's row: its inputs, whether it passed, its failure (if it diverged or raised),
    its wall time and its scalar metrics."""
    quiet_warnings()
    start = time.perf_counter()
    try:
        scenario, params = task.job.resolved(task.base)
        result = run_scenario(scenario, params=params, seed=task.job.seed)
        metrics, passed, error = result.metrics, result.passed, result.error or ""
    except Exception as exc:  # any failure is the job's result; the sweep goes on
        metrics, passed, error = {}, False, f"{type(exc).__name__}: {exc}"
    return {
        **task.job.inputs(),
        "passed": passed,
        "error": error,
        "wall_time_s": round(time.perf_counter() - start, 3),
        **scalars(metrics),
    }


def scalars(metrics: Mapping[str, Any]) -> dict[str, Any]:
    """The metrics a table cell can hold (numbers, words, yes/no), less the row's own."""
    return {
        k: float(v) if isinstance(v, np.floating) else v
        for k, v in metrics.items()
        if k not in RESERVED and (v is None or isinstance(v, str | bool | int | float))
    }


def run_sweep(
    spec: SweepSpec,
    out: Path,
    base: Params,
    scheduler: str | None = None,
    workers: int | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """Run every job of ``spec`` that ``out`` does not hold yet; write the summary and the
    plot; return the summary."""
    start = time.perf_counter()
    store = Store(out)
    jobs = spec.jobs()
    done = store.done()
    todo = [Task(j, base) for j in jobs if j.id not in done]
    workers = workers or default_workers()
    if progress:
        print(f"sweep: {len(jobs)} jobs, {len(jobs) - len(todo)} stored, {len(todo)} to run")
    for _, row in engine.as_done(todo, run_task, workers, True, scheduler, progress, "job"):
        store.add(row)
    store.order([j.id for j in jobs])
    summary = summarise(spec, jobs, store, time.perf_counter() - start, scheduler or "local")
    write_together(
        [
            (out / SUMMARY, lambda p: write_json(p, summary)),
            (out / PLOT, lambda p: plot_sweep(spec, store.rows, p)),
        ]
    )
    return summary


def summarise(
    spec: SweepSpec, jobs: list[SweepJob], store: Store, elapsed: float, cluster: str
) -> dict[str, Any]:
    """The sweep at a glance: its jobs, failures, passes and each point's figure over seeds."""
    ids = {j.id for j in jobs}
    rows = [r for r in store.rows if r["job"] in ids]
    return {
        "scenarios": list(spec.scenarios),
        "figures": {s: REGISTRY[s].figure for s in spec.scenarios},
        "keys": list(spec.keys),
        "seeds": list(spec.seeds),
        "jobs": len(jobs),
        "done": len(rows),
        "failed": sum(bool(r["error"]) for r in rows),
        "passed": sum(r["passed"] == "True" for r in rows),
        "job_wall_time_s": round(sum(number(r["wall_time_s"]) or 0.0 for r in rows), 3),
        "elapsed_s": round(elapsed, 3),
        "cluster": cluster,
        "points": _points(spec, rows),
    }


def _points(spec: SweepSpec, rows: list[dict[str, str]]) -> list[dict[str, Any]]:
    """Each scenario and point, its figure's mean, least and most over its seeds, and how many
    of them passed."""
    groups: dict[tuple[str, ...], list[dict[str, str]]] = {}
    for r in rows:
        groups.setdefault((r["scenario"], *(r[k] for k in spec.keys)), []).append(r)
    points = []
    for (scenario, *values), group in groups.items():
        figure = REGISTRY[scenario].figure
        got = [v for v in (number(r.get(figure, "")) for r in group) if v is not None]
        points.append(
            {
                "scenario": scenario,
                **{
                    k: number(v) if number(v) is not None else v
                    for k, v in zip(spec.keys, values, strict=True)
                },
                "runs": len(group),
                "passed": sum(r["passed"] == "True" for r in group),
                figure: {
                    "mean": float(np.mean(got)) if got else None,
                    "min": min(got, default=None),
                    "max": max(got, default=None),
                },
            }
        )
    return points
