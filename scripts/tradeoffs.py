"""Speed against fidelity for the model options we tried: writes the README's trade-off table.

For each option set: the bare ``mj_step`` cost on the flat crawl (the pipeline's own controls
replayed), the pipeline's real-time factor, the flat crawl's speed and stride, and the [model]
validation figures. Usage: ``python scripts/tradeoffs.py [--duration S] [--out FILE.md]``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from springworm_sim.control.gaits import build_gait
from springworm_sim.params import Params, SimulationError, with_overrides
from springworm_sim.perf import bare_replay
from springworm_sim.scenes import build_scene
from springworm_sim.sim import metrics
from springworm_sim.sim.batch import run_batch
from springworm_sim.sim.rollout import rollout
from springworm_sim.validate import suite_checks

OPTIONS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("default: 10 segments, 1 ms, discrete, Newton, elliptic", ()),
    ("timestep 2 ms", ("sim.timestep=0.002",)),
    ("timestep 5 ms", ("sim.timestep=0.005",)),
    ("integrator implicitfast", ("sim.integrator=implicitfast",)),
    ("solver CG", ("contact.solver=CG",)),
    ("cone pyramidal", ("contact.cone=pyramidal",)),
    ("5 segments", ("backbone.segments=5",)),
    ("20 segments", ("backbone.segments=20",)),
)
FIGURES = ("yaw max head position error (mm)", "pitch (bare head) max head position error (mm)",
           "precompression (mm)")


def measure(option: tuple[str, tuple[str, ...], float]) -> dict:
    """One row: speed and fidelity figures for one option set."""
    label, overrides, duration = option
    params = with_overrides(Params(), list(overrides))
    row: dict = {"option": label}
    try:
        scene = build_scene("flat", params)
        traj = rollout(scene, build_gait("forward", params), duration, progress=False)
        m = metrics.summarise(traj, scene.surface)
        wall, _ = bare_replay(scene.spec.compile(), traj)
        steps = len(traj.controls) * traj.control_every
        row.update(us_per_step=wall / steps * 1e6,
                   bare_rtf=steps * params.sim.timestep / wall,
                   pipeline_rtf=m["real_time_factor"], speed=m["mean_speed_mm_s"],
                   stride=m["stride_mm"], fell=m["fell"])
    except SimulationError:
        row.update(diverged="flat crawl")
    try:
        row.update({c.figure: c.value for c in suite_checks(params)})
    except SimulationError:
        row["diverged"] = ", ".join(filter(None, [row.get("diverged"), "validation bench"]))
    return row


def _cell(row: dict, key: str, fmt: str = ".2f") -> str:
    value = row.get(key)
    if value is None:
        return "diverged" if "diverged" in row else "-"
    return format(value, fmt)


def markdown(rows: list[dict]) -> str:
    head = ("| option | us/step | bare RTF | pipeline RTF | flat speed mm/s | stride mm | "
            "yaw pos err mm | bare pitch pos err mm | precompression mm |")
    lines = [head, "|---" * 9 + "|"]
    for r in rows:
        cells = [_cell(r, "us_per_step", ".0f"), _cell(r, "bare_rtf"), _cell(r, "pipeline_rtf"),
                 _cell(r, "speed"), _cell(r, "stride", ".1f"), _cell(r, FIGURES[0], ".3f"),
                 _cell(r, FIGURES[1], ".3f"), _cell(r, FIGURES[2])]
        lines.append(f"| {r['option']} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=25.0)
    parser.add_argument("--workers", type=int, default=1, help="1 keeps the timings clean")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    rows = run_batch([(label, o, args.duration) for label, o in OPTIONS], args.workers,
                     processes=True, fn=measure)
    text = markdown(rows)
    if args.out:
        args.out.write_text(text)
    print(text, end="")


if __name__ == "__main__":
    main()
