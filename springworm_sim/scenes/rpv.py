"""Scene ``rpv``: a 1:1 reactor pressure vessel closure head, the article's inspection mission.

The head's geometry, its world frame and its layout are ``scenes.vessel``'s; this module builds
them, importable from here as well (``RpvGeometry``, ``VesselLayout``, ``vessel_layout``):

- Head: a steel sphere geom ``head``.
- CRDM nozzles: cylinders ``nozzle_i_j``, sunk into the head below their lowest contact.
- Welds: a ring of capsules ``weld_i_j_k`` along the curve where each nozzle meets the head, and
  a site ``weld_i_j`` at the weld's centre with its z axis along the head's normal there. The
  magnets never pull on nozzles or welds; the worm collides with them.
- Round wall: steel box segments around the wall's circle, with the access hole at its foot
  (site ``access_hole``, z axis through the hole towards the pole; the stepped edge is made of
  thin slabs).
- Start: the worm lies on the head at the layout's start, heading up towards the pole.
- Darkness: no sky, no lights, the headlight off: only the worm's head lamp lights the head. A
  fixed camera ``overview`` looks down on the route from above the head.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.params import ParamError, Params
from springworm_sim.scenes.base import STEEL_RGBA, Scene, add_surface, attach_worm, new_world
from springworm_sim.scenes.port import RIM_DEPTH, add_deck, add_rim
from springworm_sim.scenes.surfaces import Decked, Surface
from springworm_sim.scenes.terrains import claw_span, sphere_pose, straddle_pose
from springworm_sim.scenes.vessel import (
    DECK_WIDTH,
    Crack,
    RpvGeometry,
    VesselLayout,
    place_cracks,
    ring_points,
    vessel_layout,
)

NOZZLE_RGBA = (0.62, 0.63, 0.62, 1.0)  # Alloy 600, brighter than the head's steel
WELD_RGBA = (0.55, 0.45, 0.32, 1.0)  # weld metal, bronze-tinted so the camera picks it out
CRACK_RGBA = (0.04, 0.03, 0.03, 1.0)  # a crack's dark line
WALL_SEGMENTS = 48  # box segments around the wall's circle
WALL_HEIGHT = 0.8  # m above the head where the wall meets it: over the nozzles' tops
WELD_CAPSULES = 12  # capsules around each weld ring
SINK = 0.01  # m each nozzle and the wall reach into the head below their lowest contact


@dataclass(frozen=True)
class RpvScene(Scene):
    """The reactor head: a scene with the vessel's nozzles, welds, start and hole."""

    vessel: VesselLayout = field(kw_only=True)
    cracks: tuple[Crack, ...] = field(default=(), kw_only=True)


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
    hole_deg: float = RpvGeometry.hole_deg,
    hole2_deg: float = RpvGeometry.hole2_deg,
    wall_thickness: float = RpvGeometry.wall_thickness,
    shelf_length: float = RpvGeometry.shelf_length,
    sill_depth: float = RpvGeometry.sill_depth,
    entry: float = RpvGeometry.entry,
    cracks: float = 0,
    crack_seed: float = 0,
) -> Scene:
    """The closure head with its CRDM nozzles, welds and wall, dark; the worm at the start;
    ``cracks`` synthetic cracks on random welds, placed by ``crack_seed``."""
    if cracks != int(cracks) or crack_seed != int(crack_seed) or crack_seed < 0:
        raise ParamError(
            f"--scene rpv: cracks and crack_seed must be whole numbers >= 0, "
            f"got {cracks:g} and {crack_seed:g}"
        )
    geometry = RpvGeometry(
        head_radius,
        nozzle_diameter,
        nozzle_pitch,
        nozzle_rings,
        nozzle_height,
        weld_size,
        wall_radius,
        hole_diameter,
        start_deg,
        hole_deg,
        hole2_deg,
        wall_thickness,
        shelf_length,
        sill_depth,
        entry,
    )
    return _rpv_scene(params, payload, geometry, int(cracks), int(crack_seed))


