"""Do the locomotion figures hold away from the defaults? Other scene sizes, seeds, segments.

Runs each variant of a benchmark row with the batch API and prints a Markdown table of the
row's headline figures against the same thresholds. Usage:
``python scripts/sweeps.py [--workers N] [--out FILE.md]`` (about 7 minutes on 2 cores).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from springworm_sim.benchmarks import REGISTRY
from springworm_sim.outputs import emit
from springworm_sim.runner.batch import RolloutJob, run_batch

# (benchmark row, scene override or None, seed, extra overrides)
VARIANTS: tuple[tuple[str, str | None, int, tuple[str, ...]], ...] = (
    ("flat_forward", None, 1, ()),
    ("flat_forward", None, 2, ()),
    ("flat_forward", None, 0, ("backbone.segments=8",)),
    ("flat_forward", None, 0, ("backbone.segments=14",)),
    ("wall_forward_0.5kg", None, 1, ()),
    ("wall_forward_0.5kg", None, 0, ("backbone.segments=5",)),
    ("wall_forward_0.5kg", None, 0, ("backbone.segments=20",)),
    ("pipe_forward", "pipe:radius=0.25", 0, ()),
    ("pipe_forward", "pipe:radius=0.5", 0, ()),
    ("sphere_forward_1kg", "sphere:radius=1.5", 0, ()),
    ("sphere_forward_1kg", "sphere:radius=3.0", 0, ()),
    ("ditch_40mm", "ditch:depth=0.06", 0, ()),
    ("ditch_40mm", None, 1, ()),
    ("step_20mm", "step:height=0.01", 0, ()),
    ("step_20mm", "step:height=0.03", 0, ()),
    ("step_20mm", "step:height=0.04", 0, ()),
    ("step_20mm", None, 1, ()),
    ("step_20mm", None, 0, ("backbone.segments=14",)),
    ("wall_turn_90", None, 1, ()),
    ("wall_turn_90", None, 0, ("backbone.segments=20",)),
    ("wall_lateral", None, 1, ()),
    ("sphere_forward_1kg", None, 1, ()),
    ("sphere_forward_1kg", None, 0, ("backbone.segments=5",)),
    ("sphere_spin", "sphere:radius=1.5", 0, ()),
    ("sphere_lateral", None, 1, ()),
    ("pipe_turn_45", "pipe:radius=0.5", 0, ()),
)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--workers", type=int)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    jobs = []
    for name, scene, seed, extra in VARIANTS:
        row = REGISTRY[name]
        jobs.append(
            RolloutJob(
                scene or row.scene, row.gait, row.duration, row.payload, seed, row.overrides + extra
            )
        )
    results = run_batch(jobs, args.workers, processes=True)
    lines = ["| row | variant | figures | pass |", "|---|---|---|---|"]
    for (name, scene, seed, extra), job, metrics in zip(VARIANTS, jobs, results, strict=True):
        checks = [t.check(metrics) for t in REGISTRY[name].checks]
        variant = ", ".join(filter(None, [scene, f"seed {seed}" if seed else "", *extra]))
        figures = "; ".join(
            f"{c.metric} {c.value:.4g}" if isinstance(c.value, float) else f"{c.metric} {c.value}"
            for c in checks
        )
        verdict = "yes" if all(c.passed for c in checks) else "**no**"
        lines.append(f"| {name} ({job.duration:g} s) | {variant} | {figures} | {verdict} |")
    text = "\n".join(lines) + "\n"
    emit(text, args.out)


if __name__ == "__main__":
    main()
