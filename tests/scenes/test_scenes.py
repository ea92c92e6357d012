"""The scene registry: every scene compiles and steps."""

import mujoco
import numpy as np
import pytest

from springworm_sim import names
from springworm_sim.scenes import SCENES, build_scene


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_every_scene_compiles_and_steps_without_warnings(params, scene):
    model = build_scene(scene, params).spec.compile()
    data = mujoco.MjData(model)
    data.ctrl[:] = 0.0
    magnets = [
        model.actuator(names.magnet_actuator(c, j)).id
        for c in names.CLAWS
        for j in range(names.MAGNETS_PER_CLAW)
    ]
    data.ctrl[magnets] = 1.0
    for _ in range(int(3.0 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning), [w.number for w in data.warning]
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))
