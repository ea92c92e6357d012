"""The access port of scene ``rpv``: the round hole in the vessel's wall and, for an entry, the
deployment fixture that carries the worm through it.

- The hole's rim: ``RIM_BOXES`` steel boxes ``rim_N`` round the hole's axis, their inner faces
  tangent to the 100 mm circle (an inscribed polygon would narrow it; this one is 0.2 % wider
  at its corners), filling the square cut in the wall's segment round it.
- The fixture (``RpvGeometry.entry``): a level steel deck ``deck`` along the hole's axis, from a
  launch plate outside the wall, through the hole, where its top is the hole's sill
  ``sill_depth`` below the centre, to where the head rises through it ``shelf_length`` inside.
  A worm 74 mm tall and 65 mm wide passes the 100 mm circle only level and centred within a
  millimetre; the deck keeps it level in the hole, and is long enough inside for the whole worm
  to be through the wall before it climbs onto the head (a concave bend of the head's slope
  there, 27 degrees on the article's head).
- The fixture's guides: low-friction (PTFE-faced) rails ``guide_N`` on the deck, as wide apart
  as the hole's floor, from the launch plate's end to the wall, flaring out over its last
  0.1 m to the wall, and inside from the wall flaring out to the shelf's end. The pilot steers
  in 2 degree steps (the article's angle resolution), which leaves the worm a few millimetres
  off the hole's axis when it comes back down onto the shelf, more than the hole's millimetre
  allows; the flare takes it in and the rails line it up with the hole, as a docking guide
  does. On the way out the tail claw leads, unguided through the wall; the outer guides'
  flare takes it in there. They stand up the plates' sides (``GUIDE_HEIGHT``), so that the
  worm cannot roll over between them; they are lower than the head camera, and they hide
  from it what lies beyond them lower down (``mission.inspection.fixture_hits``).
"""

from __future__ import annotations

import functools
import math

import mujoco
import numpy as np

from springworm_sim.params import Params
from springworm_sim.scenes.base import STEEL_RGBA, add_surface
from springworm_sim.scenes.vessel import DECK_WIDTH, Port, VesselLayout

RIM_BOXES = 36  # round the hole: 10 degrees each
RIM_DEPTH = 0.024  # m from the circle outwards: past the corners of the square cut round it
DECK_THICKNESS = 0.02  # m
LAUNCH_LENGTH = 0.4  # m of deck outside the wall
DECK_SINK = 0.012  # m the deck reaches on into the head past where the head rises through it
DECK_RGBA = (0.36, 0.38, 0.42, 1.0)  # a painted fixture, darker than the wall
GUIDE_HEIGHT = 0.045  # m above the deck: up the claws' sides and the plates' (their lower
# edge is 14 mm up), so that the worm cannot roll more than about 12 degrees between them
# (measured, sortie 8 of the whole inspection between guides 15 mm tall: holding by one
# magnet of its head claw as it crossed the shelf's crease, the worm rolled 70 degrees onto
# its side and jammed in the hole); lower than the head camera, 67 mm up
GUIDE_THICKNESS = 0.008  # m
GUIDE_STRAIGHT = 0.21  # m of straight guide inside the wall before the flare: the worm's
# length, so that it is straight in the guides before its tail reaches the hole
GUIDE_FLARE = 0.01  # m each guide opens out by at the shelf's end, and the outer ones at the
# wall: the tail claw leads on the way out, unguided through the wall (measured, sortie 8 of the
# whole inspection: it reached square outer guide ends 12 to 14 mm off the line and stuck)
OUTER_FLARE = 0.1  # m outside the wall over which the outer guides close in to the hole's floor
GUIDE_FRICTION = 0.1  # PTFE on the claws' metal: the guides steer, they do not hold back
GUIDE_RGBA = (0.9, 0.9, 0.85, 1.0)  # white PTFE


def rim_boxes(port: Port) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Each of the port's rim boxes: its centre, rotation (columns: along the hole's axis,
    round it, away from it) and half sizes."""
    axis = port.inward
    side = np.cross([0.0, 0.0, 1.0], axis)  # horizontal, across the hole
    r = port.radius
    half_width = (r + RIM_DEPTH) * math.tan(math.pi / RIM_BOXES) + 0.001
    half = np.array([(port.wall_outer - port.wall_inner) / 2, half_width, RIM_DEPTH / 2])
    boxes = []
    for n in range(RIM_BOXES):
        a = 2 * math.pi * n / RIM_BOXES
        away = math.cos(a) * side + math.sin(a) * np.array([0.0, 0.0, 1.0])
        round_ = np.cross(away, axis)
        frame = np.column_stack([axis, round_, away])
        boxes.append((port.centre + away * (r + RIM_DEPTH / 2), frame, half))
    return boxes


def add_rim(world: mujoco.MjsBody, params: Params, layout: VesselLayout) -> None:
    """Every hole's rim: steel boxes ``rim_N`` round its circle."""
    boxes = [box for port in layout.ports for box in rim_boxes(port)]
    for n, (centre, frame, half) in enumerate(boxes):
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, frame.ravel())
        _box(world, params, True, f"rim_{n}", centre, quat, half, STEEL_RGBA)


