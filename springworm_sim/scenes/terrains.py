"""Terrains: a vertical steel wall, a vertical pipe, a sphere, a step and a ditch."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from springworm_sim.params import Params
from springworm_sim.robot.claws import standing_height
from springworm_sim.scenes.base import Scene, add_floor, add_surface, attach_worm, new_world
from springworm_sim.scenes.surfaces import Plane, Sphere, Terrace, VerticalCylinder


def wall(
    params: Params,
    payload: float = 0.0,
    thickness: float = 0.002,
    start_height: float = 0.15,
    heading_deg: float = 0.0,
) -> Scene:
    """A vertical 2 mm steel plate above a steel floor; the worm starts on it, its tail plate
    ``start_height`` up, heading up, or turned about its tail claw by ``heading_deg`` to the
    left (right if negative)."""
    spec = new_world("wall", params)
    spec.stat.center = [0.0, 0.0, start_height + 0.1]
    add_surface(
        spec.worldbody,
        params,
        True,
        name="wall",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=[-thickness / 2, 0.0, 0.6],
        size=[thickness / 2, 0.6, 0.6],
        material="steel",
    )
    add_floor(spec.worldbody, params)
    # The face looks along +x; seen from it with the head up, the worm's left is -y.
    psi = math.radians(heading_deg)
    below = np.array([0.0, 0.0, start_height - _tail_claw_setback(params)])
    above = below + claw_span(params) * np.array([0.0, -math.sin(psi), math.cos(psi)])
    attach_worm(spec, params, payload, *straddle_pose(params, below, above, np.array([1.0, 0, 0])))
    surface = Plane(np.zeros(3), np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    return Scene("wall", spec, surface, params)


def _frame_quat(x: np.ndarray, y: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Quaternion of the frame whose axes are the columns x, y, z."""
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.column_stack([x, y, z]).ravel())
    return quat


def claw_span(params: Params) -> float:
    """Distance (m) between the claw centres of the straight worm at rest."""
    bb, c = params.backbone, params.claws
    return bb.rest_length + 2 * (bb.plate_thickness + c.offset)


def _tail_claw_setback(params: Params) -> float:
    """Distance (m) along the body from the tail claw's centre to the tail frame O0."""
    return params.backbone.plate_thickness + params.claws.offset


