"""The article's figures of merit, read off bench records: linearity, theory-vs-simulation
errors, axial stiffness and the precompression; ``summarise`` gathers them as
``validation.json`` holds them."""

from __future__ import annotations

from typing import TypedDict

import numpy as np

from springworm_sim.validate.rig import Array, BenchRecord

MIN_ANGLE_DEG = 5.0  # errors are taken over bending angles of 5 degrees and more (article)


class BendingFigures(TypedDict):
    """A bending test's figures (article Figs. 6-7)."""

    max_displacement_mm: float
    angle_vs_displacement_r2: float
    max_angle_error_pct: float
    max_top_position_error_mm: float


class AxialFigures(TypedDict):
    """An axial pull's figures (article Fig. 5): Hooke's law."""

    stiffness_n_per_m: float
    force_vs_displacement_r2: float


class Summary(TypedDict):
    """The figures of ``validation.json``, in its order, with exactly the keys the issue names."""

    yaw: BendingFigures
    pitch: BendingFigures
    axial: AxialFigures
    precompression_mm: float


def r_squared(x: Array, y: Array) -> float:
    """Coefficient of determination of the least-squares line through (x, y)."""
    slope, intercept = np.polyfit(x, y, 1)
    residual = y - (slope * x + intercept)
    total = np.sum((y - np.mean(y)) ** 2)
    return float(1.0 - np.sum(residual**2) / total) if total > 0 else 0.0


def bending_figures(rec: BenchRecord) -> BendingFigures:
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


def axial_figures(rec: BenchRecord) -> AxialFigures:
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


def summarise(records: dict[str, BenchRecord]) -> Summary:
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
