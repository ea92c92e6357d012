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


class Surface:
    """The surface the worm moves on, for metrics: local frames and distance along it.

    ``forward_at(p)`` is the gait's forward direction at a point (unit, tangent), ``normal(p)``
    points away from the surface towards the worm; ``left = normal x forward``; each takes one
    point (3,) or many (..., 3). ``advance`` measures how far the worm went along the surface
    between two points.
    """

    def normal(self, p: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def forward_at(self, p: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def height(self, points: np.ndarray) -> np.ndarray:
        """Distance (m) of points (..., 3) above the surface."""
        raise NotImplementedError

    def advance(self, p0: np.ndarray, p1: np.ndarray, direction: str) -> float:
        """Distance (m) along the surface from p0 to p1 in ``direction`` (forward, backward,
        left, right, as seen from the start's frame)."""
        raise NotImplementedError

    def left(self, p: np.ndarray) -> np.ndarray:
        return np.cross(self.normal(p), self.forward_at(p))


def _unit(v: np.ndarray) -> np.ndarray:
    """Vectors (..., 3) scaled to unit length."""
    unit: np.ndarray = v / np.linalg.norm(v, axis=-1, keepdims=True)
    return unit


@dataclass(frozen=True)
class Plane(Surface):
    """A plane through ``origin``; forward is the fixed direction ``forward``."""

    origin: np.ndarray
    plane_normal: np.ndarray
    forward: np.ndarray

    def normal(self, p: np.ndarray) -> np.ndarray:
        return self.plane_normal

    def forward_at(self, p: np.ndarray) -> np.ndarray:
        return self.forward

    def height(self, points: np.ndarray) -> np.ndarray:
        above: np.ndarray = (np.asarray(points) - self.origin) @ self.plane_normal
        return above

    def advance(self, p0: np.ndarray, p1: np.ndarray, direction: str) -> float:
        sideways, sign = {
            "forward": (False, 1.0),
            "backward": (False, -1.0),
            "left": (True, 1.0),
            "right": (True, -1.0),
        }[direction]
        return float(sign * ((p1 - p0) @ (self.left(p0) if sideways else self.forward)))


@dataclass(frozen=True)
class Terrace(Plane):
    """A plane that rises by ``rise`` beyond ``edge`` (m along ``forward``): a step's top is
    surface too, so a worm standing on it has not fallen."""

    edge: float = 0.0
    rise: float = 0.0

    def height(self, points: np.ndarray) -> np.ndarray:
        """Distance to the steel: above the top beyond the edge; before it, the nearer of the
        floor and the step (a claw seated on the top with its centre just short of the edge
        is on the surface, not ``rise`` above the floor)."""
        offset = np.asarray(points) - self.origin
        up, along = offset @ self.plane_normal, offset @ self.forward
        to_step = np.hypot(self.edge - along, np.maximum(up - self.rise, 0.0))
        above: np.ndarray = np.where(along > self.edge, up - self.rise, np.minimum(up, to_step))
        return above


@dataclass(frozen=True)
class VerticalCylinder(Surface):
    """The outside of a vertical cylinder (axis along z through ``centre``); forward is up."""

    centre: np.ndarray
    radius: float

    def normal(self, p: np.ndarray) -> np.ndarray:
        r = (np.asarray(p, float) - self.centre) * np.array([1.0, 1.0, 0.0])
        return _unit(r)

    def forward_at(self, p: np.ndarray) -> np.ndarray:
        return np.array([0.0, 0.0, 1.0])

    def height(self, points: np.ndarray) -> np.ndarray:
        r = (np.asarray(points) - self.centre)[..., :2]
        above: np.ndarray = np.linalg.norm(r, axis=-1) - self.radius
        return above

    def advance(self, p0: np.ndarray, p1: np.ndarray, direction: str) -> float:
        if direction in ("forward", "backward"):
            return float((p1[2] - p0[2]) * (1 if direction == "forward" else -1))
        a0 = np.arctan2(*(p0 - self.centre)[1::-1])
        a1 = np.arctan2(*(p1 - self.centre)[1::-1])
        # Seen from outside with its head up, the worm's left (normal x up) is -angle.
        arc = -float(np.angle(np.exp(1j * (a1 - a0)))) * self.radius
        return arc if direction == "left" else -arc


@dataclass(frozen=True)
class Sphere(Surface):
    """The outside of a sphere; forward is up its surface, towards the top (the pole)."""

    centre: np.ndarray
    radius: float

    def normal(self, p: np.ndarray) -> np.ndarray:
        return _unit(np.asarray(p, float) - self.centre)

    def forward_at(self, p: np.ndarray) -> np.ndarray:
        n = self.normal(p)
        t = np.array([0.0, 0.0, 1.0]) - n[..., 2:] * n  # z less its normal part
        return _unit(t)

    def height(self, points: np.ndarray) -> np.ndarray:
        above: np.ndarray = np.linalg.norm(np.asarray(points) - self.centre, axis=-1) - self.radius
        return above

    def advance(self, p0: np.ndarray, p1: np.ndarray, direction: str) -> float:
        n0, n1 = self.normal(p0), self.normal(p1)
        if direction in ("forward", "backward"):
            polar0, polar1 = np.arccos(np.clip(n0[2], -1, 1)), np.arccos(np.clip(n1[2], -1, 1))
            up = (polar0 - polar1) * self.radius
            return float(up if direction == "forward" else -up)
        # Sideways: the geodesic step projected on the start's left direction.
        step = np.arccos(np.clip(n0 @ n1, -1, 1)) * self.radius
        chord = n1 - n0
        norm = np.linalg.norm(chord)
        side = 0.0 if norm == 0 else float(step * (chord / norm) @ self.left(p0))
        return side if direction == "left" else -side


@dataclass(frozen=True)
class Scene:
    """A world with the worm in it, ready to compile, and the surface it starts on. Data that
    only one kind of scene has lives on its own type (``scenes.rpv.RpvScene``)."""

    name: str
    spec: mujoco.MjSpec
    surface: Surface
    params: Params
    crossing: float | None = None  # x both claws must pass to have crossed an obstacle


def new_world(name: str, params: Params, lit: bool = True) -> mujoco.MjSpec:
    """An empty world with the simulation options and a free camera look; ``lit`` adds a sky
    and lights, without it the world is dark but for the robot's own lamp (the headlight off)."""
    spec = mujoco.MjSpec()
    spec.modelname = f"springworm_{name}"
    spec.compiler.degree = False
    spec.nuser_geom = 1  # names.CURVATURE_USER: the surface curvature magnets see
    apply_options(spec, params)
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 960
    spec.visual.quality.shadowsize = 4096
    spec.stat.center = [0.1, 0.0, 0.05]
    spec.stat.extent = 0.4
    if lit:
        spec.add_texture(
            name="sky",
            type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
            builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
            rgb1=[0.75, 0.82, 0.9],
            rgb2=[0.25, 0.3, 0.38],
            width=256,
            height=256,
        )
    spec.add_texture(
        name="steel",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.46, 0.49, 0.53],
        rgb2=[0.40, 0.43, 0.47],
        width=256,
        height=256,
    )
    spec.add_material(name="steel", textures=["", "steel"], texrepeat=[20, 20], reflectance=0.0)
    if not lit:
        headlight = spec.visual.headlight
        headlight.ambient = headlight.diffuse = headlight.specular = [0.0, 0.0, 0.0]
        return spec
    spec.worldbody.add_light(
        name="sun",
        pos=[0, 0, 3.0],
        dir=[0.1, 0.05, -1.0],
        type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
        castshadow=False,
        diffuse=[0.55, 0.55, 0.55],
        ambient=[0.3, 0.3, 0.3],
    )
    spec.worldbody.add_light(
        name="key",
        pos=[0.4, -0.6, 1.2],
        dir=[-0.3, 0.45, -1.0],
        type=mujoco.mjtLightType.mjLIGHT_SPOT,
        castshadow=True,
        cutoff=35,
        diffuse=[0.45, 0.45, 0.45],
    )
    return spec


def add_surface(
    body: mujoco.MjsBody,
    params: Params,
    ferromagnetic: bool,
    curvature: float = 0.0,
    **geom: object,
) -> mujoco.MjsGeom:
    """A static terrain geom; magnets pull only on ferromagnetic ones.

    ``curvature`` (1/m: 0 flat, 1/R a sphere, 1/(2R) a cylinder) is what a magnet's flat face
    sees; it is stored as the geom's user value (``names.CURVATURE_USER``) for the magnets'
    force-gap law.
    """
    affinity = names.STEEL_CONAFFINITY if ferromagnetic else names.INERT_CONAFFINITY
    surface = body.add_geom(contype=0, conaffinity=affinity, group=names.GROUP_SCENE, **geom)
    surface.userdata = [curvature]
    set_contact(surface, params)
    return surface


def attach_worm(
    world: mujoco.MjSpec,
    params: Params,
    payload: float,
    pos: np.ndarray,
    quat: np.ndarray | tuple[float, ...] = LYING_QUAT,
) -> None:
    """Attach the free worm under ``names.PREFIX`` with its tail frame O0 at ``pos``/``quat``."""
    frame = world.worldbody.add_frame(pos=list(pos), quat=list(quat))
    robot = build_worm(params, payload=payload)
    # The robot's own root orientation is replaced by the frame's.
    robot.body(names.TAIL).quat = [1.0, 0.0, 0.0, 0.0]
    world.attach(robot, frame=frame, prefix=names.PREFIX)


def flat(params: Params, payload: float = 0.0) -> Scene:
    """The worm on a steel floor, magnets just touching it."""
    spec = new_world("flat", params)
    add_surface(
        spec.worldbody,
        params,
        True,
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[2.0, 2.0, 0.05],
        material="steel",
    )
    attach_worm(spec, params, payload, np.array([0.0, 0.0, standing_height(params)]))
    floor = Plane(np.zeros(3), np.array([0.0, 0, 1]), np.array([1.0, 0, 0]))
    return Scene("flat", spec, floor, params)


SceneBuilder = Callable[..., Scene]
