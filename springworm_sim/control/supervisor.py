"""The fault supervisor: a controller around any other that watches what the robot's drivers
measure for the faults it can sense, reports each (``faults_detected``) and adapts.

It reads only the hardware's readings (``Observation.coil_current``, ``cable_tension``) and
its own commands, never which fault a run injected:

- **a dead magnet**: one coil of a claw draws no current while the claw's relay is closed.
  The claw holds with its other four; the gait goes on.
- **a stuck relay**: a claw's coils draw current that does not follow the command, none when
  told on (stuck open: the claw cannot hold) or all when told off (welded: it cannot let go).
  The worm stops safely: both claws told on, the reels held where they are.
- **a slack cable**: a cable wound in feels no load while the others are loaded, with one
  claw free (so the spring takes the cables' arc). The supervisor pauses the gait (its last
  command held), winds that reel in at the motor's speed until the cable takes load again,
  keeps the extra from then on and lets the gait go on. One cable is felt for at a time.
- **a broken cable**: the same, but winding in ``MAX_TAKE_UP`` brings no load: stop safely.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from springworm_sim import names
from springworm_sim.interfaces import Command, Controller, Observation
from springworm_sim.params import Params

CURRENT_ON = 0.5  # of the rated current: a coil drawing more is on
WOUND = 0.001  # m: a reel wound in further than this from rest should have its cable taut
SLACK_N = 0.1  # N: a cable reading less is slack ...
LOADED_N = 1.0  # N: ... when the other cables' mean is over this
SLACK_S = 0.2  # s the reading must last before the supervisor acts on it
MAX_TAKE_UP = 0.015  # m: the most a cable is wound in to find its load; beyond, it is broken
MIN_TAKE_UP = 0.0005  # m: a load found within this is the cable's tolerance: not reported


@dataclass
class Watch:
    """How long a reading has lasted: ``since`` when, or None while it does not hold."""

    since: float | None = None

    def held(self, now: float, holds: bool, for_s: float) -> bool:
        """Update with this period's reading; True once it has held ``for_s``."""
        if not holds:
            self.since = None
            return False
        if self.since is None:
            self.since = now
        return now - self.since >= for_s


@dataclass
class Supervisor:
    """``inner``'s commands, watched for faults and adapted (the module's docstring)."""

    inner: Controller
    params: Params
    detected: list[dict[str, Any]] = field(default_factory=list)
    stopped: str = ""  # why the worm stopped safely ("" while it goes on)
    take_up: np.ndarray = field(default_factory=lambda: np.zeros(names.N_CABLES))  # m wound in
    last: Command | None = None
    since_switch: float = 0.0  # s since the last magnet command changed
    _dead: set[tuple[str, int]] = field(default_factory=set)
    _relay: dict[str, Watch] = field(default_factory=dict)
    _slack: list[Watch] = field(default_factory=lambda: [Watch() for _ in range(names.N_CABLES)])
    _feeling: int | None = None  # the cable being wound in to find its load (the gait paused)
    _inner_last: Command | None = None  # the inner controller's last command, held meanwhile

    @property
    def name(self) -> str:
        return self.inner.name

    @property
    def direction(self) -> str:
        return self.inner.direction

    @property
    def phase_log(self) -> list[tuple[float, int, str, str]]:
        return self.inner.phase_log

    @property
    def cycles(self) -> int:
        return self.inner.cycles

    @property
    def cycle_log(self) -> list[float]:
        return self.inner.cycle_log

    @property
    def finished(self) -> bool:
        return bool(self.stopped) or self.inner.finished

    def __call__(self, t: float, dt: float, obs: Observation) -> Command:
        """The inner controller's command, unless a fault has stopped the worm."""
        if not self.stopped and self.last is not None and obs.coil_current is not None:
            self._check_coils(t, obs.coil_current, self.last)
        if not self.stopped and self.last is not None and obs.cable_tension is not None:
            self._check_cables(t, dt, obs.cable_tension, self.last)
        if self.stopped and self.last is not None:
            command = Command(self.last.reel_angles, True, True)
        else:
            if self._feeling is not None and self._inner_last is not None:
                command = self._inner_last  # the gait paused while a cable is felt for
            else:
                command = self.inner(t, dt, obs)
            self._inner_last = command
            r = self.params.cables.reel_radius
            command = Command(
                command.reel_angles - self.take_up / r, command.head_on, command.tail_on
            )
        if self.last is None or (command.head_on, command.tail_on) != (
            self.last.head_on,
            self.last.tail_on,
        ):
            self.since_switch = 0.0
        self.since_switch += dt
        self.last = command
        return command

    def _report(self, t: float, kind: str, **detail: Any) -> None:
        self.detected.append({"kind": kind, "time_s": round(t, 3), **detail})

    def _stop(self, t: float, why: str) -> None:
        if not self.stopped:
            self.stopped = why
            self._report(t, "stopped", reason=why)

    def _check_coils(self, t: float, current: np.ndarray, last: Command) -> None:
        """Dead coils and stuck relays, from each claw's coil currents under the last command
        (once the relay has had its time to switch)."""
        if self.since_switch < self.params.claws.relay_delay:
            return
        m = names.MAGNETS_PER_CLAW
        for k, (claw, on) in enumerate(zip(names.CLAWS, (last.head_on, last.tail_on), strict=True)):
            drawing = current[k * m : (k + 1) * m] > CURRENT_ON
            stuck = bool(on and not drawing.any()) or bool(not on and drawing.all())
            if stuck:
                self._report(t, "stuck-relay", claw=claw, state="on" if drawing.all() else "off")
                self._stop(t, f"the {claw} claw's relay does not follow its command")
                return
            for j in np.flatnonzero(~drawing) if on else ():
                if (claw, int(j)) not in self._dead:
                    self._dead.add((claw, int(j)))
                    self._report(t, "dead-magnet", claw=claw, index=int(j))

    def _check_cables(self, t: float, dt: float, tension: np.ndarray, last: Command) -> None:
        """Slack and broken cables, while exactly one claw holds: a cable wound in that feels
        no load beside loaded ones is wound in, the gait paused, until it does, or found
        broken."""
        if self._feeling is not None:
            self._feel(t, dt, self._feeling, tension)
            return
        r = self.params.cables.reel_radius
        settled = self.since_switch > 2 * self.params.claws.relay_delay
        one_free = last.head_on != last.tail_on and settled
        wound = -last.reel_angles * r > WOUND
        for i in range(names.N_CABLES):
            others = np.delete(tension, i).mean()
            slack = one_free and wound[i] and tension[i] < SLACK_N and others > LOADED_N
            if self._slack[i].held(t, slack, SLACK_S):
                self._feeling = i
                return

    def _feel(self, t: float, dt: float, i: int, tension: np.ndarray) -> None:
        """Wind cable ``i`` in at the motor's speed until it takes load (report it, once it
        took more than the cable's tolerance) or ``MAX_TAKE_UP`` brings none (broken)."""
        if tension[i] >= SLACK_N:
            self._feeling = None
            self._slack[i] = Watch()
            cable = i + 1
            reported = any(
                d["kind"] == "slack-cable" and d["cable"] == cable for d in self.detected
            )
            if self.take_up[i] >= MIN_TAKE_UP and not reported:
                mm = round(float(self.take_up[i]) * 1e3, 2)
                self._report(t, "slack-cable", cable=cable, take_up_mm=mm)
            return
        self.take_up[i] += self.params.cables.max_cable_speed * dt
        if self.take_up[i] > MAX_TAKE_UP:
            self._report(t, "broken-cable", cable=i + 1)
            self._stop(t, f"cable {i + 1} takes no load")