def _rpv_scene(
    params: Params, payload: float, geometry: RpvGeometry, count: int, seed: int
) -> RpvScene:
    """The dark world of the closure head ``geometry``, the worm attached at its start, with
    ``count`` cracks placed by ``seed``."""
    layout = vessel_layout(geometry)
    cracks = place_cracks(layout, count, seed)
    head_radius = geometry.head_radius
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
    _add_wall(world, params, layout, geometry.hole_diameter)
    add_rim(world, params, layout)
    add_deck(world, params, layout)
    _add_cracks(world, layout, cracks)
    _add_overview(world, layout)
    attach_worm(spec, params, payload, *_start_pose(params, layout))
    return RpvScene("rpv", spec, _surface(layout), params, vessel=layout, cracks=cracks)


def _surface(layout: VesselLayout) -> Surface:
    """The surface the worm moves on: the head, and the fixture's deck if it is in place."""
    port = layout.port
    if not port.fixture:
        return layout.surface
    return Decked(layout.surface, port.deck_z, port.inward, port.shelf_end, DECK_WIDTH / 2)


def _start_pose(params: Params, layout: VesselLayout) -> tuple[np.ndarray, np.ndarray]:
    """The worm's tail frame at the start: on the head heading up, or on the launch plate
    heading in through the hole."""
    start = layout.start
    if not layout.port.fixture:
        polar = math.acos(start[2] / layout.head_radius)
        return sphere_pose(params, layout.head_radius, polar, math.atan2(start[1], start[0]))
    half = claw_span(params) / 2 * layout.port.inward
    return straddle_pose(params, start - half, start + half, np.array([0.0, 0.0, 1.0]))


def _add_cracks(world: mujoco.MjsBody, layout: VesselLayout, cracks: tuple[Crack, ...]) -> None:
    """Each crack as a thin dark mark on its weld's face, along the ring: drawn only (the
    inspection finds it from the camera's geometry, not from this)."""
    if not cracks:
        return
    points, normals = ring_points(layout, [c.weld for c in cracks], [c.angle for c in cracks])
    for n, (crack, point, normal) in enumerate(zip(cracks, points, normals, strict=True)):
        along = np.array([-math.sin(crack.angle), math.cos(crack.angle), 0.0])
        face = point + normal * layout.weld_size / 2
        world.add_geom(
            name=f"crack_{n}",
            type=mujoco.mjtGeom.mjGEOM_CAPSULE,
            fromto=[*(face - along * crack.length / 2), *(face + along * crack.length / 2)],
            size=[crack.width / 2, 0, 0],
            rgba=CRACK_RGBA,
            contype=0,
            conaffinity=0,
            group=names.GROUP_SCENE,
        )


def _add_overview(world: mujoco.MjsBody, layout: VesselLayout) -> None:
    """The fixed camera ``overview``, looking down on the route from above the head."""
    top = layout.feet[:, 2].max() + 1.6
    mid = (layout.start[:2] + layout.feet[np.argmax(layout.feet[:, 2]), :2]) / 2
    world.add_camera(
        name=names.OVERVIEW_CAMERA, pos=[mid[0], mid[1], top], xyaxes=[0, 1, 0, -1, 0, 0], fovy=45.0
    )


def _add_nozzle(
    world: mujoco.MjsBody, params: Params, layout: VesselLayout, k: int, label: str
) -> None:
    """Nozzle k, sunk into the head below its lowest contact, its weld ring and weld site."""
    (cx, cy), foot = layout.axes[k], layout.feet[k]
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
    _add_weld_ring(world, params, layout, k, label)
    _add_weld_site(world, layout, k, label)


def _add_weld_ring(
    world: mujoco.MjsBody, params: Params, layout: VesselLayout, k: int, label: str
) -> None:
    """Nozzle k's weld: a ring of capsules along the curve where the nozzle meets the head."""
    cx, cy = layout.axes[k]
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