def _box(
    world: mujoco.MjsBody,
    params: Params,
    steel: bool,
    name: str,
    centre: np.ndarray,
    quat: np.ndarray,
    half: np.ndarray,
    rgba: tuple[float, ...],
) -> mujoco.MjsGeom:
    """One of the port's static boxes: steel (the magnets pull on it) or not."""
    return add_surface(
        world,
        params,
        steel,
        name=name,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=list(centre),
        quat=list(quat),
        size=list(half),
        rgba=rgba,
    )


def _yaw(angle: float) -> np.ndarray:
    """The quaternion of a turn by ``angle`` (rad) about the vertical."""
    return np.array([math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)])


def guide_segments(port: Port) -> list[tuple[float, float, float, float]]:
    """The guides' inner faces, each side of the hole's axis: (from, to) as (distance from
    the vessel's axis, half the width between the guides) pairs, outside then inside."""
    half = math.sqrt(port.radius**2 - (port.centre[2] - port.deck_z) ** 2)  # the hole's floor
    straight = port.wall_inner - GUIDE_STRAIGHT
    return [
        (port.wall_outer + LAUNCH_LENGTH, half, port.wall_outer + OUTER_FLARE, half),
        (port.wall_outer + OUTER_FLARE, half, port.wall_outer, half + GUIDE_FLARE),
        (port.wall_inner, half, straight, half),
        (straight, half, port.shelf_end, half + GUIDE_FLARE),
    ]


@functools.lru_cache(maxsize=16)
def guide_faces(port: Port) -> np.ndarray:
    """The guides' inner faces as seen from above, each side of the hole's axis: (f, 2, 2)
    their ends' horizontal positions; none without the fixture. They stand ``GUIDE_HEIGHT``
    above the deck, and hide what lies beyond them from a camera lower than that. Cached (by
    the port, itself): every sight line the survey draws asks."""
    if not port.fixture:
        return np.zeros((0, 2, 2))
    across = np.cross([0.0, 0.0, 1.0], port.inward)[:2]
    faces = np.array(
        [
            [-port.inward[:2] * r + side * w * across for r, w in ((r0, w0), (r1, w1))]
            for r0, w0, r1, w1 in guide_segments(port)
            for side in (-1.0, 1.0)
        ]
    )
    faces.flags.writeable = False
    return faces


def add_deck(world: mujoco.MjsBody, params: Params, layout: VesselLayout) -> None:
    """The deployment fixture's deck ``deck`` and guides ``guide_N``, if the layout has it in
    place."""
    port = layout.port
    if not port.fixture:
        return
    near, far = port.shelf_end - DECK_SINK, port.wall_outer + LAUNCH_LENGTH
    centre = port.at((near + far) / 2, -DECK_THICKNESS / 2)
    yaw = _yaw(math.atan2(-port.inward[1], -port.inward[0]))
    size = np.array([(far - near) / 2, DECK_WIDTH / 2, DECK_THICKNESS / 2])
    _box(world, params, True, "deck", centre, yaw, size, DECK_RGBA)
    across = np.cross([0.0, 0.0, 1.0], port.inward)
    n = 0
    for r0, w0, r1, w1 in guide_segments(port):
        for side in (-1.0, 1.0):
            a, b = (
                port.at(r, GUIDE_HEIGHT / 2) + side * w * across for r, w in ((r0, w0), (r1, w1))
            )
            along = (b - a) / np.linalg.norm(b - a)
            out = side * np.cross([0.0, 0.0, 1.0], along) * np.sign(along @ port.inward)
            centre = (a + b) / 2 + out * GUIDE_THICKNESS / 2
            heading = _yaw(math.atan2(along[1], along[0]))
            size = np.array([np.linalg.norm(b - a) / 2, GUIDE_THICKNESS / 2, GUIDE_HEIGHT / 2])
            guide = _box(world, params, False, f"guide_{n}", centre, heading, size, GUIDE_RGBA)
            guide.friction = [GUIDE_FRICTION, 0.005, 0.0001]
            guide.priority = 1  # its friction, not the claws', in a contact with them
            n += 1
