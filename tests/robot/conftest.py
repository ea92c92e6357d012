"""The robot tests' compiled worm, built once per session."""

import mujoco
import pytest

from springworm_sim.robot import build_worm


@pytest.fixture(scope="session")
def robot_model(params) -> mujoco.MjModel:
    return build_worm(params).compile()
