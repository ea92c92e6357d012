"""Scene building blocks and the registry: a world (arena) into which the worm is attached.

A scene builder takes the parameters and returns a ``Scene``: the compiled-ready MjSpec with
the worm attached (under its own names) at its start pose. Scenes add their surfaces with
``add_surface``, which marks each as ferromagnetic (magnets pull on it) or not. The surface
types of ``scenes.surfaces`` are importable from here as well.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.params import Params
from springworm_sim.robot import build_worm
from springworm_sim.robot.claws import BAND_INSET, standing_height
from springworm_sim.robot.worm import LYING_QUAT, Placement, apply_options, set_contact
from springworm_sim.scenes.surfaces import Plane, Surface

STEEL_RGBA = (0.42, 0.45, 0.50, 1.0)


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
    if lit:  # the sky's texture before the steel's, as the texture ids have always been
        _add_sky(spec)
    _add_steel(spec)
    if lit:
        _add_lights(spec)
    else:
        headlight = spec.visual.headlight
        headlight.ambient = headlight.diffuse = headlight.specular = [0.0, 0.0, 0.0]
    return spec


def _add_sky(spec: mujoco.MjSpec) -> None:
    """A gradient skybox."""
    spec.add_texture(
        name="sky",
        type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
        rgb1=[0.75, 0.82, 0.9],
        rgb2=[0.25, 0.3, 0.38],
        width=256,
        height=256,
    )


def _add_steel(spec: mujoco.MjSpec) -> None:
    """The checkered ``steel`` material that steel surfaces wear."""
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


def _add_lights(spec: mujoco.MjSpec) -> None:
    """A soft sun from above and a key spot light that casts the shadows."""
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


def add_surface(
    body: mujoco.MjsBody,
    params: Params,
    ferromagnetic: bool,
    curvature: float = 0.0,
    **geom: object,
) -> mujoco.MjsGeom:
    """A static terrain geom; magnets pull only on ferromagnetic ones.

    ``curvature`` (1/m: 0 flat, 1/R a sphere, 1/(2R) a cylinder) is what a magnet's flat face
    sees; it is stored as the geom's user value (``names.CURVATURE_USER``), and the worm's
    gap bands meet a curved one in pairs whose gaps are narrower by the face's mean air gap
    there (``attach_worm``).
    """
    affinity = names.STEEL_CONAFFINITY if ferromagnetic else names.INERT_CONAFFINITY
    if ferromagnetic and not curvature:  # curved steel meets the gap bands in pairs instead
        affinity |= names.BAND_BIT
    surface = body.add_geom(contype=0, conaffinity=affinity, group=names.GROUP_SCENE, **geom)
    surface.userdata = [curvature]
    set_contact(surface, params)
    return surface


def add_floor(body: mujoco.MjsBody, params: Params, half: float = 2.0) -> mujoco.MjsGeom:
    """A steel floor plane ``floor`` through the origin, ``half`` (m) each way."""
    return add_surface(
        body,
        params,
        True,
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[half, half, 0.05],
        material="steel",
    )


def attach_worm(
    world: mujoco.MjSpec,
    params: Params,
    payload: float,
    pos: np.ndarray,
    quat: np.ndarray | tuple[float, ...] = LYING_QUAT,
) -> None:
    """Build the free worm into the world with its tail frame O0 at ``pos``/``quat``, pair its
    gap bands with the curved steel, and key its start as ``home`` (magnets on)."""
    build_worm(params, payload=payload, into=Placement(world, tuple(pos), tuple(quat)))
    _pair_bands(world, params)
    _add_home(world)


def _add_home(world: mujoco.MjSpec) -> None:
    """The keyframe ``home``: the worm where the scene puts it, reels at rest, every magnet on
    (its relay closed), so that plain MuJoCo started from it holds the worm on its steel."""
    model = world.compile()
    magnet = (model.actuator_trntype == mujoco.mjtTrn.mjTRN_BODY).astype(float)  # adhesion
    world.add_key(
        name=names.HOME_KEY,
        qpos=model.qpos0,
        ctrl=magnet,
        act=magnet[model.actuator_actadr >= 0],
    )


def _pair_bands(world: mujoco.MjSpec, params: Params) -> None:
    """Pair every gap band of the worm's magnets with each curved steel surface, its gap
    narrowed by the mean air gap a flat face adds on that curvature (``Claws.face_gap``): the
    force-gap law on a curved surface, kept in the model."""
    c = params.claws
    edges = c.gap_bands()[0][:-1]
    for surface in world.geoms:
        curvature = float(surface.userdata[0]) if len(surface.userdata) else 0.0
        if not (curvature and surface.conaffinity & names.FERRO_BIT):
            continue
        face = float(c.face_gap(curvature))
        for claw, j, p in itertools.product(
            names.CLAWS, range(names.MAGNETS_PER_CLAW), range(c.pads_per_magnet)
        ):
            for k, edge in enumerate(edges):
                world.add_pair(
                    geomname1=names.magnet_band(claw, j, k, p),
                    geomname2=surface.name,
                    gap=max(edge - face, 0.0) + BAND_INSET,
                )


def flat(params: Params, payload: float = 0.0) -> Scene:
    """The worm on a steel floor, magnets just touching it."""
    spec = new_world("flat", params)
    add_floor(spec.worldbody, params)
    attach_worm(spec, params, payload, np.array([0.0, 0.0, standing_height(params)]))
    floor = Plane(np.zeros(3), np.array([0.0, 0, 1]), np.array([1.0, 0, 0]))
    return Scene("flat", spec, floor, params)


SceneBuilder = Callable[..., Scene]
