"""The benchmark suite's figure: each scenario's checks against their thresholds (PNG)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from springworm_sim.benchmarks.results import SuiteResult

BENCH_PANELS = (
    ("mm_s", "speed (mm/s)"),
    ("_mm", "distance (mm)"),
    ("_deg", "heading change (deg)"),
)
OTHERS = "other figures (each in its own unit)"


def benchmark_figures(suite: SuiteResult, path: Path) -> None:
    """Each scenario's numeric checks against their thresholds, one panel per unit: a bar for
    the value (green pass, red fail), whiskers for the allowed band."""
    rows = [
        (r.name, c, c.value)
        for r in suite.scenarios
        for c in r.checks
        if isinstance(c.value, float) and not isinstance(c.value, bool)
    ]
    groups = [[row for row in rows if row[1].metric.endswith(suffix)] for suffix, _ in BENCH_PANELS]
    rest = [row for row in rows if not any(row in g for g in groups)]  # e.g. coverage fractions
    titled = [*zip(groups, (title for _, title in BENCH_PANELS), strict=True), (rest, OTHERS)]
    panels = [(g, title) for g, title in titled if g]
    if not panels:  # no numeric check (the validation alone): say so rather than plot nothing
        panels = [([], "no numeric checks to plot")]
    fig, axes = plt.subplots(
        1,
        len(panels),
        figsize=(5.2 * len(panels), 0.45 * max((len(g) for g, _ in panels), default=1) + 1.6),
        squeeze=False,
    )
    for ax, (group, title) in zip(axes[0], panels, strict=True):
        labels = [f"{n}\n{c.metric}" for n, c, _ in group]
        y = np.arange(len(group))
        ax.barh(
            y,
            [value for _, _, value in group],
            color=["tab:green" if c.passed else "tab:red" for _, c, _ in group],
        )
        for k, (_, c, _) in enumerate(group):
            for bound in _bounds(c.threshold):
                ax.plot([bound, bound], [k - 0.4, k + 0.4], color="k", lw=2)
        ax.set_yticks(y, labels, fontsize=7)
        ax.invert_yaxis()
        ax.set_xlabel(title)
        ax.grid(axis="x", alpha=0.3)
    fig.suptitle("benchmark figures (black: threshold)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _bounds(threshold: str) -> list[float]:
    """The numbers of a threshold text: '>= 150' -> [150], '90 +- 10' -> [80, 100]."""
    parts = threshold.split()
    if "+-" in parts:
        mid, tol = float(parts[0]), float(parts[2])
        return [mid - tol, mid + tol]
    try:
        return [float(parts[-1])]
    except ValueError:
        return []


def fault_figure(rows: Sequence[dict[str, Any]], path: Path) -> None:
    """The robustness table as a grid, scenario by fault: green survived, red fell, each cell
    with the distance (mm) and a mark where the run disagrees with what physics expects."""
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    faults = list(dict.fromkeys(r["fault"] for r in rows))
    grid = np.full((len(scenarios), len(faults)), np.nan)
    fig, ax = plt.subplots(figsize=(1.1 * len(faults) + 2.5, 0.8 * len(scenarios) + 2.2))
    for r in rows:
        i, j = scenarios.index(r["scenario"]), faults.index(r["fault"])
        grid[i, j] = 1.0 if r["survived"] else 0.0
        mark = {None: "", True: "", False: "\n(not as expected)"}[r["agrees"]]
        ax.text(j, i, f"{r['distance_mm']:.0f}{mark}", ha="center", va="center", fontsize=7)
    ax.imshow(grid, cmap="RdYlGn", vmin=-0.3, vmax=1.3, aspect="auto")
    ax.set_xticks(
        range(len(faults)), [f.replace(":", "\n").replace(",", "\n") for f in faults], fontsize=6
    )
    ax.set_yticks(range(len(scenarios)), scenarios, fontsize=8)
    ax.set_title("survived (green) or fell (red) under each fault; distance in mm")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