def straddle_pose(
    params: Params, below: np.ndarray, above: np.ndarray, normal: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Tail frame pose (position, quaternion) of the straight worm whose tail claw stands on
    the surface point ``below`` and head claw on ``above``, its up (y0) along ``normal``."""
    z0 = (above - below) / np.linalg.norm(above - below)
    y0 = normal - (normal @ z0) * z0
    y0 /= np.linalg.norm(y0)
    pos = below + y0 * standing_height(params) + z0 * _tail_claw_setback(params)
    return pos, _frame_quat(np.cross(y0, z0), y0, z0)


def pipe(
    params: Params,
    payload: float = 0.0,
    radius: float = 0.31,
    start_height: float = 0.2,
    heading_deg: float = 0.0,
) -> Scene:
    """A vertical steel pipe of radius ``radius``; the worm on its outside, its tail plate
    ``start_height`` up, heading up, or turned about its tail claw by ``heading_deg`` to the
    left (right if negative), its head claw on the helix of that heading."""
    spec = new_world("pipe", params)
    spec.stat.center = [radius, 0.0, start_height + 0.1]
    add_surface(
        spec.worldbody,
        params,
        True,
        1 / (2 * radius),
        name="pipe",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        pos=[0.0, 0.0, 0.6],
        size=[radius, 0.6, 0],
        material="steel",
    )
    add_floor(spec.worldbody, params, 3.0)
    # The tail claw on the pipe at azimuth 0 (+x); seen from outside with the head up, the
    # worm's left is towards -azimuth. The head claw is one claw span along the helix.
    psi, span = math.radians(heading_deg), claw_span(params)
    turn = -span * math.sin(psi) / radius
    below = np.array([radius, 0.0, start_height - _tail_claw_setback(params)])
    above = np.array(
        [radius * math.cos(turn), radius * math.sin(turn), below[2] + span * math.cos(psi)]
    )
    normal = np.array([math.cos(turn / 2), math.sin(turn / 2), 0.0])
    attach_worm(spec, params, payload, *straddle_pose(params, below, above, normal))
    return Scene("pipe", spec, VerticalCylinder(np.zeros(3), radius), params)


def sphere(
    params: Params, payload: float = 0.0, radius: float = 2.178, start_deg: float = 30.0
) -> Scene:
    """A steel sphere of radius ``radius``; the worm starts ``start_deg`` from its top,
    heading up towards it, so gravity pulls it along the surface too."""
    spec = new_world("sphere", params)
    polar = math.radians(start_deg)
    spec.stat.center = [radius * math.sin(polar), 0.0, radius * math.cos(polar)]
    add_surface(
        spec.worldbody,
        params,
        True,
        1 / radius,
        name="sphere",
        type=mujoco.mjtGeom.mjGEOM_SPHERE,
        size=[radius, 0, 0],
        material="steel",
    )
    attach_worm(spec, params, payload, *sphere_pose(params, radius, polar))
    return Scene("sphere", spec, Sphere(np.zeros(3), radius), params)


def sphere_pose(
    params: Params, radius: float, polar: float, azimuth: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:
    """Tail frame pose (position, quaternion) of the worm on a sphere centred at the origin,
    midway between its claws at ``polar``/``azimuth`` (rad), heading up towards the top."""
    # Both claws on the surface: the body lies along the chord between the points under the
    # claws, which straddle the start point, with y0 along the normal there.
    half = claw_span(params) / 2 / radius
    ca, sa = math.cos(azimuth), math.sin(azimuth)
    turn = np.array([[ca, -sa, 0.0], [sa, ca, 0.0], [0.0, 0.0, 1.0]])
    below, above = (
        turn @ (radius * np.array([math.sin(a), 0.0, math.cos(a)]))
        for a in (polar + half, polar - half)
    )
    return straddle_pose(params, below, above, turn @ [math.sin(polar), 0.0, math.cos(polar)])


def step(
    params: Params, payload: float = 0.0, height: float = 0.02, distance: float = 0.03
) -> Scene:
    """A steel step ``height`` tall, its edge ``distance`` ahead of the head claw's front."""
    spec = new_world("step", params)
    edge = _head_claw_front(params) + distance
    add_floor(spec.worldbody, params)
    add_surface(
        spec.worldbody,
        params,
        True,
        name="step",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=[edge + 0.5, 0.0, height / 2],
        size=[0.5, 0.5, height / 2],
        material="steel",
    )
    attach_worm(spec, params, payload, np.array([0.0, 0.0, standing_height(params)]))
    floor = Terrace(np.zeros(3), np.array([0.0, 0, 1]), np.array([1.0, 0, 0]), edge, height)
    return Scene("step", spec, floor, params, crossing=edge)


def ditch(
    params: Params,
    payload: float = 0.0,
    depth: float = 0.04,
    width: float = 0.05,
    distance: float = 0.03,
) -> Scene:
    """A ditch ``depth`` deep and ``width`` wide in a steel floor, ``distance`` ahead."""
    spec = new_world("ditch", params)
    edge = _head_claw_front(params) + distance
    slab = 0.01
    add_surface(
        spec.worldbody,
        params,
        True,
        name="ditch_floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        pos=[0, 0, -depth],
        size=[2.0, 2.0, 0.05],
        material="steel",
    )
    for name, x0, x1 in (("near", -1.0, edge), ("far", edge + width, edge + width + 1.0)):
        add_surface(
            spec.worldbody,
            params,
            True,
            name=name,
            type=mujoco.mjtGeom.mjGEOM_BOX,
            pos=[(x0 + x1) / 2, 0.0, -slab / 2],
            size=[(x1 - x0) / 2, 0.5, slab / 2],
            material="steel",
        )
    attach_worm(spec, params, payload, np.array([0.0, 0.0, standing_height(params)]))
    floor = Plane(np.zeros(3), np.array([0.0, 0, 1]), np.array([1.0, 0, 0]))
    return Scene("ditch", spec, floor, params, crossing=edge + width)


def _head_claw_front(params: Params) -> float:
    """x of the head claw's front edge, the worm lying at the origin along +x."""
    bb, c = params.backbone, params.claws
    return (
        bb.rest_length
        + bb.plate_thickness
        + c.offset
        + c.magnet_radius_on_claw
        + (c.magnet_diameter / 2)
    )
