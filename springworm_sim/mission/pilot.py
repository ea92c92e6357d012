"""The operator of the remote-control mode: drives the route a few strides at a time.

The article's worm is remote-controlled on the head: an operator watches it and sends
commands. The pilot does the same with the command language of ``control.remote``: before each
burst of ``burst`` strides it looks at the worm from outside (where it is on the head and which
way it points, as an overview camera shows it: ``Observation.overview``), sends ``turn`` to
face the way to the next waypoint when it is off by the gait's 2 degree resolution or more
(unless it is within ``STEER_FROM`` strides), then ``forward`` (``backward`` on the way down,
retracing the route tail first). A waypoint is reached within half a stride. Open-loop
commands drift: the crawl's heading wanders a few degrees over a metre, which the 47 mm a
lattice corridor has to spare does not absorb. The way is the planned line from the waypoint
before: the pilot aims at the point ``LOOKAHEAD`` strides on along it (pure pursuit), so a
worm that left a station off to the side comes back into the lane the route checked, instead
of crossing the lattice on a parallel line of its own.

At a station the pilot turns the worm to each look's heading, as far as the turn is clear
(``turn_clear``, from where the worm really is); a look it cannot turn at least half way to
is skipped (``skipped``), and one it turns part way counts in ``shortened``.

A mission that enters by the port first follows the ``approach`` waypoints, from the start on
the launch plate to the route's start on the head, and leaves by them at the end, tail first;
through the port it does not steer (``Waypoint.steer``): a turn there would swing the worm
against the hole's rim, and the worm, started on the hole's axis, keeps within a millimetre
or two of it over the 0.3 m.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from springworm_sim.control.controller import Program
from springworm_sim.control.phases import ANGLE_RESOLUTION, STRIDE
from springworm_sim.control.remote import parse_commands
from springworm_sim.interfaces import Command, Observation
from springworm_sim.mission.route import Route
from springworm_sim.params import Params
from springworm_sim.scenes.surfaces import Surface

BURST = 4  # strides between looks: about 16 s, an operator's pace
STEER_FROM = 2.5  # strides: nearer a waypoint than this the pilot no longer turns towards it
LOOKAHEAD = 3.0  # strides along the planned line ahead of the worm that the pilot aims at:
# 50 mm off the line (the most measured) is then a 26 degree turn back towards it


class Goal(NamedTuple):
    """A waypoint to reach (forwards or tail first, steering or not), or, with ``look``, a
    heading to turn to there."""

    point: np.ndarray
    backward: bool
    steer: bool
    look: np.ndarray | None = None


def _quantised(axis: np.ndarray, want: np.ndarray, normal: np.ndarray) -> float:
    """The turn (rad, + left about ``normal``) from ``axis`` to ``want``, in whole multiples
    of the gait's angle resolution."""
    error = math.atan2(np.cross(axis, want) @ normal, axis @ want)
    return float(round(error / ANGLE_RESOLUTION) * ANGLE_RESOLUTION)