def _add_weld_site(world: mujoco.MjsBody, layout: VesselLayout, k: int, label: str) -> None:
    """Nozzle k's weld site at the weld's centre, its z axis along the head's normal there."""
    (cx, cy), foot, normal = layout.axes[k], layout.feet[k], layout.normals[k]
    zaxis = np.array([0.0, 0.0, 1.0])
    xaxis = np.cross(zaxis, normal) if math.hypot(cx, cy) > 0 else np.array([1.0, 0.0, 0.0])
    xaxis /= np.linalg.norm(xaxis)
    world.add_site(
        name=f"weld_{label}",
        pos=list(foot),
        xyaxes=[*xaxis, *np.cross(normal, xaxis)],
        size=[layout.weld_radius, 0, 0],
        rgba=[1.0, 0.2, 0.2, 0.0],
        group=3,
    )


# A wall box: (segment, tangential offset, z bottom, half width, z top); segment 0 faces the
# start and holds the hole.
WallBox = tuple[int, float, float, float, float]


def _wall_boxes(layout: VesselLayout, hole_diameter: float) -> list[WallBox]:
    """The wall's boxes: a full-height one for each segment but the holes', each of which has
    one below the hole, one above and one each side of the square cut round it (the rim,
    ``scenes.port``, fills the square round the circle)."""
    outer = layout.port.wall_outer
    bottom = float(layout.head_z(outer, 0.0)) - SINK
    top = float(layout.head_z(layout.wall_radius, 0.0)) + WALL_HEIGHT
    width = 2 * outer * math.tan(math.pi / WALL_SEGMENTS)
    hole_z, r = layout.hole[2], hole_diameter / 2 + RIM_DEPTH
    side = (width / 2 - r) / 2
    holes = _hole_segments(layout)
    boxes = [(k, 0.0, bottom, width / 2, top) for k in range(WALL_SEGMENTS) if k not in holes]
    for k in holes:
        boxes += [(k, 0.0, bottom, width / 2, hole_z - r), (k, 0.0, hole_z + r, width / 2, top)]
        boxes += [(k, s * (r + side), hole_z - r, side, hole_z + r) for s in (-1, 1)]
    return boxes


def _hole_segments(layout: VesselLayout) -> list[int]:
    """The wall segments holding the ports' holes, counted round from the first port's."""
    first = math.atan2(-layout.ports[0].inward[1], -layout.ports[0].inward[0])
    step = 2 * math.pi / WALL_SEGMENTS
    return [
        round((math.atan2(-p.inward[1], -p.inward[0]) - first) / step) % WALL_SEGMENTS
        for p in layout.ports
    ]


def _add_wall(
    world: mujoco.MjsBody, params: Params, layout: VesselLayout, hole_diameter: float
) -> None:
    """The round wall, a segment facing each port holding its hole; the site
    ``access_hole`` at the one in use."""
    facing = math.atan2(-layout.ports[0].inward[1], -layout.ports[0].inward[0])
    for n, (k, offset, z0, half, z1) in enumerate(_wall_boxes(layout, hole_diameter)):
        a = facing + 2 * math.pi * k / WALL_SEGMENTS
        radial = np.array([math.cos(a), math.sin(a), 0.0])
        tangent = np.array([-math.sin(a), math.cos(a), 0.0])
        centre = radial * (layout.wall_radius + layout.port.wall_outer) / 2 + tangent * offset
        add_surface(
            world,
            params,
            True,
            name=f"wall_{n}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            pos=[*centre[:2], (z0 + z1) / 2],
            quat=[math.cos(a / 2), 0, 0, math.sin(a / 2)],
            size=[(layout.port.wall_outer - layout.wall_radius) / 2, half, (z1 - z0) / 2],
            rgba=STEEL_RGBA,
        )
    inward = -layout.hole[:2] / np.linalg.norm(layout.hole[:2])
    world.add_site(
        name="access_hole",
        pos=list(layout.hole),
        zaxis=[*inward, 0.0],
        size=[hole_diameter / 2, 0, 0],
        rgba=[1.0, 1.0, 1.0, 0.0],
        group=3,
    )
