"""Shared fixtures: default parameters and compiled models, built once per session."""

import mujoco
import pytest

from springworm_sim.params import Params
from springworm_sim.robot import build_worm


@pytest.fixture(scope="session")
def params() -> Params:
    return Params()


@pytest.fixture(scope="session")
def robot_model(params) -> mujoco.MjModel:
    return build_worm(params).compile()
