"""The article's bench test in simulation: theory (constant curvature) against the simulated spring.

As in the article's Figures 4-7: the tail plate is clamped, the driving cables are pulled by a
prescribed displacement (slowly, quasi-static), and the passive cables are kept taut with a small
force. For each sample the four cable length changes, the driving forces, the bending angle and
the head-plate position are recorded; the theory is what the constant-curvature inverse and
forward kinematics predict from the four measured cable length changes.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import mujoco
import numpy as np
from tqdm import tqdm

from springworm_sim import kinematics
from springworm_sim.outputs import write_json
from springworm_sim.params import GRAVITY, Params, SimulationError
from springworm_sim.robot import build_worm
from springworm_sim.robot.backbone import (
    cable_runs,
    cable_tensions,
    reel_joints,
    spring_stiffness,
)
from springworm_sim.sim.claw_rig import pull_off_force
from springworm_sim.sim.stability import check_stable
from springworm_sim.validate import plots

MIN_ANGLE_DEG = 5.0  # errors are taken over bending angles of 5 degrees and more (article)
SPEED = 0.005  # m/s of cable: slow enough that the spring is quasi-static
SETTLE_S = 2.0  # s, cables held at the passive tension before the drive starts
SAMPLE_S = 0.01  # s between recorded samples


@dataclass(frozen=True)
class BenchTest:
    """One bench experiment: which cables drive, how far, with or without gravity and load."""

    name: str
    driving: tuple[int, ...]
    gravity: bool
    head_load: bool  # the 283 g of claw and motors on the head plate, or the bare plate
    max_displacement: float
    plane: str | None  # "yaw" or "pitch": the plane the signed bending angle is measured in


TESTS = (
    BenchTest("yaw", (1, 2), False, False, 0.030, "yaw"),
    BenchTest("pitch", (1, 4), True, True, 0.040, "pitch"),
    BenchTest("pitch_unloaded", (1, 4), True, False, 0.030, "pitch"),
    BenchTest("axial_24", (2, 4), False, False, 0.030, None),
    BenchTest("axial_all", (1, 2, 3, 4), False, False, 0.030, None),
)


@dataclass(frozen=True)
class BenchRecord:
    """Samples of one bench test; lengths in m, forces in N, angles in rad, in frame O0."""

    test: BenchTest
    time: np.ndarray  # (n,)
    displacement: np.ndarray  # (n,) measured pull of the driving cables
    cable_deltas: np.ndarray  # (n, 4) cable length change from the straight free spring
    tension: np.ndarray  # (n, 4)
    head_pos: np.ndarray  # (n, 3)
    angle: np.ndarray  # (n,) signed bending angle in the test's plane (simulation)
    theory_angle: np.ndarray  # (n,)
    theory_pos: np.ndarray  # (n, 3)

    @property
    def driving_force(self) -> np.ndarray:
        """Sum of the driving cables' tensions (N)."""
        return self.tension[:, [i - 1 for i in self.test.driving]].sum(axis=1)


def signed_angle(z_axis: np.ndarray, plane: str | None) -> np.ndarray:
    """Signed bending angle from the head's z-axis in O0: yaw towards -x0, pitch towards +y0."""
    if plane == "yaw":
        return np.arctan2(-z_axis[..., 0], z_axis[..., 2])
    if plane == "pitch":
        return np.arctan2(z_axis[..., 1], z_axis[..., 2])
    return np.arccos(np.clip(z_axis[..., 2], -1.0, 1.0))


