"""A body's own mass and inertia, and the damping of a joint's mode on it: the two MjSpec
settings that every part of the robot (backbone, cable reels, claws) shares."""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco
import numpy as np
from numpy.typing import NDArray


def set_inertial(
    body: mujoco.MjsBody,
    mass: float,
    inertia: Sequence[float] | NDArray[np.float64],
    com: Sequence[float] | NDArray[np.float64] = (0.0, 0.0, 0.0),
) -> None:
    """Give a body its own mass, principal inertia and centre of mass; its geoms add none.

    The centre of mass is always set: ``MjSpec.to_xml`` (MuJoCo 4.0.1) drops the <inertial>
    of a body whose ``ipos`` was never assigned, and the written file would lose its mass.
    """
    body.mass, body.inertia, body.ipos = mass, list(inertia), list(com)
    body.explicitinertial = True


def joint_damping(stiffness: float, inertia: float, ratio: float) -> float:
    """Damping that gives a joint's local mode (stiffness on one body's inertia) this ratio."""
    return 2.0 * ratio * math.sqrt(stiffness * inertia)
