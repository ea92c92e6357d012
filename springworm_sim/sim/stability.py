"""Detecting a diverged simulation, so that it is reported instead of measured."""

from __future__ import annotations

import mujoco
import numpy as np

from springworm_sim.params import SimulationError


def check_stable(model: mujoco.MjModel, data: mujoco.MjData, what: str) -> None:
    """Raise ``SimulationError`` if MuJoCo flagged a diverging state in this run."""
    bad = data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number
    if bad or not np.all(np.isfinite(data.qpos)):
        integrator = mujoco.mjtIntegrator(model.opt.integrator)
        advice = ("a smaller sim.timestep, or inputs nearer the defaults"
                  if integrator == mujoco.mjtIntegrator.mjINT_DISCRETE
                  else "sim.integrator=discrete or a smaller sim.timestep")
        raise SimulationError(
            f"{what}: the simulation diverged (integrator {integrator.name}, timestep "
            f"{model.opt.timestep:g} s); try {advice}")
