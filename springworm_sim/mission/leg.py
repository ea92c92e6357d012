"""A leg of a route: a turn on the spot in whole multiples of the gait's 2 degree resolution,
then a whole number of 34 mm strides along a geodesic, so a planned leg is exactly what its
commands say."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from springworm_sim.control.phases import ANGLE_RESOLUTION, STRIDE
from springworm_sim.mission.geodesic import rotate, towards, walk

TURN_STEP_DEG = math.degrees(ANGLE_RESOLUTION)  # turns are whole multiples of the gait's 2 deg


@dataclass(frozen=True)
class Leg:
    """A turn on the spot (+ left, degrees), then ``strides`` strides along a geodesic."""

    start: np.ndarray  # (3,) on the head
    heading: np.ndarray  # (3,) unit tangent at the start, after the turn
    turn_deg: float
    strides: int

    @property
    def length(self) -> float:
        return self.strides * STRIDE

    @property
    def end(self) -> np.ndarray:
        """(3,) where the leg ends, on the head."""
        return self._end_pose()[0]

    @property
    def end_heading(self) -> np.ndarray:
        """(3,) unit tangent at the end."""
        return self._end_pose()[1]

    def _end_pose(self) -> tuple[np.ndarray, np.ndarray]:
        points, tangents = walk(self.start, self.heading, np.array([self.length]))
        return points[0, :], tangents[0, :]


def leg_to(at: np.ndarray, heading: np.ndarray, target: np.ndarray, extra: int = 0) -> Leg | None:
    """The quantised leg towards ``target``: the turn in 2 degree steps, then the rounded
    number of strides plus ``extra``; None if that is not at least one."""
    normal = at / np.linalg.norm(at)
    direction, distance = towards(at, target)
    turn = math.degrees(math.atan2(normal @ np.cross(heading, direction), heading @ direction))
    turn = TURN_STEP_DEG * round(turn / TURN_STEP_DEG) + 0.0
    strides = round(distance / STRIDE) + extra
    if strides < 1:
        return None
    return Leg(at, rotate(heading, normal, math.radians(turn)), turn, strides)