def bench_model(params: Params, test: BenchTest) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Compiled bench specimen at its free length (springs relaxed), gravity on or off."""
    model = build_worm(params, bench=True, head_load=test.head_load).compile()
    if not test.gravity:
        model.opt.gravity[:] = 0.0
    data = mujoco.MjData(model)
    data.qpos[:] = model.qpos_spring  # slides at springref: the unloaded free length
    mujoco.mj_forward(model, data)
    return model, data


def run_bench_test(params: Params, test: BenchTest) -> BenchRecord:
    """Settle under the passive tension, then pull the driving cables at ``SPEED``."""
    model, data = bench_model(params, test)
    bb, cb = params.backbone, params.cables
    r = cb.reel_radius
    drive = np.array([i - 1 for i in test.driving], dtype=int)
    dt = model.opt.timestep
    n_settle = round(SETTLE_S / dt)
    n_drive = round(test.max_displacement / SPEED / dt)
    every = max(1, round(SAMPLE_S / dt))
    servo = model.actuator_gainprm[:4].copy(), model.actuator_biasprm[:4].copy()
    reels = np.array([reel.dofadr[0] for reel in reel_joints(model)])
    motor = model.dof_damping[reels].copy()
    # The rig hangs a weight on every cable while the spring settles, and on the passive ones
    # while the others are driven: a constant reel torque, open loop (a servo chasing the
    # measured length would be a feedback loop as fast as the reel, unstable at 2 ms), on a
    # cable end free of its motor (no motor damping); the servo's damping stays.
    model.actuator_gainprm[:4, 0], model.actuator_biasprm[:4, :2] = 1.0, 0.0
    model.dof_damping[reels] = 0.0
    data.ctrl[:4] = -cb.passive_tension * r
    for _ in range(n_settle):
        mujoco.mj_step(model, data)
    model.actuator_gainprm[drive], model.actuator_biasprm[drive] = (
        servo[0][drive],
        servo[1][drive],
    )
    model.dof_damping[reels[drive]] = motor[drive]
    runs, tensions = cable_runs(model), cable_tensions(model)
    start = runs(data)[drive]
    rows = []
    for step in range(n_drive + 1):
        s = SPEED * step * dt
        data.ctrl[drive] = (start - s - bb.rest_length) / r
        mujoco.mj_step(model, data)
        if step % every == 0:
            rows.append(
                (
                    data.time,
                    runs(data),
                    tensions(data),
                    data.sensor("head_pos").data.copy(),
                    data.sensor("head_quat").data.copy(),
                )
            )
            check_stable(model, data, f"bench test {test.name}, {bb.segments} segments")
    time = np.array([row[0] for row in rows])
    lengths = np.array([row[1] for row in rows])
    quats = np.array([row[4] for row in rows])
    z_axes = np.array([_quat_z_axis(q) for q in quats])
    deltas = lengths - bb.free_length  # cables run face to face: straight free length = l0
    try:
        l, theta, phi = kinematics.cable_deltas_to_arc(
            deltas, a=cb.hole_x, b=cb.hole_y, l0=bb.free_length, tol=0.01
        )
    except ValueError as exc:  # the simulated cables no longer describe an arc
        raise SimulationError(f"bench test {test.name}: {exc}") from exc
    pose = kinematics.arc_to_head_pose(l, theta, phi)
    theory_angle = signed_angle(pose[:, :3, 2], test.plane)
    return BenchRecord(
        test=test,
        time=time,
        displacement=np.mean(start - lengths[:, drive], 1),
        cable_deltas=deltas,
        tension=np.array([row[2] for row in rows]),
        head_pos=np.array([row[3] for row in rows]),
        angle=signed_angle(z_axes, test.plane),
        theory_angle=theory_angle,
        theory_pos=pose[:, :3, 3],
    )


def _quat_z_axis(quat: np.ndarray) -> np.ndarray:
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, quat)
    return mat.reshape(3, 3)[:, 2]


def r_squared(x: np.ndarray, y: np.ndarray) -> float:
    """Coefficient of determination of the least-squares line through (x, y)."""
    slope, intercept = np.polyfit(x, y, 1)
    residual = y - (slope * x + intercept)
    total = np.sum((y - np.mean(y)) ** 2)
    return float(1.0 - np.sum(residual**2) / total) if total > 0 else 0.0


def bending_figures(rec: BenchRecord) -> dict[str, float]:
    """The article's bending figures: linearity, and theory-vs-simulation errors over >= 5 deg."""
    big = np.abs(rec.angle) >= np.radians(MIN_ANGLE_DEG)
    if not np.any(big):
        raise RuntimeError(f"{rec.test.name}: the bending angle never reached {MIN_ANGLE_DEG} deg")
    angle_err = np.abs(rec.theory_angle - rec.angle)[big] / np.abs(rec.angle[big])
    pos_err = np.linalg.norm(rec.theory_pos - rec.head_pos, axis=1)[big]
    return {
        "max_displacement_mm": float(rec.displacement.max() * 1e3),
        "angle_vs_displacement_r2": r_squared(rec.displacement, rec.angle),
        "max_angle_error_pct": float(angle_err.max() * 100.0),
        "max_top_position_error_mm": float(pos_err.max() * 1e3),
    }