@dataclass
class Pilot:
    """A controller that sends the command stream burst by burst, closing the loop by eye."""

    params: Params
    route: Route  # on a head whose sphere is centred at the origin
    # (point, steer): waypoints from the start to the route's, the first the start itself
    approach: tuple[tuple[np.ndarray, bool], ...] = ()
    surface: Surface | None = None  # its normal is the one to steer about; the head's if None
    # whether the worm, at this centre with this axis (tail plate to head plate) and its spring
    # this much (m) shorter than at the start, can turn by this much (rad) on the spot clear of
    # everything: a look that cannot is skipped, as an operator watching would
    turn_clear: Callable[[np.ndarray, np.ndarray, float, float], bool] | None = None
    burst: int = BURST
    name: str = "mission"
    direction: str = "forward"
    sent: list[str] = field(default_factory=list)  # every command, in order
    skipped: int = 0  # looks not made: the worm was too near something to turn half way
    shortened: int = 0  # looks turned only part of the way, as far as was clear
    # each look: where it was planned (the station), and where the worm was (centre, axis)
    stances: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = field(default_factory=list)

    def __post_init__(self) -> None:
        # In by the approach, then the route's own goals (a tour's, ``mission.tour``) or up
        # its legs and back down them tail first, then out by the approach, tail first. The
        # leg to a waypoint is steered as the leg from it is on the way back.
        points = [*self.approach, *((p, True) for p in self.route.waypoints)]
        first = len(self.approach)
        tour: tuple[Goal, ...] = getattr(self.route, "goals", ())
        if tour:
            inward = [
                Goal(p, False, steer)
                for (p, _), (_, steer) in zip(points[1 : first + 1], points, strict=False)
            ]
            outward = [Goal(p, True, steer) for p, steer in points[first - 1 :: -1]]
            self._goals = [*inward, *tour, *(outward if first else [])]
        else:
            up = [
                Goal(p, False, steer)
                for (p, _), (_, steer) in zip(points[1:], points, strict=False)
            ]
            self._goals = up + [Goal(p, True, steer) for p, steer in points[-2::-1]]
        self._goal = 0
        self._heading_for = -1  # the goal the last burst of strides went towards
        self._origin = points[0][0]  # where the line to the next waypoint starts
        self._span = 0.0  # tail plate to head plate at the start, the spring at rest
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
        normal = self.surface.normal(centre) if self.surface else centre / np.linalg.norm(centre)
        axis = head - tail
        axis -= (axis @ normal) * normal
        self._span = self._span or float(np.linalg.norm(axis))
        while self._goal < len(self._goals):
            goal = self._goals[self._goal]
            if goal.look is not None:  # turn on the spot to look that way, once
                self._goal += 1
                self.stances.append((goal.point, centre, axis))
                turn = self._clear_part(centre, axis, _quantised(axis, goal.look, normal))
                if turn:
                    return [f"turn {math.degrees(turn):g}"]
                continue
            to_goal = goal.point - centre
            to_goal -= (to_goal @ normal) * normal
            distance = float(np.linalg.norm(to_goal))
            # A goal the last burst went past (now behind the worm as it goes) is reached;
            # unsteered (or within STEER_FROM of it), the worm goes on along its axis, so its
            # strides count along that: a stride on from beside a goal only passes it.
            along = float(to_goal @ axis) / float(np.linalg.norm(axis))
            ahead = -along if goal.backward else along
            aim = goal.steer and distance > STEER_FROM * STRIDE
            strides = min(self.burst, round((distance if aim else ahead) / STRIDE))
            passed = self._goal == self._heading_for and ahead < -STRIDE / 2
            if strides > 0 and not passed:
                break
            self._origin = goal.point
            self._goal += 1
        else:
            return []
        self._heading_for = self._goal
        # Within a couple of strides the bearing swings wildly with every millimetre: go on.
        way = self._pursuit(centre, goal.point, normal)
        turn = _quantised(axis, -way if goal.backward else way, normal) if aim else 0.0
        lines = [f"turn {math.degrees(turn):g}"] if turn else []
        return [*lines, f"{'backward' if goal.backward else 'forward'} {strides}"]

    def _pursuit(self, centre: np.ndarray, goal: np.ndarray, normal: np.ndarray) -> np.ndarray:
        """The way (a tangent at ``centre``) to the point ``LOOKAHEAD`` strides on along the
        line from ``_origin`` to ``goal`` from the worm's place beside it (the goal itself
        once that is nearer)."""
        line = goal - self._origin
        length = float(np.linalg.norm(line))
        aim = goal
        if length > 0:
            on = float(np.clip((centre - self._origin) @ line / length, 0.0, length))
            aim = self._origin + line * min(1.0, (on + LOOKAHEAD * STRIDE) / length)
        way = aim - centre
        tangent: np.ndarray = way - (way @ normal) * normal
        return tangent

    def _clear_part(self, centre: np.ndarray, axis: np.ndarray, turn: float) -> float:
        """As much of ``turn`` (rad) as the worm can make on the spot clear of everything, in
        whole steps of the gait's resolution; none, counted as skipped, if that is under
        half of it."""
        shorter = max(0.0, self._span - float(np.linalg.norm(axis)))
        if not turn or self.turn_clear is None or self.turn_clear(centre, axis, turn, shorter):
            return turn
        steps = round(abs(turn) / ANGLE_RESOLUTION)
        for k in range(steps - 1, (steps + 1) // 2 - 1, -1):
            part = math.copysign(k * ANGLE_RESOLUTION, turn)
            if self.turn_clear(centre, axis, part, shorter):
                self.shortened += 1
                return part
        self.skipped += 1
        return 0.0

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
