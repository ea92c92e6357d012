"""The validation run and what it writes: ``validation.json``, every sample as CSV, the figures
and a Markdown report with the checks and the segment-count study."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from tqdm import tqdm

from springworm_sim.outputs import write_json
from springworm_sim.params import Params
from springworm_sim.robot.backbone import spring_stiffness
from springworm_sim.validate.checks import Check, adsorption_check, checks, load_shape_error
from springworm_sim.validate.figures import (
    MIN_ANGLE_DEG,
    BendingFigures,
    Summary,
    bending_figures,
    summarise,
)
from springworm_sim.validate.plots import bending_angle, driving_forces, top_position
from springworm_sim.validate.rig import TESTS, BenchRecord, run_bench_test

SEGMENT_COUNTS = (10, 20)  # the default and a finer chain: the evidence for the default


@dataclass(frozen=True)
class SegmentStudy:
    """Every bench test at one segment count, with its figures."""

    records: dict[str, BenchRecord]
    summary: Summary
    unloaded: BendingFigures  # the bare-head pitch test


def segment_study(params: Params, progress: bool = True) -> dict[int, SegmentStudy]:
    """Every bench test at the parameters' segment count and at each of ``SEGMENT_COUNTS``."""
    counts = tuple(sorted({params.backbone.segments, *SEGMENT_COUNTS}))
    study: dict[int, SegmentStudy] = {}
    bar = tqdm(total=len(counts) * len(TESTS), desc="validation", unit="test", disable=not progress)
    for n in counts:
        p = replace(params, backbone=replace(params.backbone, segments=n))
        recs = {}
        for test in TESTS:
            bar.set_postfix_str(f"{n} segments, {test.name}")
            recs[test.name] = run_bench_test(p, test)
            bar.update()
        study[n] = SegmentStudy(recs, summarise(recs), bending_figures(recs["pitch_unloaded"]))
    bar.close()
    return study


def write_curves(records: dict[str, BenchRecord], path: Path) -> None:
    """Every sample of every test as CSV (mm, N, deg)."""
    header = (
        "test,time_s,displacement_mm,dl1_mm,dl2_mm,dl3_mm,dl4_mm,t1_n,t2_n,t3_n,t4_n,"
        "head_x_mm,head_y_mm,head_z_mm,angle_deg,theory_angle_deg,theory_x_mm,"
        "theory_y_mm,theory_z_mm"
    )
    lines = [header]
    for name, rec in records.items():
        cols = np.column_stack(
            [
                rec.time,
                rec.displacement * 1e3,
                rec.cable_deltas * 1e3,
                rec.tension,
                rec.head_pos * 1e3,
                np.degrees(rec.angle),
                np.degrees(rec.theory_angle),
                rec.theory_pos * 1e3,
            ]
        )
        lines += [name + "," + ",".join(f"{v:.6g}" for v in row) for row in cols]
    path.write_text("\n".join(lines) + "\n")


def report(
    summary: Summary, params: Params, study: dict[int, SegmentStudy], adsorption: Check
) -> str:
    """Markdown report: every check, the segment-count study and what the figures mean."""
    lines = [
        "# Validation against the article's bench test",
        "",
        "Tail plate clamped, driving cables pulled at 5 mm/s, passive cables held at "
        f"{params.cables.passive_tension:g} N; theory = constant-curvature inverse then "
        "forward kinematics of the four measured cable length changes. Errors are over "
        f"bending angles of {MIN_ANGLE_DEG:g} degrees and more.",
        "",
        *_checks_table([*checks(summary), adsorption]),
        "",
        f"Axial stiffness: {summary['axial']['stiffness_n_per_m']:.1f} N/m "
        f"(spring formula: {spring_stiffness(params.backbone).axial:.1f} N/m).",
        "",
        *_loaded_pitch(params, study[params.backbone.segments].unloaded),
        "",
        *_segment_table(study),
        "",
        "Plots: `bending_angle.png` (Fig. 6), `top_position.png` (Fig. 7), "
        "`driving_force.png` (Fig. 5); every sample in `validation_curves.csv`.",
        "",
    ]
    return "\n".join(lines)


