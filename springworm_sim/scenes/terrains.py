"""Terrains: a vertical steel wall (more to come: step, ditch, pipe, sphere)."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from springworm_sim.params import Params
from springworm_sim.robot.claws import standing_height
from springworm_sim.scenes.base import (
    Plane,
    Scene,
    Sphere,
    Terrace,
    VerticalCylinder,
    add_surface,
    attach_worm,
    new_world,
)

# Worm frame on a wall whose face looks along +x: z0 up, y0 away from the wall, x0 along -y.
HEAD_UP_ON_WALL = (math.sqrt(0.5), 0.0, 0.0, -math.sqrt(0.5))


def wall(params: Params, payload: float = 0.0, thickness: float = 0.002,
         start_height: float = 0.15) -> Scene:
    """A vertical 2 mm steel plate; the worm starts on it, head up, above a steel floor."""
    spec = new_world("wall", params)
    spec.stat.center = [0.0, 0.0, start_height + 0.1]
    add_surface(spec.worldbody, params, True, name="wall", type=mujoco.mjtGeom.mjGEOM_BOX,
                pos=[-thickness / 2, 0.0, 0.6], size=[thickness / 2, 0.6, 0.6],
                material="steel")
    add_surface(spec.worldbody, params, True, name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE,
                size=[2.0, 2.0, 0.05], material="steel")
    attach_worm(spec, params, payload, np.array([standing_height(params), 0.0, start_height]),
                quat=HEAD_UP_ON_WALL)
    surface = Plane(np.zeros(3), np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    return Scene("wall", spec, surface, params)


def _frame_quat(x: np.ndarray, y: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Quaternion of the frame whose axes are the columns x, y, z."""
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.column_stack([x, y, z]).ravel())
    return quat


def pipe(params: Params, payload: float = 0.0, radius: float = 0.31,
         start_height: float = 0.2) -> Scene:
    """A vertical steel pipe of radius ``radius``; the worm on its outside, head up."""
    spec = new_world("pipe", params)
    spec.stat.center = [radius, 0.0, start_height + 0.1]
    add_surface(spec.worldbody, params, True, 1 / (2 * radius), name="pipe",
                type=mujoco.mjtGeom.mjGEOM_CYLINDER, pos=[0.0, 0.0, 0.6], size=[radius, 0.6, 0],
                material="steel")
    add_surface(spec.worldbody, params, True, name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE,
                size=[3.0, 3.0, 0.05], material="steel")
    # y0 (the worm's up) radially out along +x, z0 up the pipe.
    y0, z0 = np.array([1.0, 0, 0]), np.array([0.0, 0, 1])
    pos = np.array([radius + standing_height(params), 0.0, start_height])
    attach_worm(spec, params, payload, pos, quat=_frame_quat(np.cross(y0, z0), y0, z0))
    return Scene("pipe", spec, VerticalCylinder(np.zeros(3), radius), params)


def sphere(params: Params, payload: float = 0.0, radius: float = 2.178,
           start_deg: float = 30.0) -> Scene:
    """A steel sphere of radius ``radius``; the worm starts ``start_deg`` from its top,
    heading up towards it, so gravity pulls it along the surface too."""
    spec = new_world("sphere", params)
    polar = math.radians(start_deg)
    spec.stat.center = [radius * math.sin(polar), 0.0, radius * math.cos(polar)]
    add_surface(spec.worldbody, params, True, 1 / radius, name="sphere",
                type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[radius, 0, 0], material="steel")
    attach_worm(spec, params, payload, *sphere_pose(params, radius, polar))
    return Scene("sphere", spec, Sphere(np.zeros(3), radius), params)


def sphere_pose(params: Params, radius: float, polar: float,
                azimuth: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Tail frame pose (position, quaternion) of the worm on a sphere centred at the origin,
    midway between its claws at ``polar``/``azimuth`` (rad), heading up towards the top."""
    # Both claws on the surface: the body lies along the chord between the points under the
    # claws, which straddle the start point, with y0 along the mean normal there.
    bb, c = params.backbone, params.claws
    claw_span = bb.rest_length + 2 * (bb.plate_thickness + c.offset)
    half = claw_span / 2 / radius
    below, above = (radius * np.array([math.sin(a), 0.0, math.cos(a)])
                    for a in (polar + half, polar - half))
    z0 = (above - below) / np.linalg.norm(above - below)
    y0 = np.array([math.sin(polar), 0.0, math.cos(polar)])
    y0 -= (y0 @ z0) * z0
    y0 /= np.linalg.norm(y0)
    tail_claw = below + y0 * standing_height(params)
    pos = tail_claw + z0 * (bb.plate_thickness + c.offset)
    ca, sa = math.cos(azimuth), math.sin(azimuth)
    turn = np.array([[ca, -sa, 0.0], [sa, ca, 0.0], [0.0, 0.0, 1.0]])
    y0, z0 = turn @ y0, turn @ z0
    return turn @ pos, _frame_quat(np.cross(y0, z0), y0, z0)


def step(params: Params, payload: float = 0.0, height: float = 0.02,
         distance: float = 0.03) -> Scene:
    """A steel step ``height`` tall, its edge ``distance`` ahead of the head claw's front."""
    spec = new_world("step", params)
    edge = _head_claw_front(params) + distance
    add_surface(spec.worldbody, params, True, name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE,
                size=[2.0, 2.0, 0.05], material="steel")
    add_surface(spec.worldbody, params, True, name="step", type=mujoco.mjtGeom.mjGEOM_BOX,
                pos=[edge + 0.5, 0.0, height / 2], size=[0.5, 0.5, height / 2],
                material="steel")
    attach_worm(spec, params, payload, np.array([0.0, 0.0, standing_height(params)]))
    floor = Terrace(np.zeros(3), np.array([0.0, 0, 1]), np.array([1.0, 0, 0]), edge, height)
    return Scene("step", spec, floor, params, crossing=edge)


def ditch(params: Params, payload: float = 0.0, depth: float = 0.04, width: float = 0.05,
          distance: float = 0.03) -> Scene:
    """A ditch ``depth`` deep and ``width`` wide in a steel floor, ``distance`` ahead."""
    spec = new_world("ditch", params)
    edge = _head_claw_front(params) + distance
    slab = 0.01
    add_surface(spec.worldbody, params, True, name="ditch_floor",
                type=mujoco.mjtGeom.mjGEOM_PLANE, pos=[0, 0, -depth], size=[2.0, 2.0, 0.05],
                material="steel")
    for name, x0, x1 in (("near", -1.0, edge), ("far", edge + width, edge + width + 1.0)):
        add_surface(spec.worldbody, params, True, name=name, type=mujoco.mjtGeom.mjGEOM_BOX,
                    pos=[(x0 + x1) / 2, 0.0, -slab / 2], size=[(x1 - x0) / 2, 0.5, slab / 2],
                    material="steel")
    attach_worm(spec, params, payload, np.array([0.0, 0.0, standing_height(params)]))
    floor = Plane(np.zeros(3), np.array([0.0, 0, 1]), np.array([1.0, 0, 0]))
    return Scene("ditch", spec, floor, params, crossing=edge + width)


def _head_claw_front(params: Params) -> float:
    """x of the head claw's front edge, the worm lying at the origin along +x."""
    bb, c = params.backbone, params.claws
    return bb.rest_length + bb.plate_thickness + c.offset + c.magnet_radius_on_claw + (
        c.magnet_diameter / 2)
