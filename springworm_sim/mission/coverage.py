"""All-round weld coverage: which parts of each weld ring the head camera imaged well enough to
inspect, from its recorded poses and a borescope-class camera model.

A weld is a ring round its nozzle where the nozzle meets the head (``VesselLayout.weld_radius``
from the axis); it is sampled at ``Camera.ring_points`` points. A point is imaged in a frame when:

- it is in focus: ``focus_min`` to ``focus_max`` from the camera. A small fixed-focus inspection
  camera (a 5 to 8 mm borescope module) keeps a sharp image from about 30 to 200 mm; nearer it
  blurs, further a crack's width shrinks below a few pixels (``mission.inspection`` takes the
  image's size and field of view from ``Optics``);
- it is inside the image (the vertical field of view and the aspect of ``Optics``);
- the head lamp lights it: inside the lamp's cone and range (the vessel is dark);
- the line of sight meets the weld's surface at no more than ``max_incidence_deg`` from its
  normal. The fillet faces out and up, between the nozzle's wall and the head, so its normal is
  taken half-way between the two (45 degrees); beyond 60 degrees of incidence the face is
  foreshortened to half and the lamp's light glances off it;
- no nozzle stands on the line of sight, its own included: the far side of a ring is behind its
  nozzle, which is what makes an inspection all round.

A ring's coverage is the fraction of its points imaged in at least one sampled frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from springworm_sim.mission.inspection import Optics, sight_hits
from springworm_sim.params import ParamError
from springworm_sim.scenes.vessel import VesselLayout

CHUNK = 256  # frames evaluated at once: (frames, welds, points) arrays stay a few MB


@dataclass(frozen=True)
class Camera:
    """When a frame images a point of a weld ring, and how finely the rings are sampled."""

    focus_min: float = 0.03  # m: a borescope module's near limit of sharp focus
    focus_max: float = 0.20  # m: its far limit, where a 0.2 mm crack still spans a few pixels
    max_incidence_deg: float = 60.0  # the face foreshortened to half, the lamp glancing off
    ring_points: int = 36  # points round each ring: 10 degrees, 10 mm of a 57 mm ring apart

    def __post_init__(self) -> None:
        limits = {
            "focus_min": (0.0, 1.0),
            "focus_max": (0.001, 5.0),
            "max_incidence_deg": (0.0, 90.0),
            "ring_points": (4, 720),
        }
        for f in fields(self):
            value, (lo, hi) = getattr(self, f.name), limits[f.name]
            if not lo <= value <= hi:
                raise ParamError(f"camera.{f.name}: must be in [{lo:g}, {hi:g}], got {value!r}")
        if self.focus_min >= self.focus_max:
            raise ParamError(
                f"camera.focus_min: must be below focus_max ({self.focus_max:g}), "
                f"got {self.focus_min:g}"
            )


@dataclass(frozen=True)
class Rings:
    """Each weld ring's sample points (k, m, 3) and the fillet's outward normals there."""

    points: np.ndarray
    normals: np.ndarray


def weld_rings(layout: VesselLayout, count: int) -> Rings:
    """``count`` points round each weld ring, on the head, with the fillet's normals: half-way
    between the horizontal outward direction from the nozzle's axis and the head's normal."""
    angles = 2 * math.pi * np.arange(count) / count
    radial = np.stack([np.cos(angles), np.sin(angles), np.zeros(count)], axis=1)  # (m, 3)
    xy = layout.axes[:, None, :] + layout.weld_radius * radial[None, :, :2]  # (k, m, 2)
    z = layout.head_z(xy[..., 0], xy[..., 1])
    points = np.concatenate([xy, z[..., None]], axis=2)
    head_normal = points / np.linalg.norm(points, axis=2, keepdims=True)
    normals = radial[None] + head_normal
    normals /= np.linalg.norm(normals, axis=2, keepdims=True)
    return Rings(points, normals)


def ring_coverage(
    positions: np.ndarray,
    frames: np.ndarray,
    layout: VesselLayout,
    optics: Optics | None = None,
    camera: Camera | None = None,
) -> np.ndarray:
    """Which points of each weld ring (k, m) the camera imaged in any of its poses: positions
    (n, 3) and frames (n, 3, 3), columns the camera's x, y, z axes in the world (``cam_xmat``)."""
    optics, camera = optics or Optics(), camera or Camera()
    rings = weld_rings(layout, camera.ring_points)
    positions = np.asarray(positions, float).reshape(-1, 3)
    frames = np.asarray(frames, float).reshape(-1, 3, 3)
    covered = np.zeros(rings.points.shape[:2], bool)
    for start in range(0, len(positions), CHUNK):
        end = start + CHUNK
        covered |= _imaged(positions[start:end], frames[start:end], rings, layout, optics, camera)
    return covered


def _imaged(
    positions: np.ndarray,
    frames: np.ndarray,
    rings: Rings,
    layout: VesselLayout,
    optics: Optics,
    camera: Camera,
) -> np.ndarray:
    """Which ring points (k, m) any of these frames images."""
    to_point = rings.points[None] - positions[:, None, None]  # (n, k, m, 3)
    local = np.einsum("nij,nkmi->nkmj", frames, to_point)
    distance = np.linalg.norm(to_point, axis=3)
    depth = -local[..., 2]
    half = math.tan(optics.fovy / 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        in_image = (
            (depth > 0)
            & (np.abs(local[..., 1]) <= half * depth)
            & (np.abs(local[..., 0]) <= half * optics.aspect * depth)
        )
        facing = -np.einsum("nkmi,kmi->nkm", to_point, rings.normals) / distance
        lit = np.arccos(np.clip(depth / distance, -1, 1)) <= optics.lamp_cutoff
    ok = (
        in_image
        & lit
        & (distance >= camera.focus_min)
        & (distance <= min(camera.focus_max, optics.lamp_range))
        & (facing >= math.cos(math.radians(camera.max_incidence_deg)))
    )
    n, k, m = np.nonzero(ok)
    # a ring point lies just outside its own nozzle, which hides it only from the far side
    ok[n, k, m] = ~sight_hits(layout, positions[n], rings.points[k, m]).any(axis=1)
    imaged: np.ndarray = ok.any(axis=0)
    return imaged
