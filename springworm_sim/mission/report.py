"""The inspection report of a flown mission: a Markdown page with a map of the head (each weld
coloured by how much of its ring was imaged, the worm's track, the cracks) and a contact sheet
of the head camera's best view of each weld it saw, beside it.

The best view of a weld is the recorded head-camera pose that saw the weld's centre nearest the
middle of its image (``mission.inspection.seen``), painted under the head lamp alone as the
camera sees the dark vessel; the cracks placed on that weld are ringed where they fall in it, in
red where the mission found them (``mission.coverage``) and in white where it did not.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import mujoco
import numpy as np
from matplotlib.colors import Normalize
from matplotlib.patches import Circle

from springworm_sim.mission.inspection import Optics, seen
from springworm_sim.mission.run import HEAD_CAMERA, MissionRun
from springworm_sim.scenes.rpv import RpvScene
from springworm_sim.scenes.vessel import ring_points
from springworm_sim.sim import metrics
from springworm_sim.sim.render import use_offscreen_gl

SHEET_COLUMNS = 4
TILE = (320, 240)  # px, width and height of a contact-sheet tile (the camera's 4:3)
HEADLINE = (
    "completed",
    "sorties",
    "reached_top",
    "returned",
    "entered",
    "exited",
    "fell",
    "collisions",
    "rim_contacts",
    "welds_total",
    "welds_inspected",
    "welds_covered",
    "weld_coverage_min",
    "weld_coverage_mean",
    "cracks_placed",
    "cracks_found",
    "sim_time_s",
)


WELD_COLUMNS = "| weld | seen (s) | closest (mm) | ring imaged | not imaged at (deg) | inspected |"
SORTIE_COLUMNS = (
    "| sortie | port | round | entered | exited | rim contacts | collisions | back within (mm) "
    "| simulated (s) | path (m) |"
)


def report_files(report: Path) -> tuple[Path, Path]:
    """The map and the contact sheet beside ``report``: ``NAME.png`` and ``NAME_welds.png``."""
    return report.with_suffix(".png"), report.with_name(f"{report.stem}_welds.png")


def head_map(scene: RpvScene, run: MissionRun, path: Path) -> None:
    """The head from above: each nozzle a disc coloured by its weld's coverage, the worm's
    track (each sortie's from its start), the access holes, each crack a cross (red where
    found)."""
    layout, welds = scene.vessel, run.metrics["welds"]
    fig, ax = plt.subplots(figsize=(7, 7))
    cmap = plt.get_cmap("viridis")
    for (x, y), row in zip(layout.axes, welds, strict=True):
        ax.add_patch(Circle((x, y), layout.weld_radius, color=cmap(row["coverage"])))
    track = metrics.body_centre(run.traj)
    starts = run.traj.info.get("sortie_starts", [0])
    for n, (first, end) in enumerate(zip(starts, [*starts[1:], len(track)], strict=True)):
        label = "the worm's track" + (f" ({len(starts)} sorties)" if len(starts) > 1 else "")
        ax.plot(*track[first:end, :2].T, color="tab:orange", lw=1.2, label=None if n else label)
        ax.plot(*track[first, :2], "o", color="tab:orange", label=None if n else "start")
    holes = np.array([port.centre for port in layout.ports])
    ax.plot(*holes[:, :2].T, "s", color="black", ls="none", label="access holes")
    ax.add_patch(Circle((0, 0), layout.wall_radius, fill=False, color="grey", lw=1))
    for row in run.metrics["cracks"]:
        k = layout.weld_names.index(row["weld"])
        point, _ = ring_points(layout, k, math.radians(row["angle_deg"]))
        ax.plot(*point[:2], "x", color="red" if row["found"] else "black", ms=8, mew=2)
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=Normalize(0, 1))
    fig.colorbar(sm, ax=ax, shrink=0.7, label="fraction of the weld's ring imaged")
    ax.set_aspect("equal")
    reach = max(layout.wall_radius, float(np.abs(track[:, :2]).max())) + 0.05  # launch plates
    ax.set_xlim(-reach, reach)
    ax.set_ylim(-reach, reach)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="lower left", fontsize=8)
    ax.set_title(
        f"welds covered {run.metrics['welds_covered']} of {run.metrics['welds_total']}, "
        f"cracks found {run.metrics['cracks_found']} of {run.metrics['cracks_placed']}"
    )
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def best_views(scene: RpvScene, run: MissionRun) -> dict[int, int]:
    """Each weld the camera saw -> the recorded sample that saw it nearest its image's centre."""
    visible, off_axis = seen(run.views.positions, run.views.frames, scene.vessel)
    best = np.where(visible, off_axis, np.inf).argmin(axis=0)
    return {int(k): int(best[k]) for k in np.flatnonzero(visible.any(axis=0))}


