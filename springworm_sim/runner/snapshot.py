"""A picture of the worm in a scene, as it stands once set down (``springworm render``).

A dark scene (the reactor head, lit only by the worm's lamp) is lit for the picture by a
render-only headlight unless asked otherwise: a viewer's aid that no physics and no camera of
the worm sees.
"""

from __future__ import annotations

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.params import Params
from springworm_sim.sim.render import Image, render_frame, tracking_camera
from springworm_sim.sim.simulation import Plant
from springworm_sim.sim.stability import check_stable


def settled(model: mujoco.MjModel, params: Params, seconds: float, label: str) -> mujoco.MjData:
    """The model's state after ``seconds`` of simulation with both claws holding and the reels
    at rest, as the robot is placed, checked for divergence after every step (``label`` names the
    run in that error)."""
    data = mujoco.MjData(model)
    plant = Plant(model, params)
    mujoco.mj_forward(model, data)
    while data.time < seconds:
        plant.sense(data)
        plant.apply(data, np.zeros(names.N_CABLES), True, True)
        mujoco.mj_step(model, data)
        check_stable(model, data, label)
    return data


HEADLIGHT = (0.35, 0.6)  # ambient, diffuse: the render-only light of a dark scene's picture


def light_up(model: mujoco.MjModel) -> None:
    """Switch on the render-only headlight where the scene has it off (a dark scene); a lit
    scene keeps its own light."""
    light = model.vis.headlight
    if not (light.ambient.any() or light.diffuse.any()):
        light.ambient[:], light.diffuse[:] = HEADLIGHT


def snapshot(
    model: mujoco.MjModel,
    params: Params,
    *,
    settle: float,
    width: int,
    height: int,
    distance: float,
    azimuth: float,
    elevation: float,
    label: str,
    dark: bool = False,
) -> Image:
    """The scene after ``settle`` seconds (``settled``), seen by the tracking camera from
    ``distance`` (m), ``azimuth`` and ``elevation`` (degrees): an RGB image ``width`` x
    ``height`` pixels, a dark scene lit (``light_up``) unless ``dark``."""
    data = settled(model, params, settle, label)
    if not dark:
        light_up(model)
    camera = tracking_camera(model, data, distance, azimuth, elevation)
    return render_frame(model, data, width, height, camera)
