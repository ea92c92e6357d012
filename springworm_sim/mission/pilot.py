"""The operator of the remote-control mode: drives the route a few strides at a time.

The article's worm is remote-controlled on the head: an operator watches it and sends
commands. The pilot does the same with the command language of ``control.remote``: before each
burst of ``burst`` strides it looks at the worm from outside (where it is on the head and which
way it points, as an overview camera shows it: ``Observation.overview``), sends ``turn`` to
face the next waypoint when it is off by the gait's 2 degree resolution or more (unless it is
within ``STEER_FROM`` strides), then
``forward`` (``backward`` on the way down, retracing the route tail first). A waypoint is
reached within half a stride. Open-loop commands drift: the crawl's heading wanders a few
degrees over a metre, which the 47 mm a lattice corridor has to spare does not absorb.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from springworm_sim.control.controller import Program
from springworm_sim.control.phases import ANGLE_RESOLUTION, STRIDE
from springworm_sim.control.remote import parse_commands
from springworm_sim.interfaces import Command, Observation
from springworm_sim.mission.route import Route
from springworm_sim.params import Params

BURST = 4  # strides between looks: about 16 s, an operator's pace
STEER_FROM = 2.5  # strides: nearer a waypoint than this the pilot no longer turns towards it


@dataclass
class Pilot:
    """A controller that sends the command stream burst by burst, closing the loop by eye."""

    params: Params
    route: Route  # on a head whose sphere is centred at the origin
    burst: int = BURST
    name: str = "mission"
    direction: str = "forward"
    sent: list[str] = field(default_factory=list)  # every command, in order

    def __post_init__(self) -> None:
        points = list(self.route.waypoints)
        # Up to the top forwards, then back through the same waypoints tail first.
        self._goals = [(p, False) for p in points[1:]] + [(p, True) for p in points[-2::-1]]
        self._goal = 0
        # Every burst's steps join one program, which chains them and keeps their logs.
        self._program: Program | None = None

    @property
    def finished(self) -> bool:
        return self._goal >= len(self._goals) and (self._program is None or self._program.finished)

    @property
    def cycles(self) -> int:
        return self._program.cycles if self._program else 0

    @property
    def cycle_log(self) -> list[float]:
        return self._program.cycle_log if self._program else []

    @property
    def phase_log(self) -> list[tuple[float, int, str, str]]:
        return self._program.phase_log if self._program else []

    def next_commands(self, tail: np.ndarray, head: np.ndarray) -> list[str]:
        """The next burst, from where the worm is (its tail and head plates, world m)."""
        centre = (tail + head) / 2
        normal = centre / np.linalg.norm(centre)
        while self._goal < len(self._goals):
            target, backward = self._goals[self._goal]
            to_goal = target - centre
            to_goal -= (to_goal @ normal) * normal
            distance = float(np.linalg.norm(to_goal))
            strides = min(self.burst, round(distance / STRIDE))
            if strides > 0:
                break
            self._goal += 1
        else:
            return []
        axis = head - tail
        axis -= (axis @ normal) * normal
        want = -to_goal if backward else to_goal
        error = math.atan2(np.cross(axis, want) @ normal, axis @ want)
        # Within a couple of strides the bearing swings wildly with every millimetre: go on.
        aim = distance > STEER_FROM * STRIDE
        turn = round(error / ANGLE_RESOLUTION) * ANGLE_RESOLUTION if aim else 0.0
        lines = [f"turn {math.degrees(turn):g}"] if turn else []
        return [*lines, f"{'backward' if backward else 'forward'} {strides}"]

    def __call__(self, t: float, dt: float, obs: Observation) -> Command:
        """The running program's command; before it starts and whenever a burst is done, the
        pilot looks at the worm and sends the next burst."""
        if self._program is None or (self._program.finished and self._goal < len(self._goals)):
            self._send_next_burst(obs)
        if self._program is None:
            raise RuntimeError("pilot: the route has no stride to send from the start")
        return self._program(t, dt, obs)

    def _send_next_burst(self, obs: Observation) -> None:
        """The next burst's steps join the program (none when the route is done)."""
        if obs.overview is None:
            raise RuntimeError("pilot: the scene gives no overview of the worm to steer by")
        tail, head = obs.overview
        lines = self.next_commands(tail, head)
        if not lines:
            return
        steps = parse_commands(lines, self.params).steps
        if self._program is None:
            self._program = Program(steps, name=self.name)
        else:
            self._program.steps += steps
        self.sent += lines
