"""The article's Fig. 1d in simulation: the worm laid along a steel cylinder, magnets on.

Tells how far each magnet's face ends up from the steel, which says whether the flexible claw
conforms to a curve and, under the force-gap law, whether the magnets pull it there themselves.
"""

from __future__ import annotations

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.params import Params
from springworm_sim.robot.claws import standing_height
from springworm_sim.scenes.base import add_surface, attach_worm, new_world
from springworm_sim.sim.rollout import Plant

FIG_1D_RADIUS = 0.150  # m: the article's cylinder of 300 mm diameter
SETTLE_S = 1.0  # s with the magnets on before the gaps are read


def gaps_on_cylinder(params: Params, force_law: bool = False,
                     radius: float = FIG_1D_RADIUS) -> np.ndarray:
    """Closest distance (m) of each magnet's pads to a steel cylinder the worm lies along, claw
    by claw (head, tail), after ``SETTLE_S`` with the magnets on: each pulling its seated force
    whatever its gap, or, with ``force_law``, what the rollouts' plant sets from the gap."""
    world = new_world("cylinder", params)
    add_surface(world.worldbody, params, True, 1 / (2 * radius), name="cylinder",
                pos=[0.1, 0, -radius], type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                quat=[0.7071068, 0, 0.7071068, 0], size=[radius, 0.3, 0])
    attach_worm(world, params, 0.0, np.array([0.0, 0.0, standing_height(params) + 0.001]))
    model = world.compile()
    data = mujoco.MjData(model)
    plant = Plant(model, params)
    for _ in range(round(SETTLE_S / model.opt.timestep)):
        if force_law:
            plant.sense(data)
            plant.apply(data, np.zeros(names.N_CABLES), True, True)
        else:
            for claw in names.CLAWS:
                data.ctrl[plant.magnets[claw]] = 1.0
        mujoco.mj_step(model, data)
    plant.sense(data)
    return plant.gap.copy()
