"""Speed against fidelity for the model options we tried: writes the README's trade-off table.

For each option set: the bare ``mj_step`` cost on the flat crawl (the pipeline's own controls
replayed, ``--passes`` times, the options interleaved so that the machine's drift falls on all of
them alike: the median and the range), the pipeline's real-time factor, the flat crawl's speed
and stride, and the [model] validation figures; with ``--suite``, also how many scenarios of
``springworm bench --quick`` pass under the option (the real fidelity check: the flat crawl
survives options that lose the climbs). Usage:
``python scripts/tradeoffs.py [--duration S] [--passes N] [--suite] [--out FILE.md]``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from tqdm import tqdm

from springworm_sim.benchmarks import SCENARIOS, run_suite
from springworm_sim.benchmarks.perf import bare_replay
from springworm_sim.control.gaits import build_gait
from springworm_sim.outputs import emit
from springworm_sim.params import Params, SimulationError, with_overrides
from springworm_sim.runner.batch import run_batch
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import build_scene
from springworm_sim.sim import metrics
from springworm_sim.sim.simulation import Trajectory
from springworm_sim.validate import suite_checks

OPTIONS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("default: 10 segments, 1 ms, 4 ms contacts, discrete, Newton, elliptic", ()),
    (
        "timestep 1.5 ms, 4.5 ms contacts, reel damping 100 N s/m",
        ("sim.timestep=0.0015", "contact.timeconst=0.0045", "cables.reel_damping=100"),
    ),
    (
        "timestep 2 ms, 6 ms contacts, reel damping 100 N s/m",
        ("sim.timestep=0.002", "contact.timeconst=0.006", "cables.reel_damping=100"),
    ),
    (
        "timestep 3 ms, 9 ms contacts, reel damping 100 N s/m",
        ("sim.timestep=0.003", "contact.timeconst=0.009", "cables.reel_damping=100"),
    ),
    (
        "timestep 5 ms, 15 ms contacts, reel damping 100 N s/m",
        ("sim.timestep=0.005", "contact.timeconst=0.015", "cables.reel_damping=100"),
    ),
    ("the real motor's damping, 1900 N s/m", ("cables.reel_damping=1900",)),
    ("integrator implicitfast", ("sim.integrator=implicitfast",)),
    (
        "integrator implicitfast, reel armature 0.1 kg",
        ("sim.integrator=implicitfast", "cables.reel_armature=0.1"),
    ),
    ("solver CG", ("contact.solver=CG",)),
    ("cone pyramidal", ("contact.cone=pyramidal",)),
    ("1 contact pad per magnet", ("claws.pads_per_magnet=1",)),
    (
        "1 pad per magnet, timestep 2 ms, 6 ms contacts",
        ("claws.pads_per_magnet=1", "sim.timestep=0.002", "contact.timeconst=0.006"),
    ),
    ("5 segments", ("backbone.segments=5",)),
    ("20 segments", ("backbone.segments=20",)),
)
FIGURES = (
    "yaw max head position error (mm)",
    "pitch (bare head) max head position error (mm)",
    "precompression (mm)",
)


def measure(option: tuple[str, tuple[str, ...], float]) -> tuple[dict, Trajectory | None]:
    """One row: the flat crawl's and the validation's figures for one option set, and the
    crawl's trajectory (for the timed replays; None if it diverged)."""
    label, overrides, duration = option
    params = with_overrides(Params(), list(overrides))
    row: dict = {"option": label}
    traj = None
    try:
        scene = build_scene("flat", params)
        traj = rollout(scene, build_gait("forward", params), duration, progress=False)
        m = metrics.summarise(traj, scene.surface)
        row.update(
            pipeline_rtf=m["real_time_factor"],
            speed=m["mean_speed_mm_s"],
            stride=m["stride_mm"],
            fell=m["fell"],
        )
    except SimulationError:
        row.update(diverged="flat crawl")
    try:
        row.update({c.figure: c.value for c in suite_checks(params)})
    except SimulationError:
        row["diverged"] = ", ".join(filter(None, [row.get("diverged"), "validation bench"]))
    return row, traj


