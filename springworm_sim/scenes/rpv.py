"""Scene ``rpv``: a 1:1 reactor pressure vessel closure head, the article's inspection mission.

World frame: the head's sphere is centred at the origin, its top (the pole) at z = head_radius.

- Head: a steel sphere (ferromagnetic; the magnets see its curvature 1/head_radius).
- CRDM nozzles: vertical cylinders on a square lattice of pitch ``nozzle_pitch`` centred on the
  pole, ``nozzle_rings`` rows and columns out from the centre nozzle and cut to a circle of
  (rings + 1/2) pitches, as real heads are round: 37 nozzles for 3 rings. Geoms ``nozzle_i_j``,
  i along x and j along y, 0 .. 2 rings (the pole's nozzle is ``nozzle_3_3`` for 3 rings).
- Welds: a ring of capsules along the curve where each nozzle meets the head, geoms
  ``weld_i_j_k``, and a site ``weld_i_j`` at the weld's centre (where the nozzle's axis meets the
  head) with its z axis along the head's normal there. Nozzles (Alloy 600) and their J-groove
  welds (Alloy 82/182) are not ferromagnetic: the magnets never pull on them, the worm collides
  with them.
- Round wall: steel box segments around the vertical circle of radius ``wall_radius`` (inner
  face), standing on the head, with a round hole of ``hole_diameter`` at its foot (site
  ``access_hole``, z axis through the hole towards the pole; the stepped edge is made of thin
  slabs).
- Start: the worm lies on the head below the hole, midway between its claws at ``start_deg``
  from the pole, heading up towards it, in the middle of the lattice corridor y = pitch / 2.
- Darkness: no sky, no lights, the headlight off: only the worm's head lamp lights the head. A
  fixed camera ``overview`` looks down on the route from above the head.

``vessel_layout`` gives the same geometry as arrays, for the route planner and the inspection.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, fields

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from springworm_sim.params import ParamError, Params
from springworm_sim.scenes.base import (
    STEEL_RGBA,
    Scene,
    Sphere,
    add_surface,
    attach_worm,
    new_world,
)
from springworm_sim.scenes.terrains import sphere_pose

NOZZLE_RGBA = (0.62, 0.63, 0.62, 1.0)  # Alloy 600, brighter than the head's steel
WELD_RGBA = (0.55, 0.45, 0.32, 1.0)  # weld metal, bronze-tinted so the camera picks it out
WALL_SEGMENTS = 48  # box segments around the wall's circle
WALL_THICKNESS = 0.02  # m
WALL_HEIGHT = 0.8  # m above the head where the wall meets it: over the nozzles' tops
WELD_CAPSULES = 12  # capsules around each weld ring
HOLE_SLABS = 10  # horizontal slabs framing the round hole
SINK = 0.01  # m each nozzle and the wall reach into the head below their lowest contact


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
        for f in fields(self):
            value, (lo, hi) = getattr(self, f.name), limits[f.name]
            if not lo <= value <= hi:
                raise ParamError(f"rpv.{f.name}: must be in [{lo:g}, {hi:g}], got {value!r}")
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


@dataclass(frozen=True)
class RpvScene(Scene):
    """The reactor head: a scene with the vessel's nozzles, welds, start and hole."""

    vessel: VesselLayout = field(kw_only=True)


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


def rpv(
    params: Params,
    payload: float = 0.0,
    head_radius: float = RpvGeometry.head_radius,
    nozzle_diameter: float = RpvGeometry.nozzle_diameter,
    nozzle_pitch: float = RpvGeometry.nozzle_pitch,
    nozzle_rings: float = RpvGeometry.nozzle_rings,
    nozzle_height: float = RpvGeometry.nozzle_height,
    weld_size: float = RpvGeometry.weld_size,
    wall_radius: float = RpvGeometry.wall_radius,
    hole_diameter: float = RpvGeometry.hole_diameter,
    start_deg: float = RpvGeometry.start_deg,
) -> Scene:
    """The closure head with its CRDM nozzles, welds and wall, dark; the worm at the start."""
    layout = vessel_layout(
        RpvGeometry(
            head_radius,
            nozzle_diameter,
            nozzle_pitch,
            nozzle_rings,
            nozzle_height,
            weld_size,
            wall_radius,
            hole_diameter,
            start_deg,
        )
    )
    spec = new_world("rpv", params, lit=False)
    spec.stat.center = list((layout.start + np.array([0.0, 0.0, head_radius])) / 2)
    spec.stat.extent = 1.0
    world = spec.worldbody
    add_surface(
        world,
        params,
        True,
        1 / head_radius,
        name="head",
        type=mujoco.mjtGeom.mjGEOM_SPHERE,
        size=[head_radius, 0, 0],
        material="steel",
    )
    for k, label in enumerate(layout.labels):
        _add_nozzle(world, params, layout, k, label)
    _add_wall(world, params, layout, hole_diameter)
    top = layout.feet[:, 2].max() + 1.6
    mid = (layout.start[:2] + layout.feet[np.argmax(layout.feet[:, 2]), :2]) / 2
    world.add_camera(
        name="overview", pos=[mid[0], mid[1], top], xyaxes=[0, 1, 0, -1, 0, 0], fovy=45.0
    )
    start = layout.start
    polar = math.acos(start[2] / head_radius)
    attach_worm(
        spec,
        params,
        payload,
        *sphere_pose(params, head_radius, polar, math.atan2(start[1], start[0])),
    )
    return RpvScene("rpv", spec, layout.surface, params, vessel=layout)


