"""A sweep's plot: each scenario's figure against what was swept. One swept key: a line of the
mean over seeds with each seed's run as a dot; two keys of a grid: a heat map of the mean, each
cell labelled; otherwise (more keys, or a random sample): the figure against each key."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes

from springworm_sim.benchmarks.registry import REGISTRY
from springworm_sim.sweep.spec import SweepSpec
from springworm_sim.sweep.store import number

Rows = list[dict[str, str]]


def plot_sweep(spec: SweepSpec, rows: Rows, path: Path) -> None:
    """Draw the sweep's plot to ``path`` (PNG), one row of panels a scenario."""
    heat = bool(spec.grid) and len(spec.keys) == 2
    panels = 1 if len(spec.keys) == 1 or heat else len(spec.keys)
    fig, axes = plt.subplots(
        len(spec.scenarios),
        panels,
        figsize=(4.2 * panels + 1, 3.4 * len(spec.scenarios)),
        squeeze=False,
    )
    for ax_row, scenario in zip(axes, spec.scenarios, strict=True):
        mine = [r for r in rows if r["scenario"] == scenario]
        figure = REGISTRY[scenario].figure
        if heat:
            _heat_map(ax_row[0], spec, mine, figure)
        else:
            for ax, key in zip(ax_row, spec.keys, strict=True):
                _against(ax, key, mine, figure, line=len(spec.keys) == 1 and bool(spec.grid))
        ax_row[0].set_title(scenario, loc="left", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100, format="png")
    plt.close(fig)


def _values(rows: Rows, key: str, figure: str) -> tuple[np.ndarray, np.ndarray]:
    """Each run's swept value and figure (NaN where it has none: a failure)."""
    xs = np.array([number(r[key]) for r in rows], dtype=float)
    ys = np.array([number(r.get(figure, "")) for r in rows], dtype=float)
    return xs, ys


def _against(ax: Axes, key: str, rows: Rows, figure: str, line: bool) -> None:
    """The figure against one key: every run a dot, and the mean over seeds as a line."""
    xs, ys = _values(rows, key, figure)
    ax.plot(xs, ys, "o", alpha=0.5, label="each run")
    if line:
        grid = np.unique(xs[~np.isnan(xs)])
        means = [
            np.nanmean(ys[xs == x]) if np.any(~np.isnan(ys[xs == x])) else np.nan for x in grid
        ]
        ax.plot(grid, means, "-", lw=2, label="mean over seeds")
        ax.legend(fontsize=8)
    ax.set_xlabel(key)
    ax.set_ylabel(figure)
    ax.grid(alpha=0.3)


def _heat_map(ax: Axes, spec: SweepSpec, rows: Rows, figure: str) -> None:
    """The mean figure over seeds at each point of a two-key grid, each cell labelled."""
    (kx, vx), (ky, vy) = spec.grid
    mean = np.full((len(vy), len(vx)), np.nan)
    for i, y in enumerate(vy):
        for j, x in enumerate(vx):
            here = [r for r in rows if r[kx] == str(x) and r[ky] == str(y)]
            got = [v for v in (number(r.get(figure, "")) for r in here) if v is not None]
            mean[i, j] = np.mean(got) if got else np.nan
    image = ax.imshow(mean, origin="lower", aspect="auto", cmap="viridis")
    for (i, j), v in np.ndenumerate(mean):
        ax.text(j, i, "-" if np.isnan(v) else f"{v:.3g}", ha="center", va="center", color="w")
    ax.set_xticks(range(len(vx)), [str(x) for x in vx])
    ax.set_yticks(range(len(vy)), [str(y) for y in vy])
    ax.set_xlabel(kx)
    ax.set_ylabel(ky)
    ax.figure.colorbar(image, ax=ax, label=f"{figure} (mean over seeds)")
