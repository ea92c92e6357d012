"""Rigs for one claw on curved steel: the article's Fig. 1d and its adsorption test.

``gaps_on_cylinder``: the worm laid along a steel cylinder, magnets on; how far each magnet's face
ends up from the steel says whether the flexible claw conforms to a curve and, under the
force-gap law, whether the magnets pull it there themselves. ``pull_off_force``: the tail claw on
the top of a steel sphere (or a plate), pulled by a slowly rising force, along the surface at
its end plate or straight off; the peak is the claw's adsorption force, which the article gives as
16 N on a 500 mm sphere.
"""

from __future__ import annotations

import mujoco
import numpy as np
from numpy.typing import NDArray

from springworm_sim import names
from springworm_sim.params import Params, SimulationError
from springworm_sim.robot.claws import standing_height
from springworm_sim.scenes.base import add_surface, attach_worm, new_world
from springworm_sim.scenes.terrains import straddle_pose
from springworm_sim.sim.simulation import Plant

FIG_1D_RADIUS = 0.150  # m: the article's cylinder of 300 mm diameter
SETTLE_S = 1.0  # s with the magnets on before the gaps are read, or the pull starts
ADSORPTION_SPHERE_RADIUS = 0.25  # m: the article's adsorption test, a 500 mm sphere
PULL_RATE = 10.0  # N/s: slow against the claw's dynamics, so the pull-off is quasi-static
PULL_MAX = 200.0  # N: the rig gives up beyond this
DETACHED = 1e-3  # m: the claw's centre this far off its seated place has come off


def gaps_on_cylinder(
    params: Params, force_law: bool = False, radius: float = FIG_1D_RADIUS
) -> NDArray[np.float64]:
    """Closest distance (m) of each magnet's pads to a steel cylinder the worm lies along, claw
    by claw (head, tail), after ``SETTLE_S`` with the magnets on: each pulling its seated force
    whatever its gap, or, with ``force_law``, under the force-gap law the rollouts use."""
    world = new_world("cylinder", params)
    add_surface(
        world.worldbody,
        params,
        True,
        1 / (2 * radius),
        name="cylinder",
        pos=[0.1, 0, -radius],
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        quat=[0.7071068, 0, 0.7071068, 0],
        size=[radius, 0.3, 0],
    )
    attach_worm(world, params, 0.0, np.array([0.0, 0.0, standing_height(params) + 0.001]))
    model = world.compile()
    data = mujoco.MjData(model)
    plant = Plant(model, params)
    rest = np.zeros(names.N_CABLES)  # reels at rest
    for _ in range(round(SETTLE_S / model.opt.timestep)):
        if force_law:
            plant.sense(data)
            plant.apply(data, rest, True, True)
        else:
            for claw in names.CLAWS:
                data.ctrl[plant.magnets[claw]] = 1.0
        mujoco.mj_step(model, data)
    plant.sense(data)
    return plant.gap.copy()


LOADS = ("drag", "normal")


def pull_off_force(
    params: Params, radius: float | None = ADSORPTION_SPHERE_RADIUS, load: str = "drag"
) -> float:
    """Peak force (N) that the tail claw holds, under the force-gap law, on the top of a steel
    sphere of ``radius`` (a plate if None), pulled at ``PULL_RATE`` until it comes off; gravity
    off, the head claw's magnets off (it rests on the plate, without pulling; on a sphere it
    stands clear).

    ``load`` says how the claw is loaded. ``"drag"``, the reading of the article's 16 N that
    this project takes (docs/claw.md): along the surface, away from the head, at the tail
    plate's centre O0, as the rest of the robot and a payload load a claw that holds the worm on
    a wall; the claw comes off by tipping about its lower magnets, before it would slide.
    ``"normal"``: straight off the surface through the claw's centre, the seated sum of the
    magnets' pull.
    """
    if load not in LOADS:
        raise ValueError(f"load: must be one of {', '.join(LOADS)}, got {load!r}")
    return _pull_until_off(_pull_off_world(params, radius).compile(), params, load)


def _pull_off_world(params: Params, radius: float | None) -> mujoco.MjSpec:
    """The rig without gravity: the worm straddling the top of a steel sphere of ``radius``
    (a plate if None) at the origin, heading +x."""
    world = new_world("pull_off", params, lit=False)
    world.option.gravity = [0.0, 0.0, 0.0]
    top, ahead = np.zeros(3), np.array([1.0, 0.0, 0.0])
    if radius is None:
        add_surface(
            world.worldbody,
            params,
            True,
            name="plate",
            type=mujoco.mjtGeom.mjGEOM_PLANE,
            size=[1.0, 1.0, 0.05],
        )
    else:
        add_surface(
            world.worldbody,
            params,
            True,
            1 / radius,
            name="sphere",
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            pos=[0.0, 0.0, -radius],
            size=[radius, 0, 0],
        )
    normal = np.array([0.0, 0.0, 1.0])
    attach_worm(world, params, 0.0, *straddle_pose(params, top, ahead, normal))
    return world


def _pull_until_off(model: mujoco.MjModel, params: Params, load: str) -> float:
    """Seat the tail claw for ``SETTLE_S``, then pull it with a force rising at ``PULL_RATE``
    as ``load`` says (up, or back along -x at O0) until it comes off; the last force held."""
    data = mujoco.MjData(model)
    plant = Plant(model, params)
    tail = model.body(names.TAIL).id
    plate = model.site(names.TAIL_ORIGIN).id
    magnets = plant.magnet_bodies["tail"]
    direction = np.array([0.0, 0.0, 1.0]) if load == "normal" else -np.array([1.0, 0.0, 0.0])
    dt = model.opt.timestep
    peak, seated_at, rest = 0.0, None, np.zeros(names.N_CABLES)
    for k in range(round((SETTLE_S + PULL_MAX / PULL_RATE) / dt)):
        plant.sense(data)
        plant.apply(data, rest, False, True)
        mujoco.mj_step1(model, data)
        centre = data.xpos[magnets].mean(axis=0)
        force = max(0.0, k * dt - SETTLE_S) * PULL_RATE
        if seated_at is None and k * dt >= SETTLE_S:
            seated_at = centre.copy()
        if seated_at is not None and np.linalg.norm(centre - seated_at) > DETACHED:
            return peak
        # At the load point: the force, with the moment that moves it there from the COM.
        point = centre if load == "normal" else data.site_xpos[plate]
        data.xfrc_applied[tail, :3] = force * direction
        data.xfrc_applied[tail, 3:] = np.cross(point - data.xipos[tail], force * direction)
        peak = force
        mujoco.mj_step2(model, data)
    raise SimulationError(f"pull-off: the claw still held at {PULL_MAX:.0f} N")
