"""The reactor pressure vessel's closure head as data: its dimensions and its layout.

World frame: the head's sphere is centred at the origin, its top (the pole) at z = head_radius.

- Head: a steel sphere (ferromagnetic; the magnets see its curvature 1/head_radius).
- CRDM nozzles: vertical cylinders on a square lattice of pitch ``nozzle_pitch`` centred on the
  pole, ``nozzle_rings`` rows and columns out from the centre nozzle and cut to a circle of
  (rings + 1/2) pitches, as real heads are round: 37 nozzles for 3 rings. Labels ``i_j``,
  i along x and j along y, 0 .. 2 rings (the pole's nozzle is ``3_3`` for 3 rings).
- Welds: a ring where each nozzle meets the head, its centre where the nozzle's axis meets the
  head. Nozzles (Alloy 600) and their J-groove welds (Alloy 82/182) are not ferromagnetic.
- Round wall: around the vertical circle of radius ``wall_radius`` (inner face), standing on
  the head, with a round hole of ``hole_diameter`` at its foot.
- Start: midway between the worm's claws at ``start_deg`` from the pole, in the middle of the
  lattice corridor y = pitch / 2.

``RpvGeometry`` holds the dimensions and checks them; ``vessel_layout`` gives the geometry as
arrays, which ``scenes.rpv`` builds and the route planner and the inspection read.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from springworm_sim.params import ParamError
from springworm_sim.params.fields import check_ranges
from springworm_sim.scenes.surfaces import Sphere


@dataclass(frozen=True)
class RpvGeometry:
    """The closure head's dimensions (m, degrees for angles); defaults: the article's mock-up."""

    head_radius: float = 2.178  # article: spherical closure head R 2178 mm
    nozzle_diameter: float = 0.102  # article: CRDM nozzles 102 mm diameter
    nozzle_pitch: float = 0.302  # article's "200 mm apart" read as 200 mm of free space
    nozzle_rings: float = 3.0  # lattice rows out from the centre: 37 nozzles, kept modest
    nozzle_height: float = 0.3  # above the head at the axis; the worm is 75 mm tall
    weld_size: float = 0.012  # J-groove weld fillet: the ring's thickness
    wall_radius: float = 1.25  # inner face; clears the outermost nozzles by 0.24 m
    hole_diameter: float = 0.1  # article: entry through a 100 mm hole
    start_deg: float = 29.0  # polar angle of the start: 0.19 m inside the wall

    def __post_init__(self) -> None:
        limits = {
            "head_radius": (0.5, 10.0),
            "nozzle_diameter": (0.01, 0.5),
            "nozzle_pitch": (0.05, 1.0),
            "nozzle_rings": (1.0, 6.0),
            "nozzle_height": (0.05, 2.0),
            "weld_size": (0.002, 0.05),
            "wall_radius": (0.2, 0.9 * self.head_radius),
            "hole_diameter": (0.05, 0.3),
            "start_deg": (1.0, 60.0),
        }
        check_ranges(self, "rpv", limits)
        if self.nozzle_rings != int(self.nozzle_rings):
            raise ParamError(f"rpv.nozzle_rings: must be a whole number, got {self.nozzle_rings}")
        if self.nozzle_diameter + self.weld_size >= self.nozzle_pitch:
            raise ParamError(
                f"rpv.nozzle_diameter: nozzle and weld ({self.nozzle_diameter:g} + "
                f"{self.weld_size:g} m) must be < nozzle_pitch "
                f"({self.nozzle_pitch:g} m)"
            )
        reach = (self.nozzle_rings + 0.5) * self.nozzle_pitch + self.nozzle_diameter
        if self.wall_radius <= reach:
            raise ParamError(
                f"rpv.wall_radius: must be > {reach:g} m to clear the outermost "
                f"nozzles, got {self.wall_radius:g}"
            )
        if self.start_radius >= self.wall_radius:
            raise ParamError(
                f"rpv.start_deg: the start must lie inside the wall (< "
                f"{math.degrees(math.asin(self.wall_radius / self.head_radius)):.1f}"
                f" degrees), got {self.start_deg:g}"
            )

    @property
    def start_radius(self) -> float:
        """Horizontal distance (m) of the start from the vessel's axis."""
        return self.head_radius * math.sin(math.radians(self.start_deg))


