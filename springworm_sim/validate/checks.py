"""The validation's pass/fail checks: each figure against the threshold the article sets for it.

The thresholds come from the article's own theory-vs-experiment errors (Figs. 5-7) and its
adsorption test; where physics keeps a figure from its threshold, the check says so
(``known_limit``), so that it reads as the limit it is, not as a regression.
"""

from __future__ import annotations

from dataclasses import dataclass

from springworm_sim.params import GRAVITY, Params
from springworm_sim.robot.backbone import spring_stiffness
from springworm_sim.sim.claw_rig import pull_off_force
from springworm_sim.validate.figures import BendingFigures, Summary, bending_figures, summarise
from springworm_sim.validate.rig import run_all

ARTICLE_PRECOMPRESSION = 0.0173  # m, the article's precompression under the 283 g head (Fig. 6c)
PRECOMPRESSION_TOLERANCE_MM = 2.0  # ours: the article gives no error
ARTICLE_ADSORPTION = 16.0  # N, one claw on the article's 500 mm sphere at 32 V
ADSORPTION_TOLERANCE = 0.1  # relative, ours: the article gives no error
MIN_R2 = 0.98  # the article's "linear" (Figs. 5c-d, 6)
MIN_RANGE_MM = 20.0  # driving displacement the article's bending tests span (Fig. 6)
MAX_HEAD_ERROR_MM = 2.0  # above the article's theory-vs-experiment 1.597 / 1.899 mm (Fig. 7)

LOADED_PITCH_LIMIT = (
    "constant curvature cannot follow a cantilever under a 283 g tip load: "
    "P L^2/(12 K) plus the spring's weight (validation_report.md)"
)


@dataclass(frozen=True)
class Check:
    """One figure against the threshold the article sets for it."""

    figure: str
    value: float
    threshold: str
    passed: bool
    source: str
    known_limit: str = ""  # why physics keeps this figure from its threshold (not a regression)


def _at_least(figure: str, value: float, limit: float, source: str) -> Check:
    """A figure that must reach ``limit``."""
    return Check(figure, value, f">= {limit:g}", value >= limit, source)


def _at_most(figure: str, value: float, limit: float, source: str, known_limit: str = "") -> Check:
    """A figure that must stay within ``limit``."""
    return Check(figure, value, f"<= {limit:g}", value <= limit, source, known_limit)


def checks(summary: Summary) -> list[Check]:
    """The issue's must-show figures: thresholds from the article's theory-vs-experiment errors."""
    return [
        *_bending_checks("yaw", summary["yaw"], 6.0, "5.369 %"),
        *_bending_checks("pitch", summary["pitch"], 12.0, "11.646 %"),
        _at_least(
            "axial r2 (force vs displacement)",
            summary["axial"]["force_vs_displacement_r2"],
            MIN_R2,
            "Fig. 5c-d: Hooke",
        ),
        _precompression_check(summary["precompression_mm"]),
    ]


def _bending_checks(
    plane: str, fig: BendingFigures, angle_limit: float, article: str
) -> list[Check]:
    """A bending test's checks; ``angle_limit`` (%) is above the article's angle error,
    ``article``. The loaded pitch's head position carries its physical limit."""
    return [
        _at_least(
            f"{plane} r2 (angle vs displacement)",
            fig["angle_vs_displacement_r2"],
            MIN_R2,
            "Fig. 6: linear",
        ),
        _at_least(
            f"{plane} displacement range (mm)", fig["max_displacement_mm"], MIN_RANGE_MM, "Fig. 6"
        ),
        _at_most(
            f"{plane} max angle error (%)",
            fig["max_angle_error_pct"],
            angle_limit,
            f"Fig. 6: theory vs exp {article}",
        ),
        _at_most(
            f"{plane} max head position error (mm)",
            fig["max_top_position_error_mm"],
            MAX_HEAD_ERROR_MM,
            "Fig. 7: theory vs exp 1.597 / 1.899 mm",
            LOADED_PITCH_LIMIT if plane == "pitch" else "",
        ),
    ]


def _precompression_check(precompression_mm: float) -> Check:
    """The pull that levels the loaded head, against the article's (Fig. 6c)."""
    article_mm = ARTICLE_PRECOMPRESSION * 1e3
    return Check(
        "precompression (mm)",
        precompression_mm,
        f"{article_mm:g} +- {PRECOMPRESSION_TOLERANCE_MM:g}",
        abs(precompression_mm - article_mm) <= PRECOMPRESSION_TOLERANCE_MM,
        f"Fig. 6c: {article_mm:g} mm",
    )


def adsorption_check(params: Params) -> Check:
    """The claw's simulated pull-off force on the article's 500 mm sphere, against its 16 N
    (within 10 %, our tolerance: the article gives no error), read as a pull along the surface
    at the end plate (``claw_rig.pull_off_force``, docs/claw.md): where the claw, its contacts
    and the force law are checked together."""
    force = pull_off_force(params)
    return Check(
        "claw adsorption on the 500 mm sphere (N)",
        force,
        f"{ARTICLE_ADSORPTION:g} +- {ADSORPTION_TOLERANCE * 100:g} %",
        abs(force - ARTICLE_ADSORPTION) <= ADSORPTION_TOLERANCE * ARTICLE_ADSORPTION,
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
        _at_most(
            "pitch (bare head) max head position error (mm)",
            unloaded,
            MAX_HEAD_ERROR_MM,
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
