"""The validation figures against the article (matplotlib, written to PNG)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from springworm_sim.validate.checks import ARTICLE_PRECOMPRESSION
from springworm_sim.validate.rig import BenchRecord

SIM_STYLE = {"color": "tab:blue", "lw": 2.0, "label": "simulation"}
THEORY_STYLE = {
    "color": "tab:orange",
    "lw": 1.5,
    "ls": "--",
    "label": "theory (constant curvature)",
}


def bending_angle(records: dict[str, BenchRecord], precompression_mm: float, path: Path) -> None:
    """Bending angle against driving displacement, simulation and theory (article Fig. 6)."""
    names = ("yaw", "pitch", "pitch_unloaded")
    titles = ("yaw (cables 1, 2)", "pitch, 283 g head (cables 1, 4)", "pitch, bare plate")
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    for ax, name, title in zip(axes, names, titles, strict=True):
        rec = records[name]
        x = rec.displacement * 1e3
        ax.plot(x, np.degrees(rec.angle), **SIM_STYLE)
        ax.plot(x, np.degrees(rec.theory_angle), **THEORY_STYLE)
        ax.axhline(0, color="0.7", lw=0.8)
        ax.set(title=title, xlabel="driving displacement (mm)", ylabel="bending angle (deg)")
        ax.grid(alpha=0.3)
    axes[1].axvline(
        precompression_mm,
        color="tab:red",
        lw=1,
        ls=":",
        label=f"parallel again: {precompression_mm:.1f} mm",
    )
    article_mm = ARTICLE_PRECOMPRESSION * 1e3
    axes[1].axvline(article_mm, color="k", lw=1, ls="-.", label=f"article: {article_mm:g} mm")
    axes[1].legend(loc="upper left", fontsize=8)
    axes[0].legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def top_position(records: dict[str, BenchRecord], errors_mm: dict[str, float], path: Path) -> None:
    """Trajectory of the head-plate centre O1 in the bending plane (article Fig. 7), titled with
    each test's maximum theory-vs-simulation error (``errors_mm``)."""
    cases = (("yaw", 0, "x0"), ("pitch", 1, "y0"), ("pitch_unloaded", 1, "y0"))
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.6))
    for ax, (name, axis, label) in zip(axes, cases, strict=True):
        rec = records[name]
        ax.plot(rec.head_pos[:, axis] * 1e3, rec.head_pos[:, 2] * 1e3, **SIM_STYLE)
        ax.plot(rec.theory_pos[:, axis] * 1e3, rec.theory_pos[:, 2] * 1e3, **THEORY_STYLE)
        ax.set(
            title=f"{name}: max error {errors_mm[name]:.2f} mm (>= 5 deg)",
            xlabel=f"{label} (mm)",
            ylabel="z0 (mm)",
            aspect="equal",
        )
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def driving_forces(records: dict[str, BenchRecord], path: Path) -> None:
    """Total driving force against displacement for every test (article Fig. 5)."""
    fig, ax = plt.subplots(figsize=(6.5, 4.4))
    for name, rec in records.items():
        cables = ",".join(str(i) for i in rec.test.driving)
        ax.plot(
            rec.displacement * 1e3, rec.driving_force, lw=1.8, label=f"{name} (cables {cables})"
        )
    ax.set(
        xlabel="driving displacement (mm)",
        ylabel="sum of driving forces (N)",
        title="driving force",
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