def _add_nozzle(
    world: mujoco.MjsBody, params: Params, layout: VesselLayout, k: int, label: str
) -> None:
    """Nozzle k, sunk into the head below its lowest contact, its weld ring and weld site."""
    (cx, cy), foot, normal = layout.axes[k], layout.feet[k], layout.normals[k]
    rho = math.hypot(cx, cy)
    bottom = float(layout.head_z(rho + layout.nozzle_radius, 0.0)) - SINK
    top = foot[2] + layout.nozzle_height
    add_surface(
        world,
        params,
        False,
        name=f"nozzle_{label}",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        pos=[cx, cy, (top + bottom) / 2],
        size=[layout.nozzle_radius, (top - bottom) / 2, 0],
        rgba=NOZZLE_RGBA,
    )
    angles = np.linspace(0.0, 2 * math.pi, WELD_CAPSULES + 1)
    x = cx + layout.weld_radius * np.cos(angles)
    y = cy + layout.weld_radius * np.sin(angles)
    ring = np.column_stack([x, y, layout.head_z(x, y)])
    for n, (a, b) in enumerate(itertools.pairwise(ring)):
        add_surface(
            world,
            params,
            False,
            name=f"weld_{label}_{n}",
            type=mujoco.mjtGeom.mjGEOM_CAPSULE,
            fromto=[*a, *b],
            size=[layout.weld_size / 2, 0, 0],
            rgba=WELD_RGBA,
        )
    zaxis = np.array([0.0, 0.0, 1.0])
    xaxis = np.cross(zaxis, normal) if rho > 0 else np.array([1.0, 0.0, 0.0])
    xaxis /= np.linalg.norm(xaxis)
    world.add_site(
        name=f"weld_{label}",
        pos=list(foot),
        xyaxes=[*xaxis, *np.cross(normal, xaxis)],
        size=[layout.weld_radius, 0, 0],
        rgba=[1.0, 0.2, 0.2, 0.0],
        group=3,
    )


def _add_wall(
    world: mujoco.MjsBody, params: Params, layout: VesselLayout, hole_diameter: float
) -> None:
    """The round wall, one segment facing the start holding the access hole."""
    outer = layout.wall_radius + WALL_THICKNESS
    bottom = float(layout.head_z(outer, 0.0)) - SINK
    top = float(layout.head_z(layout.wall_radius, 0.0)) + WALL_HEIGHT
    width = 2 * outer * math.tan(math.pi / WALL_SEGMENTS)
    facing = math.atan2(layout.hole[1], layout.hole[0])
    hole_z, r = layout.hole[2], hole_diameter / 2
    # (tangential offset, z bottom, half width, z top) of each box; segment 0 has the hole.
    boxes = [(k, 0.0, bottom, width / 2, top) for k in range(1, WALL_SEGMENTS)]
    boxes += [(0, 0.0, bottom, width / 2, hole_z - r), (0, 0.0, hole_z + r, width / 2, top)]
    slab = 2 * r / HOLE_SLABS
    for n in range(HOLE_SLABS):
        z0 = hole_z - r + n * slab
        chord = math.sqrt(r**2 - (z0 + slab / 2 - hole_z) ** 2)
        side = (width / 2 - chord) / 2
        boxes += [(0, s * (chord + side), z0, side, z0 + slab) for s in (-1, 1)]
    for n, (k, offset, z0, half, z1) in enumerate(boxes):
        a = facing + 2 * math.pi * k / WALL_SEGMENTS
        radial = np.array([math.cos(a), math.sin(a), 0.0])
        tangent = np.array([-math.sin(a), math.cos(a), 0.0])
        centre = radial * (layout.wall_radius + WALL_THICKNESS / 2) + tangent * offset
        add_surface(
            world,
            params,
            True,
            name=f"wall_{n}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            pos=[*centre[:2], (z0 + z1) / 2],
            quat=[math.cos(a / 2), 0, 0, math.sin(a / 2)],
            size=[WALL_THICKNESS / 2, half, (z1 - z0) / 2],
            rgba=STEEL_RGBA,
        )
    inward = -layout.hole[:2] / np.linalg.norm(layout.hole[:2])
    world.add_site(
        name="access_hole",
        pos=list(layout.hole),
        zaxis=[*inward, 0.0],
        size=[r, 0, 0],
        rgba=[1.0, 1.0, 1.0, 0.0],
        group=3,
    )
