"""How far the ditch crossing's free claw must lift: the 40 x 50 mm ditch (bench `ditch_40mm`,
60 s) under seeds 0-11 for each lift of `cross-ditch:lift_deg=...`, and wider ditches under the
default lift.

Usage: ``python scripts/ditch.py [--out FILE.md]`` (about 10 minutes on 2 cores); the tables it
writes, and what they show, are in docs/ditch.md.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from springworm_sim.outputs import emit
from springworm_sim.runner.batch import RolloutJob, run_batch

DURATION, SEEDS = 60.0, range(12)
LIFTS = (0, 5, 10, 15, 20, 30)
WIDTHS = (0.05, 0.06, 0.07)


def crossed(m: dict) -> bool:
    return bool(m["crossed"]) and not m["fell"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    lifts = [
        RolloutJob("ditch", f"cross-ditch:lift_deg={lift}", DURATION, seed=seed)
        for lift in LIFTS
        for seed in SEEDS
    ]
    widths = [RolloutJob(f"ditch:width={w}", "cross-ditch", DURATION) for w in WIDTHS]
    results = run_batch([*lifts, *widths], processes=True)
    lines = [
        f"The 40 x 50 mm ditch, {DURATION:.0f} s, seeds {SEEDS[0]}-{SEEDS[-1]}:",
        "",
        "| lift deg | crossed (of 12) | seeds that fail | distance mm, seed 0 | "
        "most slide in a phase mm, worst seed |",
        "|---|---|---|---|---|",
    ]
    for i, lift in enumerate(LIFTS):
        runs = results[i * len(SEEDS) : (i + 1) * len(SEEDS)]
        fails = [str(s) for s, m in zip(SEEDS, runs, strict=True) if not crossed(m)]
        lines.append(
            f"| {lift} | {len(SEEDS) - len(fails)} | {', '.join(fails) or 'none'} | "
            f"{runs[0]['distance_mm']:.0f} | "
            f"{max(m['max_slip_mm'] for m in runs):.1f} |"
        )
    lines += [
        "",
        f"Wider ditches, the default lift, {DURATION:.0f} s, seed 0:",
        "",
        "| width mm | crossed | fell | distance mm |",
        "|---|---|---|---|",
    ]
    for w, m in zip(WIDTHS, results[len(lifts) :], strict=True):
        lines.append(f"| {w * 1e3:.0f} | {m['crossed']} | {m['fell']} | {m['distance_mm']:.0f} |")
    emit("\n".join(lines) + "\n", args.out)


if __name__ == "__main__":
    main()