@dataclass(frozen=True)
class VesselLayout:
    """The head's geometry as arrays (world frame, m): what the scene builds, the route
    planner avoids and the inspection looks at."""

    head_radius: float
    nozzle_radius: float
    nozzle_height: float  # m above the head, at the axis
    weld_radius: float  # horizontal radius of each weld ring's centre line
    weld_size: float  # the ring's thickness
    wall_radius: float  # the wall's inner face
    labels: tuple[str, ...]  # "i_j" of each nozzle
    axes: np.ndarray  # (k, 2) x, y of each nozzle's vertical axis
    feet: np.ndarray  # (k, 3) where each axis meets the head: the weld's centre
    normals: np.ndarray  # (k, 3) the head's outward normal at each foot
    start: np.ndarray  # (3,) the point on the head midway between the worm's claws
    hole: np.ndarray  # (3,) the access hole's centre

    @property
    def nozzle_names(self) -> tuple[str, ...]:
        return tuple(f"nozzle_{label}" for label in self.labels)

    @property
    def weld_names(self) -> tuple[str, ...]:
        return tuple(f"weld_{label}" for label in self.labels)

    @property
    def wall_polar(self) -> float:
        """Angle (rad) from the pole to where the wall meets the head."""
        return math.asin(self.wall_radius / self.head_radius)

    @property
    def surface(self) -> Sphere:
        return Sphere(np.zeros(3), self.head_radius)

    def head_z(self, x: ArrayLike, y: ArrayLike) -> np.ndarray:
        """Height of the head's surface above points (x, y) (m)."""
        z: np.ndarray = np.sqrt(self.head_radius**2 - np.asarray(x) ** 2 - np.asarray(y) ** 2)
        return z


def ring_points(
    layout: VesselLayout, welds: ArrayLike, angles: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """Points on weld rings (``welds`` indices and ``angles`` about each nozzle's axis, from +x,
    broadcast together) on the head, and the fillet's outward normals there: half-way between
    the horizontal outward direction from the axis and the head's normal. (..., 3) each."""
    welds, angles = np.broadcast_arrays(np.asarray(welds, int), np.asarray(angles, float))
    radial = np.stack([np.cos(angles), np.sin(angles), np.zeros(angles.shape)], axis=-1)
    xy = layout.axes[welds] + layout.weld_radius * radial[..., :2]
    points = np.concatenate([xy, layout.head_z(xy[..., 0], xy[..., 1])[..., None]], axis=-1)
    normals = radial + points / np.linalg.norm(points, axis=-1, keepdims=True)
    normals /= np.linalg.norm(normals, axis=-1, keepdims=True)
    return points, normals


@dataclass(frozen=True)
class Crack:
    """A synthetic crack on a weld: which weld, where round its ring (rad from +x), how long
    along the ring and how wide (m)."""

    weld: int
    angle: float
    length: float
    width: float


CRACK_LENGTH = 0.010  # m: a 10 mm crack along the weld's ring
CRACK_WIDTH = 0.001  # m: the mark's width, as a crack's dark line shows on a weld's face


def place_cracks(layout: VesselLayout, count: int, seed: int) -> tuple[Crack, ...]:
    """``count`` cracks at random places (uniform round the ring) on random welds, from
    ``seed``: the same seed places the same cracks."""
    if count < 0:
        raise ParamError(f"cracks: must be a whole number >= 0, got {count}")
    rng = np.random.default_rng(seed)
    welds = rng.integers(0, len(layout.labels), count)
    angles = rng.uniform(0.0, 2 * math.pi, count)
    return tuple(
        Crack(int(k), float(a), CRACK_LENGTH, CRACK_WIDTH)
        for k, a in zip(welds, angles, strict=True)
    )


def vessel_layout(geometry: RpvGeometry) -> VesselLayout:
    """Nozzle lattice, welds, start and hole of a closure head."""
    g = geometry
    rings = int(g.nozzle_rings)
    lattice = [
        (i, j)
        for i in range(-rings, rings + 1)
        for j in range(-rings, rings + 1)
        if i * i + j * j <= (rings + 0.5) ** 2
    ]
    axes = np.array(lattice, float) * g.nozzle_pitch
    radius = g.head_radius
    feet = np.column_stack([axes, np.sqrt(radius**2 - np.sum(axes**2, axis=1))])
    # The start: in the corridor y = pitch / 2, at start_deg from the pole on the +x side.
    y = g.nozzle_pitch / 2
    x = math.sqrt(g.start_radius**2 - y**2)
    start = np.array([x, y, math.sqrt(radius**2 - g.start_radius**2)])
    out = np.array([x, y, 0.0]) / g.start_radius
    wall_z = math.sqrt(radius**2 - g.wall_radius**2)
    hole = out * g.wall_radius + [0.0, 0.0, wall_z + g.hole_diameter / 2 + 0.005]
    return VesselLayout(
        radius,
        g.nozzle_diameter / 2,
        g.nozzle_height,
        g.nozzle_diameter / 2 + g.weld_size / 2,
        g.weld_size,
        g.wall_radius,
        tuple(f"{i + rings}_{j + rings}" for i, j in lattice),
        axes,
        feet,
        feet / radius,
        start,
        hole,
    )
