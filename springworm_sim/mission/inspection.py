"""Weld inspection from the head camera's recorded poses: which welds were seen well, how long.

In a frame the camera sees a weld (its centre, where the nozzle's axis meets the head) when:

- it is within ``max_range`` of the camera;
- it is inside the image: the vertical field of view ``fovy`` and the width ``aspect`` times
  the height (MuJoCo cameras look along their frame's -z, x to the right, y up);
- the lamp lights it: the lamp sits at the camera and points along its optical axis, lighting
  the cone of ``lamp_cutoff`` about it out to ``lamp_range``; inside the vessel nothing else does;
- the line of sight is no more than ``max_incidence_deg`` from the weld's normal (the head's
  normal at the foot): a weld seen edge-on shows nothing;
- no other nozzle stands on the line of sight (its own nozzle hides only the far side).

A weld is inspected when the camera saw it for ``min_time`` in all. The time is cumulative: the
head bobs and sways with every stride, so a weld near the edge of the image drops out and back,
and an inspector pausing and stepping past it sees it just as well.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from springworm_sim.params.fields import check_ranges
from springworm_sim.robot.worm import CAMERA_FOVY_DEG, LAMP_CUTOFF_DEG
from springworm_sim.scenes.port import GUIDE_HEIGHT, guide_faces
from springworm_sim.scenes.vessel import VesselLayout

POSES_AT_ONCE = 4096  # camera poses checked together: (poses, welds, nozzles) arrays ~100 MB


@dataclass(frozen=True)
class Optics:
    """The head camera and lamp (radians, m); defaults: the model's, a 4:3 image."""

    fovy: float = math.radians(CAMERA_FOVY_DEG)
    aspect: float = 4 / 3  # image width / height of the renders (960 x 720, 1280 x 960)
    lamp_cutoff: float = math.radians(LAMP_CUTOFF_DEG)
    lamp_range: float = 0.5  # m: a small LED head lamp lights a weld enough for the camera


@dataclass(frozen=True)
class InspectionParams:
    """When a view of a weld counts, and for how long it must last."""

    max_range: float = 0.25  # m: a 118 mm weld ring then spans over a third of the image height
    max_incidence_deg: float = 80.0  # the fillet faces out at about 45 degrees from the head,
    # so an 80 degree line of sight to the head's normal still sees its face at 35 or less
    min_time: float = 1.0  # s in view: a few frames at any frame rate, and the article's
    # camera looks while the claws hold still
    occlusion: bool = True  # hide welds behind other nozzles

    def __post_init__(self) -> None:
        limits = {
            "max_range": (0.01, 5.0),
            "max_incidence_deg": (0.0, 90.0),
            "min_time": (0.0, 600.0),
        }
        check_ranges(self, "inspection", limits)


@dataclass(frozen=True)
class WeldResult:
    """One weld's inspection: whether it counts, time seen (s), closest camera distance (m)."""

    name: str
    inspected: bool
    seen_s: float
    closest_m: float


def seen(
    positions: np.ndarray,
    frames: np.ndarray,
    layout: VesselLayout,
    optics: Optics | None = None,
    params: InspectionParams | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """For camera positions (n, 3) and frames (n, 3, 3) (columns: the camera's x, y, z axes in
    the world, as ``data.cam_xmat`` gives them), which welds the camera sees (n, k) and how far
    each is from the image centre (n, k; rad). ``POSES_AT_ONCE`` poses at a time: at once, a
    whole inspection's 1.7 million poses took over 5 GB (3.3 kB a pose) for the views alone."""
    both = optics or Optics(), params or InspectionParams()
    positions = np.asarray(positions, float).reshape(-1, 3)
    frames = np.asarray(frames, float).reshape(-1, 3, 3)
    batches = range(0, max(len(positions), 1), POSES_AT_ONCE)
    parts = [
        _seen(positions[i : i + POSES_AT_ONCE], frames[i : i + POSES_AT_ONCE], layout, *both)
        for i in batches
    ]
    return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])


def _seen(
    positions: np.ndarray,
    frames: np.ndarray,
    layout: VesselLayout,
    optics: Optics,
    params: InspectionParams,
) -> tuple[np.ndarray, np.ndarray]:
    """``seen`` for one batch of poses."""
    view = camera_view(positions, frames, layout.feet, layout.normals, optics)
    distance, off_axis = view.distance, view.off_axis
    ok = (
        view.in_image
        & (distance <= params.max_range)
        & (distance <= optics.lamp_range)
        & (off_axis <= optics.lamp_cutoff)
        & (view.facing >= math.cos(math.radians(params.max_incidence_deg)))
    )
    if params.occlusion:
        n, k = np.nonzero(ok)
        ok[n, k] = ~_occluded(layout, positions[n], k)
    return ok, off_axis


@dataclass(frozen=True)
class View:
    """How camera poses (n) see surface points (p): all (n, p)."""

    distance: np.ndarray  # m
    in_image: np.ndarray  # inside the image's field of view
    off_axis: np.ndarray  # rad from the optical axis (the lamp's too)
    facing: np.ndarray  # cosine between the line of sight and the point's outward normal


