"""Scene building blocks and the registry: a world (arena) into which the worm is attached.

A scene builder takes the parameters and returns a ``Scene``: the compiled-ready MjSpec with
the worm attached under ``names.PREFIX`` at its start pose. Scenes add their surfaces with
``add_surface``, which marks each as ferromagnetic (magnets pull on it) or not.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.params import Params
from springworm_sim.robot import build_worm
from springworm_sim.robot.claws import standing_height
from springworm_sim.robot.worm import LYING_QUAT, apply_options, set_contact

STEEL_RGBA = (0.42, 0.45, 0.50, 1.0)


@dataclass(frozen=True)
class Surface:
    """The surface the worm moves on, for metrics: a plane through ``origin``.

    ``forward`` is the gait's forward direction at the start (unit, in the plane) and
    ``normal`` points away from the surface, towards the worm.
    """

    origin: np.ndarray
    normal: np.ndarray
    forward: np.ndarray

    @property
    def left(self) -> np.ndarray:
        """Unit vector in the plane, to the worm's left when it faces ``forward``."""
        return np.cross(self.normal, self.forward)

    def height(self, points: np.ndarray) -> np.ndarray:
        """Distance (m) of points (..., 3) above the surface."""
        return (np.asarray(points) - self.origin) @ self.normal


@dataclass(frozen=True)
class Scene:
    """A world with the worm in it, ready to compile, and the surface it starts on."""

    name: str
    spec: mujoco.MjSpec
    surface: Surface


def new_world(name: str, params: Params) -> mujoco.MjSpec:
    """An empty world with the simulation options, a sky, a light and a free camera look."""
    spec = mujoco.MjSpec()
    spec.modelname = f"springworm_{name}"
    spec.compiler.degree = False
    apply_options(spec, params)
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 960
    spec.visual.quality.shadowsize = 4096
    spec.stat.center = [0.1, 0.0, 0.05]
    spec.stat.extent = 0.4
    spec.add_texture(name="sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT, rgb1=[0.75, 0.82, 0.9],
                     rgb2=[0.25, 0.3, 0.38], width=256, height=256)
    spec.add_texture(name="steel", type=mujoco.mjtTexture.mjTEXTURE_2D,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, rgb1=[0.46, 0.49, 0.53],
                     rgb2=[0.40, 0.43, 0.47], width=256, height=256)
    spec.add_material(name="steel", textures=["", "steel"], texrepeat=[20, 20], reflectance=0.0)
    spec.worldbody.add_light(name="sun", pos=[0, 0, 3.0], dir=[0.1, 0.05, -1.0],
                             type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, castshadow=False,
                             diffuse=[0.55, 0.55, 0.55], ambient=[0.3, 0.3, 0.3])
    spec.worldbody.add_light(name="key", pos=[0.4, -0.6, 1.2], dir=[-0.3, 0.45, -1.0],
                             type=mujoco.mjtLightType.mjLIGHT_SPOT, castshadow=True, cutoff=35,
                             diffuse=[0.45, 0.45, 0.45])
    return spec


def add_surface(body: mujoco.MjsBody, params: Params, ferromagnetic: bool,
                **geom: object) -> mujoco.MjsGeom:
    """A static terrain geom; magnets pull only on ferromagnetic ones."""
    affinity = names.STEEL_CONAFFINITY if ferromagnetic else names.INERT_CONAFFINITY
    surface = body.add_geom(contype=0, conaffinity=affinity, group=names.GROUP_SCENE, **geom)
    set_contact(surface, params)
    return surface


def attach_worm(world: mujoco.MjSpec, params: Params, payload: float, pos: np.ndarray,
                quat: np.ndarray | tuple[float, ...] = LYING_QUAT) -> None:
    """Attach the free worm under ``names.PREFIX`` with its tail frame O0 at ``pos``/``quat``."""
    frame = world.worldbody.add_frame(pos=list(pos), quat=list(quat))
    robot = build_worm(params, payload=payload)
    # The robot's own root orientation is replaced by the frame's.
    robot.body(names.TAIL).quat = [1.0, 0.0, 0.0, 0.0]
    world.attach(robot, frame=frame, prefix=names.PREFIX)


def flat(params: Params, payload: float = 0.0) -> Scene:
    """The worm on a steel floor, magnets just touching it."""
    spec = new_world("flat", params)
    add_surface(spec.worldbody, params, True, name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE,
                size=[2.0, 2.0, 0.05], material="steel")
    attach_worm(spec, params, payload, np.array([0.0, 0.0, standing_height(params)]))
    return Scene("flat", spec, Surface(np.zeros(3), np.array([0.0, 0, 1]), np.array([1.0, 0, 0])))


SceneBuilder = Callable[..., Scene]
