"""Terrains: a vertical steel wall (more to come: step, ditch, pipe, sphere)."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from springworm_sim.params import Params
from springworm_sim.robot.claws import standing_height
from springworm_sim.scenes.base import Scene, Surface, add_surface, attach_worm, new_world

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
    surface = Surface(np.zeros(3), np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    return Scene("wall", spec, surface)