def contact_sheet(scene: RpvScene, run: MissionRun, path: Path) -> None:
    """The head camera's best view of each weld it saw, by its lamp, its cracks ringed; a note
    where it saw none."""
    views = best_views(scene, run)
    rows = max(1, math.ceil(len(views) / SHEET_COLUMNS))
    fig, axes = plt.subplots(rows, SHEET_COLUMNS, figsize=(3.2 * SHEET_COLUMNS, 2.6 * rows))
    tiles = list(np.ravel(axes))
    for ax in tiles:
        ax.axis("off")
    if not views:
        tiles[0].text(0.5, 0.5, "the head camera saw no weld", ha="center", va="center")
    images = _paint(scene, run, sorted(views.values()))
    for ax, (k, sample) in zip(tiles, sorted(views.items()), strict=False):
        ax.imshow(images[sample])
        row = run.metrics["welds"][k]
        ax.set_title(f"{row['name']}: {100 * row['coverage']:.0f} % of its ring", fontsize=9)
        _ring_cracks(ax, scene, run, k, sample)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _paint(scene: RpvScene, run: MissionRun, samples: list[int]) -> dict[int, np.ndarray]:
    """The head camera's picture at each recorded sample, positions only, by its own lamp."""
    if not samples:
        return {}
    use_offscreen_gl()
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    width, height = TILE
    images = {}
    with mujoco.Renderer(model, height=height, width=width) as renderer:
        for sample in samples:
            data.qpos[:] = run.traj.qpos[sample]
            mujoco.mj_fwdPosition(model, data)
            renderer.update_scene(data, camera=HEAD_CAMERA)
            images[sample] = renderer.render()
    return images


def _ring_cracks(ax: Any, scene: RpvScene, run: MissionRun, k: int, sample: int) -> None:
    """Ring the cracks on weld ``k`` where they fall in the tile painted from ``sample``."""
    layout, optics = scene.vessel, Optics()
    eye, frame = run.views.positions[sample], run.views.frames[sample]
    half = math.tan(optics.fovy / 2)
    width, height = TILE
    for row in run.metrics["cracks"]:
        if row["weld"] != layout.weld_names[k]:
            continue
        point, _ = ring_points(layout, k, math.radians(row["angle_deg"]))
        x, y, z = frame.T @ (point - eye)
        if z >= 0:
            continue  # behind the camera
        u = width / 2 * (1 + x / (-z) / (half * optics.aspect))
        v = height / 2 * (1 - y / (-z) / half)
        colour = "red" if row["found"] else "white"
        ax.add_patch(Circle((u, v), 12, fill=False, color=colour, lw=1.5))


def report_markdown(scene: RpvScene, run: MissionRun, report: Path) -> str:
    """The report's text: the headline metrics, the map, the contact sheet, every weld, every
    sortie (of a whole inspection: its port, the round it flew in, 0 the plan's), the cracks
    and the phases."""
    m = run.metrics
    head_map_file, sheet_file = report_files(report)
    lines = ["# The CRDM weld inspection", "", "| metric | value |", "|---|---|"]
    lines += [f"| `{key}` | {_shown(m[key])} |" for key in HEADLINE]
    lines += ["", f"![the head, each weld coloured by coverage]({head_map_file.name})", ""]
    lines += [f"![the head camera's best view of each weld it saw]({sheet_file.name})", ""]
    lines += ["## Welds", "", WELD_COLUMNS, "|---|---|---|---|---|---|"]
    lines += [
        f"| {w['name']} | {w['seen_s']:.1f} | {w['closest_mm']:.0f} | "
        f"{100 * w['coverage']:.0f} % | {_angles(w['missed_deg'])} | {w['inspected']} |"
        for w in m["welds"]
    ]
    if "sortie_table" in m:
        lines += [
            "",
            "## Sorties",
            "",
            SORTIE_COLUMNS,
            "|---" * (SORTIE_COLUMNS.count("|") - 1) + "|",
        ]
        lines += [_sortie(row) for row in m["sortie_table"]]
    lines += ["", "## Cracks", ""]
    if m["cracks"]:
        lines += ["| weld | angle (deg) | found |", "|---|---|---|"]
        lines += [f"| {c['weld']} | {c['angle_deg']:.0f} | {c['found']} |" for c in m["cracks"]]
    else:
        lines.append("None placed (`springworm mission --cracks N` places some).")
    phases = metrics.phases(run.traj, scene.surface)
    lines += ["", "## Phases", "", f"{len(phases)} phases; the first and the last:", ""]
    lines += [f"- {_phase(p)}" for p in phases[:3] + phases[-3:]]
    return "\n".join(lines) + "\n"


def _sortie(row: dict[str, Any]) -> str:
    """One sortie of the whole inspection, as a row of the report's table."""
    cells = (
        row["sortie"],
        row.get("port", "-"),
        row.get("round", "-"),
        row["entered"],
        row["exited"],
        row["rim_contacts"],
        row["collisions"],
        f"{row['return_error_mm']:.1f}",
        f"{row['sim_time_s']:.0f}",
        f"{row['path_length_mm'] / 1e3:.1f}",
    )
    return "| " + " | ".join(str(c) for c in cells) + " |"


def _shown(value: object) -> str:
    """A metric as the report's table shows it: three figures, or whole units from 1000 on
    (a simulated time of hours, to the second)."""
    if isinstance(value, float):
        return f"{value:.0f}" if abs(value) >= 1000 else f"{value:.3g}"
    return str(value)


def _angles(degrees: list[float]) -> str:
    """Ring angles (degrees) as a short list, or a dash for none."""
    return ", ".join(f"{d:.0f}" for d in degrees) or "-"


def _phase(row: dict[str, Any]) -> str:
    """One phase of the phase table, in a line."""
    return ", ".join(f"{key} {_shown(value)}" for key, value in row.items())
