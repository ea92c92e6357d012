"""The types that pass between the simulation and the controllers: what the robot senses
(``Observation``), what a controller asks of the hardware (``Command``), and what a rollout
drives (``Controller``). Both the simulation and the controllers import them; neither imports
the other."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np


@dataclass(frozen=True)
class Observation:
    """What the robot senses: its tail IMU's orientation (the tail plate's axes in the world)
    and, for each claw, how many of its magnets sense steel within their range."""

    tail_axes: np.ndarray  # (3, 3) columns x0, y0, z0 of the tail plate
    magnets_touching: dict[str, int] = field(default_factory=lambda: {"head": 5, "tail": 5})
    # Where the tail and head plates are (world, m), as a camera watching from outside sees
    # them: the remote operator's view (mission.pilot); the robot's own gaits never use it.
    overview: np.ndarray | None = None  # (2, 3): the tail plate, then the head plate
    # Magnets flat on the steel (within 0.1 mm), not merely within range: a claw perched on
    # an edge or tilted on a tight curve has several in range but few seated.
    magnets_seated: dict[str, int] = field(default_factory=lambda: {"head": 5, "tail": 5})
    # What the drivers measure: each magnet's coil current as a fraction of its rated current
    # (head 0-4, then tail 0-4; 0 with the relay open), and each cable's tension (N, 1-4) as
    # its reel motor's load tells it. None where not read: a run no supervisor watches
    # (``Simulation(monitor=False)``), a controller's unit tests.
    coil_current: np.ndarray | None = None  # (10,)
    cable_tension: np.ndarray | None = None  # (4,)


@dataclass
class Command:
    """What the controller asks of the hardware this step."""

    reel_angles: np.ndarray  # rad paid out from rest, cables 1..4
    head_on: bool
    tail_on: bool


class Controller(Protocol):
    """What a rollout drives: a gait, a program of gaits or the mission's pilot. The rollout
    only reads its name, direction and logs."""

    @property
    def name(self) -> str:
        """The gait's or program's name, for logs and progress bars."""

    @property
    def direction(self) -> str:
        """The direction of travel the metrics measure (forward, backward, left, right)."""

    @property
    def phase_log(self) -> list[tuple[float, int, str, str]]:
        """(time, phase index, anchoring claw, gait) at each phase's start."""

    @property
    def finished(self) -> bool:
        """A finite controller (a command stream) has done its last command."""

    @property
    def cycles(self) -> int:
        """Gait cycles completed."""

    @property
    def cycle_log(self) -> list[float]:
        """When each gait cycle completed (s)."""

    def __call__(self, t: float, dt: float, obs: Observation) -> Command:
        """The command for time ``t`` (s), given the control period ``dt`` and what the robot
        senses."""
