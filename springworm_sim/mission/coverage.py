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

A crack (``scenes.vessel.Crack``, drawn on its weld by ``springworm mission --cracks N``) is found
when its place on the ring is imaged as above from near enough that its width spans
``crack_pixels`` pixels of the image (``resolving_distance``: 171 mm for a 1 mm crack in the
720-pixel image): found from the camera's geometry, not from the scene's marks.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from springworm_sim.mission.inspection import Optics, camera_view, fixture_hits, sight_hits
from springworm_sim.params import ParamError
from springworm_sim.params.fields import check_ranges
from springworm_sim.scenes.vessel import Crack, VesselLayout, ring_points

CHUNK = 256  # frames evaluated at once: (frames, welds, points) arrays stay a few MB


@dataclass(frozen=True)
class Camera:
    """When a frame images a point of a weld ring, and how finely the rings are sampled."""

    focus_min: float = 0.03  # m: a borescope module's near limit of sharp focus
    focus_max: float = 0.20  # m: its far limit, where a 0.2 mm crack still spans a few pixels
    max_incidence_deg: float = 60.0  # the face foreshortened to half, the lamp glancing off
    ring_points: int = 36  # points round each ring: 10 degrees, 10 mm of a 57 mm ring apart
    image_height: int = 720  # px: the head camera's pictures (960 x 720)
    crack_pixels: float = 3.0  # px a crack's width must span to be seen as a crack, not noise

    def __post_init__(self) -> None:
        limits = {
            "focus_min": (0.0, 1.0),
            "focus_max": (0.001, 5.0),
            "max_incidence_deg": (0.0, 90.0),
            "ring_points": (4, 720),
            "image_height": (16, 10000),
            "crack_pixels": (0.5, 100.0),
        }
        check_ranges(self, "camera", limits)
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
    """``count`` points round each weld ring, evenly from +x, with the fillet's normals."""
    angles = 2 * math.pi * np.arange(count) / count
    points, normals = ring_points(layout, np.arange(len(layout.labels))[:, None], angles[None])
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
    camera = camera or Camera()
    rings = weld_rings(layout, camera.ring_points)
    shape = rings.points.shape[:2]
    flat = rings.points.reshape(-1, 3), rings.normals.reshape(-1, 3)
    return imaged(positions, frames, *flat, layout, optics, camera).reshape(shape)


def cracks_found(
    positions: np.ndarray,
    frames: np.ndarray,
    layout: VesselLayout,
    cracks: Sequence[Crack],
    optics: Optics | None = None,
    camera: Camera | None = None,
) -> np.ndarray:
    """Which cracks (c,) the camera imaged close enough for the crack's width to span
    ``Camera.crack_pixels`` pixels of its image (``resolving_distance``), and as a ring point
    is imaged: from geometry and the camera model, not from the scene's marks."""
    optics, camera = optics or Optics(), camera or Camera()
    if not cracks:
        return np.zeros(0, bool)
    points, normals = ring_points(layout, [c.weld for c in cracks], [c.angle for c in cracks])
    reach = [resolving_distance(c.width, optics, camera) for c in cracks]
    return imaged(positions, frames, points, normals, layout, optics, camera, np.array(reach))


def resolving_distance(width: float, optics: Optics, camera: Camera) -> float:
    """How far (m) the camera can be for a mark ``width`` wide to span ``crack_pixels`` pixels:
    a pixel covers 2 d tan(fovy / 2) / image_height at distance d."""
    pixel_per_m = camera.image_height / (2 * math.tan(optics.fovy / 2))
    return width * pixel_per_m / camera.crack_pixels


def imaged(
    positions: np.ndarray,
    frames: np.ndarray,
    points: np.ndarray,
    normals: np.ndarray,
    layout: VesselLayout,
    optics: Optics | None = None,
    camera: Camera | None = None,
    reach: np.ndarray | None = None,
) -> np.ndarray:
    """Which surface points (p, 3) with outward normals (p, 3) any camera pose images, as the
    module says; ``reach`` (p,) caps each point's distance further (m)."""
    optics, camera = optics or Optics(), camera or Camera()
    positions = np.asarray(positions, float).reshape(-1, 3)
    frames = np.asarray(frames, float).reshape(-1, 3, 3)
    far = np.full(len(points), min(camera.focus_max, optics.lamp_range))
    if reach is not None:
        far = np.minimum(far, reach)
    seen = np.zeros(len(points), bool)
    for start in range(0, len(positions), CHUNK):
        cams, axes = positions[start : start + CHUNK], frames[start : start + CHUNK]
        seen |= _imaged(cams, axes, points, normals, far, layout, optics, camera)
    return seen


def _imaged(
    positions: np.ndarray,
    frames: np.ndarray,
    points: np.ndarray,
    normals: np.ndarray,
    far: np.ndarray,
    layout: VesselLayout,
    optics: Optics,
    camera: Camera,
) -> np.ndarray:
    """Which points (p,) any of these frames images."""
    view = camera_view(positions, frames, points, normals, optics)
    ok = (
        view.in_image
        & (view.off_axis <= optics.lamp_cutoff)
        & (view.distance >= camera.focus_min)
        & (view.distance <= far[None])
        & (view.facing >= math.cos(math.radians(camera.max_incidence_deg)))
    )
    n, p = np.nonzero(ok)
    # a ring point lies just outside its own nozzle, which hides it only from the far side
    cams, targets = positions[n], points[p]
    ok[n, p] = ~(
        sight_hits(layout, cams, targets).any(axis=1) | fixture_hits(layout, cams, targets)
    )
    seen: np.ndarray = ok.any(axis=0)
    return seen
