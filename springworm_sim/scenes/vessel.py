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
  the head, ``wall_thickness`` thick, with a round hole of ``hole_diameter`` at azimuth
  ``hole_deg``, its axis horizontal and radial.
- The ports (``scenes.port``): two holes, at ``hole_deg`` and ``hole2_deg``; a hole's centre is
  ``sill_depth`` above the level of a shelf that meets the head ``shelf_length`` inside the
  wall. With ``entry`` (1 or 2) the deployment fixture is in place in that port: a steel deck
  at that level from a launch plate outside, through the hole (its sill fills the hole's lower
  segment) to the head, and the worm starts on the launch plate.
- Start: midway between the worm's claws at ``start_deg`` from the pole, in the middle of the
  lattice corridor y = pitch / 2; with ``entry``, on the launch plate outside the hole, heading
  in, and the inspection starts at ``VesselLayout.inside``, on the head just past the shelf.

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

DECK_WIDTH = 0.10  # m: the fixture's deck, under its guides, clear of the outer nozzles
# either side of its end
LAUNCH_SETBACK = 0.145  # m from the wall's outer face to the worm's centre at the start: its
# head claw's front 40 mm short of the wall
INSIDE_SETBACK = 0.16  # m in from the shelf's end at least: the whole 206 mm worm on the
# head, 20 mm clear of the deck with its top leaning out 30 mm
ON_LINE = 0.015  # m: a lattice crossing this near the hole's line is where the inspection starts
WALL_STEP_DEG = 7.5  # degrees: the wall is built of 48 segments, a hole in one of them
HOLE_DEG = 11.3  # degrees: the hole's line runs in between the outer nozzles to the crossing
# of the lattice corridors x = 5 pitch / 2, y = pitch / 2


@dataclass(frozen=True, eq=False)
class Port:
    """The access hole and its deployment fixture (world frame, m); one is itself only (its
    arrays compare by element), so that it keys caches."""

    centre: np.ndarray  # (3,) the hole's centre, mid-wall
    inward: np.ndarray  # (3,) horizontal unit vector along the hole's axis, towards the pole
    radius: float  # the hole's
    deck_z: float  # height of the deck (the sill's top and the shelf's)
    wall_inner: float  # horizontal distance of the wall's inner face from the vessel's axis
    wall_outer: float  # ... and of its outer face
    shelf_end: float  # ... of where the head rises through the deck
    fixture: bool  # whether the deck is in place (``RpvGeometry.entry``)

    def deck_gap(self, points: np.ndarray) -> np.ndarray:
        """Horizontal distance (m) from points (n, 2) in the top view to the deck's footprint
        (``DECK_WIDTH`` wide, from the shelf's end out), negative inside it; inf without the
        fixture."""
        if not self.fixture:
            return np.full(len(points), np.inf)
        line = -self.inward[:2]
        along = points @ line
        across = np.abs(points @ [-line[1], line[0]]) - DECK_WIDTH / 2
        short = self.shelf_end - along
        outside = np.hypot(np.maximum(short, 0.0), np.maximum(across, 0.0))
        gap: np.ndarray = np.where((short < 0) & (across < 0), np.maximum(short, across), outside)
        return gap

    def at(self, radius: float, height: float = 0.0) -> np.ndarray:
        """(3,) the point on the hole's axis line ``radius`` from the vessel's axis, ``height``
        above the deck."""
        point: np.ndarray = -self.inward * radius
        point[2] = self.deck_z + height
        return point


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
    hole_deg: float = HOLE_DEG  # azimuth of the hole (port 1)
    hole2_deg: float = HOLE_DEG + 90.0  # and of a second one (port 2), a quarter round
    # the wall: where the fixture in port 1 shades the nozzles either side of it, the worm
    # sees them from sorties by port 2
    wall_thickness: float = 0.02  # issue: a 20 mm wall
    # The hole stays 100 mm, but its height is the mock-up's, not the article's (which shows
    # none): the 65 x 74 mm worm (98.9 mm diagonal) passes a 100 mm circle only level and
    # centred within a millimetre, so the port is a deployment fixture's: a level deck through
    # the hole, long enough inside for the whole worm to be through before it climbs the head.
    shelf_length: float = 0.30  # m from the wall's inner face to where the head meets the deck
    sill_depth: float = 0.037  # m from the hole's centre down to the deck: a 67.3 mm floor,
    # the worm's upper corners 0.7 mm inside the circle
    entry: float = 0.0  # 1 or 2: the fixture in place in that port and the worm outside on its
    # launch plate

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
            "hole_deg": (-180.0, 180.0),
            "hole2_deg": (-180.0, 180.0),
            "wall_thickness": (0.002, 0.2),
            "shelf_length": (0.0, 0.5 * self.wall_radius),
            "sill_depth": (0.0, 0.5 * self.hole_diameter),
            "entry": (0.0, 2.0),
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
        if self.entry not in (0.0, 1.0, 2.0):
            raise ParamError(f"rpv.entry: must be 0 (none), 1 or 2 (the port), got {self.entry:g}")
        apart = (self.hole2_deg - self.hole_deg) / WALL_STEP_DEG
        if abs(apart - round(apart)) > 1e-6 or round(apart) % round(360 / WALL_STEP_DEG) == 0:
            raise ParamError(
                f"rpv.hole2_deg: must differ from hole_deg ({self.hole_deg:g}) by a non-zero "
                f"whole number of the wall's {WALL_STEP_DEG:g} degree segments, got "
                f"{self.hole2_deg:g}"
            )
        if self.start_radius >= self.wall_radius:
            raise ParamError(
                f"rpv.start_deg: the start must lie inside the wall (< "
                f"{math.degrees(math.asin(self.wall_radius / self.head_radius)):.1f}"
                f" degrees), got {self.start_deg:g}"
            )

    @property
    def deck_z(self) -> float:
        """Height (m) of the deck: where the head is, ``shelf_length`` inside the wall."""
        return math.sqrt(self.head_radius**2 - (self.wall_radius - self.shelf_length) ** 2)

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
    port: Port
    inside: np.ndarray  # (3,) where the inspection starts: the start, or with the fixture the
    # point on the head where the worm, come in, has its tail claw just off the deck
    ports: tuple[Port, ...]  # every access hole; ``port`` is the one in use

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