def _checks_table(results: list[Check]) -> list[str]:
    """Every check as a row of a Markdown table."""
    lines = [
        "| figure | simulation | threshold | pass | article |",
        "|---|---|---|---|---|",
    ]
    for c in results:
        lines.append(
            f"| {c.figure} | {c.value:.4g} | {c.threshold} | "
            f"{'yes' if c.passed else '**no**'} | {c.source} |"
        )
    return lines


def _loaded_pitch(params: Params, unloaded: BendingFigures) -> list[str]:
    """Why the loaded pitch misses the article's head position error, and the bare head that
    meets it."""
    return [
        "## Pitch under the 283 g head load",
        "",
        "The head position error in pitch is set by physics, not by the chain: a tip load bends "
        "the spring with a curvature that grows linearly towards the clamp, and no single arc "
        "follows it. For small angles the head lies P L^2 / (12 K) = "
        f"{load_shape_error(params) * 1e3:.1f} mm from the constant-curvature arc with the same "
        "end angle (P the 2.78 N load, L the free length, K the spring's pitch stiffness); the "
        "spring's own weight adds a little. The cables cannot remove it: a cable at a fixed "
        "offset adds a uniform moment. The error converges with the segment count (below) to "
        "this value. With the bare head plate (gravity on the spring alone, which is how the "
        "article's FEM ran its pitch test) the same bench gives "
        f"{unloaded['max_top_position_error_mm']:.2f} mm "
        f"(angle error {unloaded['max_angle_error_pct']:.3f} %, r2 "
        f"{unloaded['angle_vs_displacement_r2']:.5f}). The bending angle itself is exact in "
        "both: a cable's length change integrates the curvature, whatever its distribution.",
    ]


def _segment_table(study: dict[int, SegmentStudy]) -> list[str]:
    """The segment-count study as a Markdown section."""
    lines = [
        "## Segment count",
        "",
        "| segments | yaw angle err % | yaw pos err mm | pitch pos err mm | "
        "unloaded pitch pos err mm | axial N/m | precompression mm |",
        "|---|---|---|---|---|---|---|",
    ]
    for n, entry in study.items():
        sm = entry.summary
        lines.append(
            f"| {n} | {sm['yaw']['max_angle_error_pct']:.4f} | "
            f"{sm['yaw']['max_top_position_error_mm']:.3f} | "
            f"{sm['pitch']['max_top_position_error_mm']:.3f} | "
            f"{entry.unloaded['max_top_position_error_mm']:.3f} | "
            f"{sm['axial']['stiffness_n_per_m']:.1f} | {sm['precompression_mm']:.2f} |"
        )
    return lines


def write_plots(records: dict[str, BenchRecord], summary: Summary, out: Path) -> None:
    """The article's Figs. 5-7 from the bench records, as PNG files in ``out``."""
    bending_angle(records, summary["precompression_mm"], out / "bending_angle.png")
    errors = {
        name: bending_figures(records[name])["max_top_position_error_mm"]
        for name in ("yaw", "pitch", "pitch_unloaded")
    }
    top_position(records, errors, out / "top_position.png")
    driving_forces(records, out / "driving_force.png")


def run_validation(params: Params, out: Path, progress: bool = True) -> Summary:
    """Run the bench tests (and the segment study), write every output into ``out``."""
    study = segment_study(params, progress)
    main = study[params.backbone.segments]
    summary, records = main.summary, main.records
    write_json(out / "validation.json", summary)
    write_curves(records, out / "validation_curves.csv")
    write_plots(records, summary, out)
    adsorption = adsorption_check(params)
    (out / "validation_report.md").write_text(report(summary, params, study, adsorption))
    return summary
