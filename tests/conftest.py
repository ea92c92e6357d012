"""Shared fixtures: default parameters, built once per session."""

import pytest

from springworm_sim.params import Params


@pytest.fixture(scope="session")
def params() -> Params:
    return Params()