def axial_figures(rec: BenchRecord) -> dict[str, float]:
    """Hooke's law: slope of the total driving force against displacement, and its r^2."""
    force = rec.driving_force
    slope = np.polyfit(rec.displacement, force, 1)[0]
    return {
        "stiffness_n_per_m": float(slope),
        "force_vs_displacement_r2": r_squared(rec.displacement, force),
    }


def precompression(rec: BenchRecord) -> float:
    """Pull of cables 1 and 4 (m) at which the loaded head plate is parallel to the tail again."""
    above = np.nonzero(rec.angle >= 0.0)[0]
    if rec.angle[0] >= 0.0 or above.size == 0:
        raise RuntimeError("pitch: the loaded head never came back parallel to the tail plate")
    k = above[0]
    x0, x1, y0, y1 = rec.displacement[k - 1], rec.displacement[k], rec.angle[k - 1], rec.angle[k]
    return float(x0 + (x1 - x0) * (-y0) / (y1 - y0))


def run_all(params: Params, progress: bool = True) -> dict[str, BenchRecord]:
    """Every bench test, by name."""
    tests = tqdm(TESTS, desc="bench tests", unit="test", disable=not progress, leave=False)
    return {test.name: run_bench_test(params, test) for test in tests}


def summarise(records: dict[str, BenchRecord]) -> dict:
    """The figures of ``validation.json``, with exactly the keys the issue names."""
    axial_24, axial_all = axial_figures(records["axial_24"]), axial_figures(records["axial_all"])
    return {
        "yaw": bending_figures(records["yaw"]),
        "pitch": bending_figures(records["pitch"]),
        "axial": {
            "stiffness_n_per_m": axial_all["stiffness_n_per_m"],
            "force_vs_displacement_r2": min(
                axial_24["force_vs_displacement_r2"], axial_all["force_vs_displacement_r2"]
            ),
        },
        "precompression_mm": precompression(records["pitch"]) * 1e3,
    }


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


PITCH = next(t for t in TESTS if t.name == "pitch")
ARTICLE_PRECOMPRESSION = 0.0173  # m, the article's precompression under the 283 g head
ARTICLE_ADSORPTION = 16.0  # N, one claw on the article's 500 mm sphere at 32 V


def calibrate_active_coils(
    params: Params, target: float = ARTICLE_PRECOMPRESSION, tol: float = 1e-5
) -> float:
    """Effective active coils whose simulated precompression is ``target`` (secant method).

    The precompression is close to proportional to the coil count (the spring's compliance is),
    so a few secant steps from the current value converge.
    """

    def measure(coils: float) -> float:
        p = replace(params, backbone=replace(params.backbone, active_coils=coils))
        return precompression(run_bench_test(p, PITCH)) - target

    x0 = params.backbone.active_coils
    f0 = measure(x0)
    x1 = x0 * (1.0 - f0 / (f0 + target))
    for _ in range(8):
        f1 = measure(x1)
        if abs(f1) < tol:
            break
        x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
    return float(x1)


@dataclass(frozen=True)
class Check:
    """One figure against the threshold the article sets for it."""

    figure: str
    value: float
    threshold: str
    passed: bool
    source: str
    known_limit: str = ""  # why physics keeps this figure from its threshold (not a regression)


