"""The soak: many short rollouts of random valid inputs on the sweep's engine, to show that the
software never fails where the physics might (``springworm soak``).

Each run is a random locomotion scenario of the bench (a scene, its gait and payload) under a
random seed, shortened, with ``FIELDS_A_RUN`` parameters drawn uniformly within their allowed
ranges (or among their choices). Every run ends one of four ways: ``ok``; ``refused``, the
drawn values together break a rule that each alone keeps (one ``ParamError`` line, as the
command line would print); ``diverged``, the physics blew up and the run says how (a
``SimulationError``); or ``crash``, anything else, a bug. Then the first runs are run again and
must give the same metrics bit for bit, and the dm_env environment is reset many times while
its process's resident memory is read, to show that nothing accumulates.
"""

from __future__ import annotations

import dataclasses
import json
import re
import time
import traceback
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from springworm_sim.benchmarks.registry import REGISTRY
from springworm_sim.benchmarks.suite import run_scenario
from springworm_sim.params import GROUPS, ParamError, Params
from springworm_sim.runner import engine
from springworm_sim.runner.env import SpringWormEnv
from springworm_sim.sim.stability import quiet_warnings
from springworm_sim.sweep.run import scalars
from springworm_sim.sweep.spec import SweepJob

FIELDS_A_RUN = 2  # parameters drawn for each run (the rest at their defaults)
RERUNS = 20  # the first runs, run again: their metrics must match bit for bit
WARM_RESETS = 50  # environment resets before the memory is first read
OUTCOMES = ("ok", "refused", "diverged", "crash")
TIMING = re.compile("wall|real_time")  # metrics that time the machine, not the physics


def drawable_fields() -> list[tuple[str, Any]]:
    """Every parameter with a stated range or choices: (GROUP.FIELD, its metadata and type)."""
    found = []
    for group, cls in GROUPS.items():
        for f in dataclasses.fields(cls):
            meta = f.metadata
            if meta.get("choices") or (meta.get("lo") is not None and meta.get("hi") is not None):
                found.append((f"{group}.{f.name}", (meta, f.type)))
    return found


def _draw(rng: np.random.Generator, meta: dict[str, Any], kind: Any) -> str:
    """A value allowed by one field's metadata, as ``--set`` text."""
    if meta.get("choices"):
        return str(rng.choice(meta["choices"]))
    lo, hi = meta["lo"], meta["hi"]
    if kind in ("int", int):
        return str(int(rng.integers(int(np.ceil(lo)), int(np.floor(hi)) + 1)))
    return repr(float(rng.uniform(lo, hi)))


def soak_jobs(runs: int, seed: int, duration: float) -> list[SweepJob]:
    """``runs`` random jobs, the same for the same ``seed``."""
    rng = np.random.default_rng(seed)
    scenarios = sorted(n for n, s in REGISTRY.items() if s.kind == "rollout")
    fields = drawable_fields()
    jobs = []
    for _ in range(runs):
        picks = rng.choice(len(fields), FIELDS_A_RUN, replace=False)
        values = tuple((fields[i][0], _draw(rng, *fields[i][1])) for i in sorted(picks))
        scenario = str(rng.choice(scenarios))
        jobs.append(SweepJob(scenario, int(rng.integers(2**31)), values, duration))
    return jobs


def soak_run(job: SweepJob) -> dict[str, Any]:
    """One run's row: its inputs, its outcome, the reason if it did not end ``ok``, its wall
    time and its scalar metrics."""
    quiet_warnings()
    start = time.perf_counter()
    metrics: dict[str, Any] = {}
    try:
        scenario, params = job.resolved(Params())
        result = run_scenario(scenario, params=params, seed=job.seed)
        outcome = "diverged" if result.error else "ok"
        reason, metrics = result.error, result.metrics
    except ParamError as exc:
        outcome, reason = "refused", str(exc)
    except Exception:  # the soak's finding: any other failure is a bug, with where it arose
        outcome, reason = "crash", traceback.format_exc(limit=-3)
    return {
        "scenario": job.scenario,
        "seed": job.seed,
        "set": [f"{k}={v}" for k, v in job.values],
        "outcome": outcome,
        "reason": reason or "",
        "wall_time_s": round(time.perf_counter() - start, 3),
        "metrics": scalars(metrics),
    }


def resident_mb() -> float:
    """This process's resident memory (MB), from /proc."""
    pages = int(Path("/proc/self/statm").read_text().split()[1])
    return pages * 4096 / 1e6


def reset_memory(resets: int, progress: bool = False) -> dict[str, float]:
    """Resident memory before and after ``resets`` resets of the flat dm_env environment
    (after ``WARM_RESETS`` to warm it), and the growth per thousand resets."""
    env = SpringWormEnv("flat", time_limit=0.01)
    for _ in range(WARM_RESETS):
        env.reset()
    before = resident_mb()
    for k in range(resets):
        env.reset()
        if progress and (k + 1) % 100 == 0:
            print(f"soak: {k + 1} of {resets} resets, {resident_mb():.1f} MB", flush=True)
    after = resident_mb()
    return {
        "resets": resets,
        "memory_mb_before": round(before, 2),
        "memory_mb_after": round(after, 2),
        "memory_growth_mb_per_1000": round((after - before) / max(resets, 1) * 1000, 3),
    }


def soak(
    runs: int,
    seed: int = 0,
    duration: float = 0.5,
    resets: int = 1000,
    workers: int = 2,
    scheduler: str | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """Every figure of ``springworm soak``: the runs, their outcomes, the reruns and the
    memory over the resets."""
    start = time.perf_counter()
    jobs = soak_jobs(runs, seed, duration)
    rows = list(_run(jobs, workers, scheduler, progress, "run"))
    again = list(_run(jobs[:RERUNS], workers, scheduler, progress, "rerun"))
    identical = [_same(a, r) for a, r in zip(again, rows, strict=False)]
    counts = {o: sum(r["outcome"] == o for r in rows) for o in OUTCOMES}
    summary = {
        "runs": runs,
        "ok": counts["ok"],
        "refused": counts["refused"],
        "diverged": counts["diverged"],
        "crashes": counts["crash"],
        "reruns": len(again),
        "reruns_identical": all(identical),
        "duration_s": duration,
        "seed": seed,
        **reset_memory(resets, progress),
        "wall_s": round(time.perf_counter() - start, 1),
    }
    return {**summary, "rows": rows}


def _same(a: dict[str, Any], b: dict[str, Any]) -> bool:
    """Whether two runs of a job ended alike: outcome, reason and every metric but the timings
    (NaN equal to NaN, as JSON writes both)."""

    def physics(row: dict[str, Any]) -> str:
        kept = {k: v for k, v in row["metrics"].items() if not TIMING.search(k)}
        return json.dumps([row["outcome"], row["reason"], kept], sort_keys=True)

    return physics(a) == physics(b)


def _run(
    jobs: list[SweepJob], workers: int, scheduler: str | None, progress: bool, unit: str
) -> Iterator[dict[str, Any]]:
    return engine.in_order(jobs, soak_run, workers, True, scheduler, progress, unit)


__all__ = ["drawable_fields", "reset_memory", "soak", "soak_jobs", "soak_run"]