WAY_IN_ROOM = 0.0525  # m from the way in's line to a nozzle's weld: half the worm and 20 mm


def _check_way_in(g: RpvGeometry, port: Port, inside: float, axes: np.ndarray) -> None:
    """One clear error if the way in, along the hole's line from the wall to where the
    inspection starts (and half a worm on), passes nearer a nozzle's weld than
    ``WAY_IN_ROOM``."""
    radii = np.linspace(inside - 0.103, port.wall_outer, 200)
    line = radii[:, None] * -port.inward[None, :2]
    gaps = np.linalg.norm(line[:, None] - axes[None], axis=2) - g.nozzle_diameter / 2 - g.weld_size
    if gaps.min() < WAY_IN_ROOM:
        deg = g.hole2_deg if g.entry == 2 else g.hole_deg
        raise ParamError(
            f"rpv.hole{'2' if g.entry == 2 else ''}_deg: the way in from the hole at {deg:g} "
            f"degrees passes {max(gaps.min(), 0) * 1e3:.0f} mm from a nozzle's weld; it needs "
            f"{WAY_IN_ROOM * 1e3:.1f} mm (between the outer nozzles: 8 to 11 degrees on the "
            f"article's head, or that a quarter round)"
        )


def _inside_radius(port: Port, pitch: float, rings: int) -> float:
    """Where on the hole's line the inspection starts (distance from the vessel's axis):
    ``INSIDE_SETBACK`` in from the shelf's end, or further in by up to a pitch and a half at a
    lattice crossing within ``ON_LINE`` of the line (where the worm has the most room)."""
    half = np.arange(-rings - 1, rings + 1) + 0.5
    crossings = np.stack(np.meshgrid(half, half), -1).reshape(-1, 2) * pitch
    line = -port.inward[:2]
    along = crossings @ line
    off = np.abs(crossings @ [-line[1], line[0]])
    near = port.shelf_end - INSIDE_SETBACK
    fits = (along <= near) & (along >= near - 1.5 * pitch) & (off <= ON_LINE)
    if not fits.any():
        return near
    return float(along[fits][np.argmin(off[fits])])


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
    ports = tuple(_port(g, deg, g.entry == n) for n, deg in enumerate((g.hole_deg, g.hole2_deg), 1))
    port = ports[1] if g.entry == 2 else ports[0]
    inward = port.inward
    inside = start
    if port.fixture:
        start = port.at(port.wall_outer + LAUNCH_SETBACK)
        r = _inside_radius(port, g.nozzle_pitch, rings)
        inside = -inward * r
        inside[2] = math.sqrt(radius**2 - r**2)
        _check_way_in(g, port, r, axes)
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
        port.centre,
        port,
        inside,
        ports,
    )


def _port(g: RpvGeometry, azimuth_deg: float, fixture: bool) -> Port:
    """The port at ``azimuth_deg`` round the wall, with its fixture in place or not."""
    azimuth = math.radians(azimuth_deg)
    inward = -np.array([math.cos(azimuth), math.sin(azimuth), 0.0])
    return Port(
        -inward * (g.wall_radius + g.wall_thickness / 2) + [0.0, 0.0, g.deck_z + g.sill_depth],
        inward,
        g.hole_diameter / 2,
        g.deck_z,
        g.wall_radius,
        g.wall_radius + g.wall_thickness,
        g.wall_radius - g.shelf_length,
        fixture,
    )
