"""Where the head camera is when the worm stands anywhere on the head: its pose on the worm,
read once from the compiled ``rpv`` scene (``head_camera``), put on the worm at any place and
heading (``camera_pose``), and the poses every sortie passes through on its way in
(``way_in``)."""

from __future__ import annotations

import functools

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.mission.room import RouteParams
from springworm_sim.params import Params
from springworm_sim.scenes import build_scene
from springworm_sim.scenes.rpv import RpvScene
from springworm_sim.scenes.vessel import VesselLayout


@functools.cache
def head_camera() -> tuple[np.ndarray, np.ndarray]:
    """The head camera's position (3,) and axes (3, 3; columns x, y, z as ``cam_xmat``) in the
    worm's frame (heading, normal x heading, normal) at the point midway between its claws:
    read from the ``rpv`` scene (default ``Params``) at its start, where the worm lies straight
    along the chord between its claws, heading up the head (``terrains.sphere_pose``)."""
    scene = build_scene("rpv", Params())
    if not isinstance(scene, RpvScene):
        raise AssertionError("the rpv scene gives its vessel's layout")
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_fwdPosition(model, data)
    camera = model.camera(names.HEAD_CAMERA).id
    start = scene.vessel.start
    normal = start / np.linalg.norm(start)
    heading = scene.surface.forward_at(start)
    worm = np.column_stack([heading, np.cross(normal, heading), normal])
    position = worm.T @ (data.cam_xpos[camera] - start)
    axes = worm.T @ data.cam_xmat[camera].reshape(3, 3)
    position.flags.writeable = axes.flags.writeable = False
    return position, axes


def camera_pose(
    centre: np.ndarray, heading: np.ndarray, normal: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The head camera's position (..., 3) and frame (..., 3, 3) for the worm midway between
    its claws at ``centre`` (..., 3) on the head (a sphere about the origin; or on a surface
    whose unit ``normal`` is given), heading along the unit tangents ``heading`` (..., 3)."""
    offset, axes = head_camera()
    centre, heading = np.broadcast_arrays(np.asarray(centre, float), np.asarray(heading, float))
    if normal is None:
        normal = centre / np.linalg.norm(centre, axis=-1, keepdims=True)
    worm = np.stack([heading, np.cross(normal, heading), normal], axis=-1)
    position: np.ndarray = centre + worm @ offset
    frame: np.ndarray = worm @ axes
    return position, frame


WAY_IN_STEP = 0.01  # m between the poses on the way in that the survey counts


def way_in(layout: VesselLayout) -> tuple[np.ndarray, np.ndarray] | None:
    """The head camera's poses (positions (n, 3), frames (n, 3, 3)) every sortie passes
    through on its way in from the port to the entry, along the hole's line: on the deck from
    where the whole worm is inside the wall, then on the head; None without the fixture."""
    port = layout.port
    if not port.fixture:
        return None
    half = RouteParams().worm_length / 2
    radii = np.arange(port.wall_inner - half, float(np.hypot(*layout.inside[:2])), -WAY_IN_STEP)
    on_deck = radii > port.shelf_end + half
    centres = radii[:, None] * -port.inward
    centres[:, 2] = np.where(
        on_deck,
        port.deck_z,
        np.sqrt(layout.head_radius**2 - np.minimum(radii, port.shelf_end) ** 2),
    )
    normals = np.where(on_deck[:, None], [0.0, 0.0, 1.0], centres / layout.head_radius)
    headings = port.inward - (normals @ port.inward)[:, None] * normals
    headings /= np.linalg.norm(headings, axis=1, keepdims=True)
    return camera_pose(centres, headings, normals)