LOADED_PITCH_LIMIT = (
    "constant curvature cannot follow a cantilever under a 283 g tip load: "
    "P L^2/(12 K) plus the spring's weight (validation_report.md)"
)


def checks(summary: dict) -> list[Check]:
    """The issue's must-show figures: thresholds from the article's theory-vs-experiment errors."""
    out = []
    for plane, angle_limit, article in (("yaw", 6.0, "5.369 %"), ("pitch", 12.0, "11.646 %")):
        fig = summary[plane]
        out += [
            Check(
                f"{plane} r2 (angle vs displacement)",
                fig["angle_vs_displacement_r2"],
                ">= 0.98",
                fig["angle_vs_displacement_r2"] >= 0.98,
                "Fig. 6: linear",
            ),
            Check(
                f"{plane} displacement range (mm)",
                fig["max_displacement_mm"],
                ">= 20",
                fig["max_displacement_mm"] >= 20.0,
                "Fig. 6",
            ),
            Check(
                f"{plane} max angle error (%)",
                fig["max_angle_error_pct"],
                f"<= {angle_limit:g}",
                fig["max_angle_error_pct"] <= angle_limit,
                f"Fig. 6: theory vs exp {article}",
            ),
            Check(
                f"{plane} max head position error (mm)",
                fig["max_top_position_error_mm"],
                "<= 2",
                fig["max_top_position_error_mm"] <= 2.0,
                "Fig. 7: theory vs exp 1.597 / 1.899 mm",
                LOADED_PITCH_LIMIT if plane == "pitch" else "",
            ),
        ]
    ax = summary["axial"]
    out.append(
        Check(
            "axial r2 (force vs displacement)",
            ax["force_vs_displacement_r2"],
            ">= 0.98",
            ax["force_vs_displacement_r2"] >= 0.98,
            "Fig. 5c-d: Hooke",
        )
    )
    pre = summary["precompression_mm"]
    out.append(
        Check("precompression (mm)", pre, "17.3 +- 2", abs(pre - 17.3) <= 2.0, "Fig. 6c: 17.3 mm")
    )
    return out


def adsorption_check(params: Params) -> Check:
    """The claw's simulated pull-off force on the article's 500 mm sphere, against its 16 N
    (within 10 %, our tolerance: the article gives no error), read as a pull along the surface
    at the end plate (``claw_rig.pull_off_force``, docs/claw.md): where the claw, its contacts
    and the force law are checked together."""
    force = pull_off_force(params)
    return Check(
        "claw adsorption on the 500 mm sphere (N)",
        force,
        f"{ARTICLE_ADSORPTION:g} +- 10 %",
        abs(force - ARTICLE_ADSORPTION) <= 0.1 * ARTICLE_ADSORPTION,
        "adsorption test: 16 N at 32 V, pulled along the surface at the plate",
    )


def suite_checks(params: Params, progress: bool = False) -> list[Check]:
    """The validation figures for the benchmark suite: every check of ``checks`` (the loaded
    pitch head position marked as the physical limit it is), the bare-head pitch position,
    which constant curvature must get within the article's 2 mm, and the claw's adsorption."""
    records = run_all(params, progress)
    unloaded = bending_figures(records["pitch_unloaded"])["max_top_position_error_mm"]
    return [
        *checks(summarise(records)),
        Check(
            "pitch (bare head) max head position error (mm)",
            unloaded,
            "<= 2",
            unloaded <= 2.0,
            "Fig. 7: theory vs exp 1.899 mm",
        ),
        adsorption_check(params),
    ]


def load_shape_error(params: Params) -> float:
    """Head position error (m) that constant curvature must make under the 283 g head load.

    A tip load P bends a cantilever with curvature growing linearly towards the clamp, which no
    single arc represents: at small angles the tip lies P L^2 / (12 K) from the arc with the same
    end angle, K the spring's pitch stiffness (N m/rad), whatever the cables add (uniform
    moment). The spring's own weight adds a little more.
    """
    bb = params.backbone
    return params.masses.head * GRAVITY * bb.free_length**2 / (12.0 * spring_stiffness(bb).pitch)