def time_replays(rows: list[dict], trajs: list[Trajectory | None], passes: int) -> None:
    """Add each option's bare step cost to its row: ``passes`` replays of its crawl's controls
    in one process, one option after another in each pass; the median, and the range."""
    models = [
        None if t is None else build_scene("flat", with_overrides(Params(), list(o))).spec.compile()
        for (_, o), t in zip(OPTIONS, trajs, strict=True)
    ]
    us: list[list[float]] = [[] for _ in rows]
    with tqdm(
        total=passes * sum(t is not None for t in trajs), desc="timed replays", unit="replay"
    ) as bar:
        for _ in range(passes):
            for k, (model, traj) in enumerate(zip(models, trajs, strict=True)):
                if traj is None:
                    continue
                wall, _ = bare_replay(model, traj)
                us[k].append(wall / (len(traj.controls) * traj.control_every) * 1e6)
                bar.update()
    for row, samples, model in zip(rows, us, models, strict=True):
        if samples:
            row.update(
                us_per_step=float(np.median(samples)),
                us_min=min(samples),
                us_max=max(samples),
                bare_rtf=1e6 * model.opt.timestep / float(np.median(samples)),
            )


def _cell(row: dict, key: str, fmt: str = ".2f") -> str:
    value = row.get(key)
    if value is None:
        return "diverged" if "diverged" in row else "-"
    return format(value, fmt)


def quick_suite(overrides: tuple[str, ...]) -> dict:
    """How many scenarios of the quick suite pass under the option, and which fail."""
    suite = run_suite(SCENARIOS, quick=True, params=with_overrides(Params(), list(overrides)))
    failed = [r.name for r in suite.scenarios if not r.passed]
    return {
        "suite": f"{len(suite.scenarios) - len(failed)}/{len(suite.scenarios)}",
        "suite_failed": failed,
    }


def markdown(rows: list[dict]) -> str:
    """The trade-off table, then (with the suite) which scenarios each option fails."""
    suite = any("suite" in r for r in rows)
    head = (
        "| option | us/step (range) | bare RTF | pipeline RTF | flat speed mm/s | stride mm | "
        "yaw pos err mm | bare pitch pos err mm | precompression mm |"
        + (" quick suite passes |" if suite else "")
    )
    lines = [head, "|---" * (9 + suite) + "|"]
    for r in rows:
        spread = f" ({r['us_min']:.0f}-{r['us_max']:.0f})" if "us_min" in r else ""
        cells = [
            _cell(r, "us_per_step", ".0f") + spread,
            _cell(r, "bare_rtf"),
            _cell(r, "pipeline_rtf"),
            _cell(r, "speed"),
            _cell(r, "stride", ".1f"),
            _cell(r, FIGURES[0], ".3f"),
            _cell(r, FIGURES[1], ".3f"),
            _cell(r, FIGURES[2]),
        ]
        cells += [r.get("suite", "-")] if suite else []
        lines.append(f"| {r['option']} | " + " | ".join(cells) + " |")
    if suite:
        lines += ["", "Quick-suite scenarios that fail under each option:", ""]
        lines += [
            f"- {r['option']}: {', '.join(r.get('suite_failed', [])) or 'none'}" for r in rows
        ]
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--duration", type=float, default=25.0)
    parser.add_argument(
        "--workers",
        type=int,
        default=1,
        help="processes for the crawls and the validation (the timed replays run in this one)",
    )
    parser.add_argument("--passes", type=int, default=5, help="timed replays of each option")
    parser.add_argument(
        "--suite",
        action="store_true",
        help="also run the quick benchmark suite under each option (on every core)",
    )
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    results = run_batch(
        [(label, o, args.duration) for label, o in OPTIONS],
        args.workers,
        processes=True,
        fn=measure,
    )
    rows, trajs = [r for r, _ in results], [t for _, t in results]
    time_replays(rows, trajs, args.passes)
    if args.suite:
        for row, (_, overrides) in zip(rows, OPTIONS, strict=True):
            row.update(quick_suite(overrides))
            print(f"{row['option']}: quick suite {row['suite']}", flush=True)
    text = markdown(rows)
    emit(text, args.out)


if __name__ == "__main__":
    main()
