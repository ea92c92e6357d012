"""Detecting a diverged simulation, so that it is reported instead of measured."""

from __future__ import annotations

import mujoco

from springworm_sim.params import SimulationError

# MuJoCo checks each step's qpos, qvel and qacc for NaN or a runaway value and, on finding one,
# counts a warning and resets the data to the model's rest state, which is finite again.
# The three warnings are adjacent in mjtWarning.
DIVERGED = slice(int(mujoco.mjtWarning.mjWARN_BADQPOS), int(mujoco.mjtWarning.mjWARN_BADQACC) + 1)


def check_stable(model: mujoco.MjModel, data: mujoco.MjData, what: str) -> None:
    """Raise ``SimulationError`` if MuJoCo flagged a diverging state in this run."""
    if any(data.warning.number[DIVERGED]):
        integrator = mujoco.mjtIntegrator(model.opt.integrator)
        advice = (
            "a smaller sim.timestep, or inputs nearer the defaults"
            if integrator == mujoco.mjtIntegrator.mjINT_DISCRETE
            else "sim.integrator=discrete or a smaller sim.timestep"
        )
        raise SimulationError(
            f"{what}: the simulation diverged (integrator {integrator.name}, timestep "
            f"{model.opt.timestep:g} s); try {advice}"
        )


def quiet_warnings() -> None:
    """Keep MuJoCo from printing its warnings (and writing MUJOCO_LOG.TXT into the working
    folder) in this process: a divergence is reported as one line, a ``SimulationError``. For
    the command line's process and every worker that runs jobs for it."""
    mujoco.set_mju_user_warning(lambda message: None)