SEGMENT_COUNTS = (10, 20)  # the default and a finer chain: the evidence for the default


def report(summary: dict, params: Params, study: dict[int, dict], adsorption: Check) -> str:
    """Markdown report: every check, the segment-count study and what the figures mean."""
    lines = [
        "# Validation against the article's bench test",
        "",
        "Tail plate clamped, driving cables pulled at 5 mm/s, passive cables held at "
        f"{params.cables.passive_tension:g} N; theory = constant-curvature inverse then "
        "forward kinematics of the four measured cable length changes. Errors are over "
        f"bending angles of {MIN_ANGLE_DEG:g} degrees and more.",
        "",
        "| figure | simulation | threshold | pass | article |",
        "|---|---|---|---|---|",
    ]
    for c in [*checks(summary), adsorption]:
        lines.append(
            f"| {c.figure} | {c.value:.4g} | {c.threshold} | "
            f"{'yes' if c.passed else '**no**'} | {c.source} |"
        )
    lines += [
        "",
        f"Axial stiffness: {summary['axial']['stiffness_n_per_m']:.1f} N/m "
        f"(spring formula: {spring_stiffness(params.backbone).axial:.1f} N/m).",
        "",
    ]
    unloaded = study[params.backbone.segments]["unloaded"]
    lines += [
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
        "",
        "## Segment count",
        "",
        "| segments | yaw angle err % | yaw pos err mm | pitch pos err mm | "
        "unloaded pitch pos err mm | axial N/m | precompression mm |",
        "|---|---|---|---|---|---|---|",
    ]
    for n, entry in study.items():
        sm = entry["summary"]
        lines.append(
            f"| {n} | {sm['yaw']['max_angle_error_pct']:.4f} | "
            f"{sm['yaw']['max_top_position_error_mm']:.3f} | "
            f"{sm['pitch']['max_top_position_error_mm']:.3f} | "
            f"{entry['unloaded']['max_top_position_error_mm']:.3f} | "
            f"{sm['axial']['stiffness_n_per_m']:.1f} | {sm['precompression_mm']:.2f} |"
        )
    lines += [
        "",
        "Plots: `bending_angle.png` (Fig. 6), `top_position.png` (Fig. 7), "
        "`driving_force.png` (Fig. 5); every sample in `validation_curves.csv`.",
        "",
    ]
    return "\n".join(lines)


def run_validation(params: Params, out: Path, progress: bool = True) -> dict:
    """Run the bench tests (and the segment study), write every output into ``out``."""
    counts = tuple(sorted({params.backbone.segments, *SEGMENT_COUNTS}))
    study: dict[int, dict] = {}
    bar = tqdm(total=len(counts) * len(TESTS), desc="validation", unit="test", disable=not progress)
    for n in counts:
        p = replace(params, backbone=replace(params.backbone, segments=n))
        recs = {}
        for test in TESTS:
            bar.set_postfix_str(f"{n} segments, {test.name}")
            recs[test.name] = run_bench_test(p, test)
            bar.update()
        study[n] = {
            "summary": summarise(recs),
            "records": recs,
            "unloaded": bending_figures(recs["pitch_unloaded"]),
        }
    bar.close()
    main = study[params.backbone.segments]
    summary, records = main["summary"], main["records"]
    write_json(out / "validation.json", summary)
    write_curves(records, out / "validation_curves.csv")
    plots.bending_angle(records, summary["precompression_mm"], out / "bending_angle.png")
    errors = {
        name: bending_figures(records[name])["max_top_position_error_mm"]
        for name in ("yaw", "pitch", "pitch_unloaded")
    }
    plots.top_position(records, errors, out / "top_position.png")
    plots.driving_forces(records, out / "driving_force.png")
    adsorption = adsorption_check(params)
    (out / "validation_report.md").write_text(report(summary, params, study, adsorption))
    return summary