def camera_view(
    positions: np.ndarray,
    frames: np.ndarray,
    points: np.ndarray,
    normals: np.ndarray,
    optics: Optics,
) -> View:
    """The camera geometry of poses (n, 3) and frames (n, 3, 3) towards points (p, 3) with
    outward normals (p, 3), which the inspection and the coverage both judge by."""
    to_point = points[None] - positions[:, None]  # (n, p, 3)
    local = np.einsum("nij,npi->npj", frames, to_point)  # in the camera frame
    distance = np.linalg.norm(to_point, axis=2)
    depth = -local[..., 2]
    half = math.tan(optics.fovy / 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        in_image = (
            (depth > 0)
            & (np.abs(local[..., 1]) <= half * depth)
            & (np.abs(local[..., 0]) <= half * optics.aspect * depth)
        )
        off_axis = np.arccos(np.clip(depth / distance, -1, 1))
        facing = -np.einsum("npi,pi->np", to_point, normals) / distance
    return View(distance, in_image, off_axis, facing)


def inspect_welds(
    times: np.ndarray,
    positions: np.ndarray,
    frames: np.ndarray,
    layout: VesselLayout,
    optics: Optics | None = None,
    params: InspectionParams | None = None,
    layouts: Sequence[tuple[int, VesselLayout]] = (),
) -> list[WeldResult]:
    """Each weld's inspection over a recorded camera path; each sample stands for the time to
    the next one. ``layouts``: from which sample on which layout holds (``spans``)."""
    params = params or InspectionParams()
    visible = np.concatenate(
        [
            seen(positions[part], frames[part], held, optics, params)[0]
            for part, held in spans(len(times), layouts, layout)
        ]
    )
    dt = np.diff(np.asarray(times, float), append=times[-1])
    seen_s = dt @ visible
    positions = np.asarray(positions, float).reshape(-1, 3)
    closest = np.full(len(layout.feet), np.inf)
    for i in range(0, len(positions), POSES_AT_ONCE):
        near = np.linalg.norm(layout.feet[None] - positions[i : i + POSES_AT_ONCE, None], axis=2)
        closest = np.minimum(closest, near.min(axis=0))
    return [
        WeldResult(name, bool(s >= params.min_time), float(s), float(c))
        for name, s, c in zip(layout.weld_names, seen_s, closest, strict=True)
    ]


def spans(
    n: int, layouts: Sequence[tuple[int, VesselLayout]], default: VesselLayout
) -> list[tuple[slice, VesselLayout]]:
    """The samples of ``n`` that each layout holds for, from ``layouts`` (from which sample on
    which holds: the fixture moves with the worm from port to port); ``default`` throughout
    if there are none."""
    starts = list(layouts) or [(0, default)]
    ends = [start for start, _ in starts[1:]] + [n]
    return [(slice(start, end), layout) for (start, layout), end in zip(starts, ends, strict=True)]


def looked_at(
    position: np.ndarray,
    frame: np.ndarray,
    layout: VesselLayout,
    optics: Optics | None = None,
    params: InspectionParams | None = None,
) -> int | None:
    """The weld the camera is looking at in one frame (the seen one nearest the image centre),
    as its index in the layout, or None."""
    visible, off_axis = seen(position, frame, layout, optics, params)
    if not visible[0].any():
        return None
    return int(np.argmin(np.where(visible[0], off_axis[0], np.inf)))


def _occluded(layout: VesselLayout, cameras: np.ndarray, welds: np.ndarray) -> np.ndarray:
    """Whether another nozzle stands between each camera (m, 3) and weld (m,)."""
    hit = sight_hits(layout, cameras, layout.feet[welds])
    hit[np.arange(len(welds)), welds] = False  # a weld's own nozzle hides only its far side
    hidden: np.ndarray = np.any(hit, axis=1) | fixture_hits(layout, cameras, layout.feet[welds])
    return hidden


def fixture_hits(layout: VesselLayout, cameras: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """Whether the deployment fixture's guides (``scenes.port``) stand between each camera
    (q, 3) and target point (q, 3): the sight line crosses a guide's inner face lower than the
    guide's top."""
    faces = guide_faces(layout.port)
    hit = np.zeros(len(cameras), bool)
    if not len(faces):
        return hit
    d = (targets - cameras)[:, None, :2]  # (q, 1, 2)
    e = (faces[:, 1] - faces[:, 0])[None]  # (1, f, 2)
    w = faces[None, :, 0] - cameras[:, None, :2]  # (q, f, 2)
    cross = d[..., 0] * e[..., 1] - d[..., 1] * e[..., 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (w[..., 0] * e[..., 1] - w[..., 1] * e[..., 0]) / cross  # along the sight line
        u = (w[..., 0] * d[..., 1] - w[..., 1] * d[..., 0]) / cross  # along the face
    z = cameras[:, None, 2] + s * (targets - cameras)[:, None, 2]
    top = layout.port.deck_z + GUIDE_HEIGHT
    crossed = (s >= 0) & (s <= 1) & (u >= 0) & (u <= 1) & (z <= top)
    hit[:] = crossed.any(axis=1)
    return hit


def sight_hits(layout: VesselLayout, cameras: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """Which nozzles (q, k) stand between each camera (q, 3) and target point (q, 3): the sight
    line against every nozzle as a vertical cylinder from the head up to its top."""
    d = (targets - cameras)[:, None, :2]  # (q, 1, 2)
    f = cameras[:, None, :2] - layout.axes[None]  # (q, k, 2)
    a = np.sum(d**2, axis=2)
    b = 2 * np.sum(f * d, axis=2)
    c = np.sum(f**2, axis=2) - layout.nozzle_radius**2
    disc = b**2 - 4 * a * c
    root = np.sqrt(np.maximum(disc, 0))
    with np.errstate(divide="ignore", invalid="ignore"):
        t0 = np.clip((-b - root) / (2 * a), 0, 1)
        t1 = np.clip((-b + root) / (2 * a), 0, 1)
    z = cameras[:, None, 2:3] + np.stack([t0, t1], axis=2) * (targets - cameras)[:, None, 2:3]
    tops = layout.feet[:, 2] + layout.nozzle_height
    hit: np.ndarray = (disc > 0) & (t1 > t0) & (np.min(z, axis=2) <= tops[None])
    return hit
