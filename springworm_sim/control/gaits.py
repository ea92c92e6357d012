"""Gait controllers: phase machines in arc space (l, theta, phi) turned into reel angles.

A gait is a list of phases. Each phase names the claw that holds (its magnets switch on first,
then the other claw's switch off, each after the relay delay) and the backbone arc to reach.
The inverse kinematics turns the arc into the four cable length changes and the reel angles;
the reels move together, the fastest at the motor's 85 rpm limit; the bending angle is
quantised at the article's 2 degree resolution. The controller uses only what the robot
could sense: its own reel commands (motor encoders), its tail IMU's orientation, and which of
its magnets sense steel; never the simulator's hidden state (where a step edge is).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import partial

import numpy as np

from springworm_sim import kinematics, names
from springworm_sim.interfaces import Command, Observation
from springworm_sim.params import ParamError, Params, parse_spec

ANGLE_RESOLUTION = math.radians(2.0)  # article: angle control with a resolution of 2 degrees
SETTLE_S = 0.05  # s of dwell after the reels arrive, before the next phase switches magnets
SEEK_MIN_MAGNETS = 3  # a free claw grips only when this many of its magnets sense the surface
SEEK_MAX = math.radians(20.0)  # the most the backbone pitches towards the surface to find it
DRAW_IN = 0.003  # m the cables draw a claw that the seek could not seat towards the other
YAW_LEFT = 0.0  # phi that bends the spring towards +x0, the robot's left: a left turn
YAW_RIGHT = math.pi  # towards -x0 (cables 1 and 2 pulled): a right turn
PITCH_UP = math.pi / 2
OTHER_CLAW = {"head": "tail", "tail": "head"}  # the free claw when one claw anchors
TURN_STEP = math.radians(20.0)  # at most this much heading per turning cycle
# Off a pipe's axis a landing claw comes down rolled against the holding one: the spring must
# twist by d sin(2 psi) / 2R, d the claws' spacing, and the next phase hangs the worm on it at
# an angle. So a turn contracts the spring by about a stride (d = 106 mm against 124 at half a
# stride: less roll and less twist on the holding claw; with 30 mm the right turn on the 0.25 m
# pipe falls), and the landing claw seats four magnets before the other lets go: the claw that
# holds next grips the twist better on four than on three (docs/pipe_turn.md).
TURN_CONTRACTION = 0.035  # m
TURN_MIN_SEATED = 4


@dataclass(frozen=True)
class Phase:
    """Hold with ``anchor`` ('head', 'tail', 'both' or 'none') and move the backbone to an arc."""

    anchor: str
    contraction: float  # m the centreline is shorter than at rest
    theta: float = 0.0  # rad
    phi: float = 0.0  # rad
    cycle_end: bool = False  # the gait's cycle is complete when this phase is
    keep_arc: bool = False  # leave the backbone as it is (a magnet switch or a wait)
    dwell: float = 0.0  # s to stay once there
    seek: float = SEEK_MAX  # rad the backbone may pitch towards the surface to find it
    seat: bool = False  # both claws on: pitch towards the surface until both are seated
    # The free claw comes down until seated before its magnets go on: over an edge, magnets
    # switched on when merely in range clamp it perched on the edge.
    land_flat: bool = False
    # The free claw's seek goes on until this many of its magnets are seated.
    min_seated: int = SEEK_MIN_MAGNETS


def yaw_about(axes: np.ndarray, start_axes: np.ndarray) -> float:
    """Heading change (rad, + to the left) of the tail's z0 about the start's y0 (surface up).
    In Python floats: on 3-vectors they are several times quicker than numpy calls, and the
    products and sums come out the same, in the same order."""
    left, up, fwd = start_axes.T.tolist()
    z = axes[:, 2].tolist()
    along = _dot(z, up)
    z = [a - along * u for a, u in zip(z, up, strict=True)]
    return math.atan2(_dot(z, left), _dot(z, fwd))


def _dot(a: list[float], b: list[float]) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@dataclass
class GaitController:
    """Runs a cyclic list of phases (or a finite one, then holds with both claws)."""

    params: Params
    phases: list[Phase]
    repeat: bool = True
    name: str = ""
    turn_to: float | None = None  # rad of heading change to reach, closing the loop on the IMU
    turn_contraction: float = TURN_CONTRACTION  # m the spring is contracted while it turns
    turn_min_seated: int = TURN_MIN_SEATED  # magnets a turn's landing claw seats
    direction: str = "forward"  # the direction of travel the metrics measure
    hold_heading: bool = False  # steer each cycle back to the start's heading (the tail IMU)
    loop_from: int = 0  # a cyclic gait repeats from this phase (those before run once)
    cycles: int = 0
    phase_log: list[tuple[float, int, str, str]] = field(default_factory=list)
    cycle_log: list[float] = field(default_factory=list)  # when each cycle completed

    def continue_from(self, other: GaitController) -> None:
        """Start where another controller left the reels and magnets (a program's next step)."""
        self._reels = other._reels.copy()
        self._head_on, self._tail_on = other._head_on, other._tail_on

    def __post_init__(self) -> None:
        self._index = -1
        self._phase: Phase | None = None
        self._reels = np.zeros(4)
        self._target = np.zeros(4)
        self._head_on = self._tail_on = True
        self._timer = 0.0
        self._stage = "done"
        self._rate = self.params.cables.max_cable_speed / self.params.cables.reel_radius
        self._start_axes: np.ndarray | None = None
        self._heading = 0.0
        self._done_turning = False
        self._left: float | None = None  # rad of turn left when the last turning cycle began
        self._reset_seek()

    @property
    def current_phase(self) -> Phase | None:
        """The phase being run, as steered (None before the first)."""
        return self._phase

    @property
    def finished(self) -> bool:
        if self.turn_to is not None:
            return self._done_turning and self._stage == "done"
        return not self.repeat and self._index >= len(self.phases) - 1 and self._stage == "done"

    def _plan_turn(self) -> None:
        """Closed loop on heading: another turning cycle for what is left, until within 2 deg,
        or until a correction under half a turning step gains less than half that: on a wall
        each swing sags by more than such a correction, and the loop went on for six cycles
        short of the target, sinking 20 mm a cycle. A larger shortfall is tried again."""
        left = self.turn_to - self._heading
        stalled = (
            self._left is not None
            and abs(self._left) < TURN_STEP / 2
            and abs(left) > abs(self._left) - ANGLE_RESOLUTION / 2
        )
        overshot = self._left is not None and left * self._left < 0 and abs(left) < TURN_STEP / 2
        if abs(left) < ANGLE_RESOLUTION or stalled or overshot:
            self._done_turning = True
            return
        self._left = left
        self.phases = turn_phases(left, TURN_STEP, self.turn_contraction, self.turn_min_seated)[:2]
        self._index = -1

    def _reset_seek(self) -> None:
        """A new phase seeks from scratch."""
        self._press = 0.0  # rad of pitch towards the surface, to bring the free claw onto it
        self._best = (-1, 0.0)  # the best score the seek has had, and at what press
        self._held = 0  # the holding claw's seated magnets before the first press
        self._seek_over = False
        self._drawn = False  # the draw-in has been done (at most once a phase)

    def _seek(self, phase: Phase, obs: Observation) -> bool:
        """Whether to press again: pitch towards the surface, 2 degrees at a time, until the
        free claw has three magnets in range; then, with its magnets on as well, until three
        are seated. A press that loses magnets (the claw pivots off them, or the bend levers
        the holding claw off) is undone, back to the best press, and the seek ends; landing
        over an edge, a claw loses magnets on the way down and keeps going."""
        other = OTHER_CLAW.get(phase.anchor)
        free = ("head", "tail") if phase.seat else (other,) if other else ()
        if not free or self._seek_over:
            return False
        in_range = min(obs.magnets_touching[c] for c in free)
        seated = min(obs.magnets_seated[c] for c in free)
        held = obs.magnets_seated.get(phase.anchor, 0)
        score = in_range + seated
        if self._best[0] < 0:
            self._held = held
        if (
            not phase.land_flat
            and self._press > self._best[1]
            and (score < self._best[0] or held < self._held)
        ):
            self._press, self._seek_over = self._best[1], True
            return True
        if seated >= phase.min_seated or self._press >= phase.seek:
            return False
        if in_range >= SEEK_MIN_MAGNETS and not phase.land_flat:
            # Close enough: its magnets on pull it flat as well.
            self._head_on |= "head" in free
            self._tail_on |= "tail" in free
        if score > self._best[0]:
            self._best = (score, self._press)
        self._press += ANGLE_RESOLUTION
        return True

    def _draw_in(self, phase: Phase, obs: Observation) -> bool:
        """Whether to draw the free claw in, once: when the seek could not seat it (a payload's
        moment bends the spring off a wall and the claw lands nose-in on its leading magnets),
        both claws on, the cables pull it ``DRAW_IN`` towards the holding claw; the pull,
        above the steel, levers its trailing magnets down before the other claw lets go."""
        other = OTHER_CLAW.get(phase.anchor)
        if (
            other is None
            or phase.land_flat
            or self._drawn
            or self._press <= 0
            or obs.magnets_seated[other] >= SEEK_MIN_MAGNETS
        ):
            return False
        self._drawn = True
        self._head_on = self._tail_on = True
        return True

    def _steer(self, phase: Phase) -> Phase:
        """With ``hold_heading``, the cycle's last phase (the leading claw swinging free on the
        extending spring) bends back towards the start's heading when the tail IMU says it is
        off by the 2-degree resolution or more; the next phase straightens the spring and the
        other claw follows, as in a turn. A head-anchored swing turns the tail the other way."""
        if not (self.hold_heading and phase.cycle_end) or abs(self._heading) < ANGLE_RESOLUTION:
            return phase
        correction = -self._heading if phase.anchor == "tail" else self._heading
        theta = min(abs(correction), TURN_STEP)
        return replace(phase, theta=theta, phi=YAW_LEFT if correction > 0 else YAW_RIGHT)

    def reel_targets(self, phase: Phase, press: float = 0.0) -> np.ndarray:
        """Reel angles (rad) for a phase's arc, plus ``press`` rad of pitch towards the surface
        (-y0): inverse kinematics from arc to cables to reels."""
        bb, cb = self.params.backbone, self.params.cables
        theta = round(phase.theta / ANGLE_RESOLUTION) * ANGLE_RESOLUTION
        bend = theta * np.array([math.cos(phase.phi), math.sin(phase.phi)]) - [0.0, press]
        dl = kinematics.arc_to_cable_deltas(
            bb.rest_length - phase.contraction,
            float(np.hypot(*bend)),
            math.atan2(bend[1], bend[0]),
            a=cb.hole_x,
            b=cb.hole_y,
            l0=bb.rest_length,
        )
        return kinematics.cable_deltas_to_reel_angles(dl, reel_radius=cb.reel_radius)

    def _start(self, t: float) -> None:
        self._index += 1
        if self._index >= len(self.phases):
            self._index = self.loop_from
        phase = self._steer(self.phases[self._index])
        self._phase = phase
        self._reset_seek()
        self._target = self._reels.copy() if phase.keep_arc else self.reel_targets(phase)
        self._stage = "grip"
        self._timer = t
        self.phase_log.append((t, self._index, phase.anchor, self.name))

    def __call__(self, t: float, dt: float, obs: Observation) -> Command:
        """The command for time ``t``; ``dt`` is the control period."""
        relay = self.params.claws.relay_delay + 0.01
        if self._start_axes is None:
            self._start_axes = obs.tail_axes.copy()
        self._heading = _unwrap(self._heading, yaw_about(obs.tail_axes, self._start_axes))
        if (
            self.turn_to is not None
            and self._stage == "done"
            and (self._index < 0 or self._index >= len(self.phases) - 1)
        ):
            self._plan_turn()
        if self._stage == "done" and not self.finished:
            self._start(t)
        phase = self._phase
        if phase is not None and self._stage == "grip":
            # The holding claw grips first, so the worm is never loose.
            self._head_on |= phase.anchor in ("head", "both")
            self._tail_on |= phase.anchor in ("tail", "both")
            if t - self._timer >= relay:
                self._head_on = phase.anchor in ("head", "both")
                self._tail_on = phase.anchor in ("tail", "both")
                self._stage, self._timer = "release", t
        elif phase is not None and self._stage == "release":
            if t - self._timer >= relay:
                self._stage = "move"
        elif phase is not None and self._stage == "move":
            step = self._target - self._reels
            biggest = np.max(np.abs(step))
            limit = self._rate * dt
            self._reels = (
                self._target.copy()
                if biggest <= limit
                else (self._reels + step * (limit / biggest))
            )
            if biggest <= limit:
                self._stage, self._timer = "settle", t
        elif (
            phase is not None
            and self._stage == "settle"
            and (t - self._timer >= max(SETTLE_S, phase.dwell))
        ):
            if self._seek(phase, obs):
                self._target = self.reel_targets(phase, self._press)
                self._stage = "move"
            elif self._draw_in(phase, obs):
                self._target = self.reel_targets(
                    replace(phase, contraction=phase.contraction + DRAW_IN), self._press
                )
                self._stage = "move"
            else:
                self._stage = "done"
                if phase.cycle_end:
                    self.cycles += 1
                    self.cycle_log.append(t)
        if self.finished and self.phases and self.phases[-1].anchor != "none":
            self._head_on = self._tail_on = True
        return Command(self._reels.copy(), self._head_on, self._tail_on)


@dataclass
class Program:
    """Controllers run one after the other: the remote-control stream, and composite gaits."""

    steps: list[GaitController]
    name: str = "program"
    direction: str = "forward"

    def __post_init__(self) -> None:
        self._current = 0
        self.phase_log: list[tuple[float, int, str, str]] = []

    @property
    def cycles(self) -> int:
        return sum(step.cycles for step in self.steps)

    @property
    def cycle_log(self) -> list[float]:
        return sorted(t for step in self.steps for t in step.cycle_log)

    @property
    def finished(self) -> bool:
        return self._current >= len(self.steps) - 1 and self.steps[-1].finished

    def __call__(self, t: float, dt: float, obs: Observation) -> Command:
        step = self.steps[self._current]
        if step.finished and self._current < len(self.steps) - 1:
            self._current += 1
            self.steps[self._current].continue_from(step)
            step = self.steps[self._current]
        logged = len(step.phase_log)
        command = step(t, dt, obs)
        self.phase_log += step.phase_log[logged:]
        return command


def _unwrap(previous: float, angle: float) -> float:
    """``angle`` shifted by whole turns to lie within pi of ``previous``."""
    return angle + 2 * math.pi * round((previous - angle) / (2 * math.pi))


def _number(
    spec: str, options: dict[str, str], key: str, default: float, lo: float, hi: float
) -> float:
    if key not in options:
        return default
    try:
        value = float(options[key])
    except ValueError:
        raise ParamError(f"--gait {spec}: {key} must be a number, got {options[key]!r}") from None
    if not (lo <= value <= hi):
        raise ParamError(f"--gait {spec}: {key} must be in [{lo:g}, {hi:g}], got {value:g}")
    return value


def crawl(stride: float, backward: bool = False, lift: float = 0.0) -> list[Phase]:
    """Inchworm: one claw holds while the spring contracts, the other while it extends.

    With ``lift`` (rad) the spring also pitches up, so the moving claw rises over an obstacle;
    it then comes down, 2 degrees at a time, until three of its magnets are seated on steel
    (wherever that is: the gait does not know where the step is; merely in range, a claw can
    be perched on the edge).
    """
    first, second = ("tail", "head") if backward else ("head", "tail")
    if not lift:
        return [Phase(first, stride), Phase(second, 0.0, cycle_end=True)]
    # Lift first, then move: the rising claw clears an edge before it travels towards it.
    seek = lift + SEEK_MAX
    return [
        Phase(first, 0.0, lift, PITCH_UP, seek=0.0),
        Phase(first, stride, lift, PITCH_UP, seek=seek, land_flat=True),
        Phase(second, stride, lift, PITCH_UP, seek=0.0),
        Phase(second, 0.0, lift, PITCH_UP, cycle_end=True, seek=seek, land_flat=True),
    ]


def pitch_phases(angle: float) -> list[Phase]:
    """Lift the head by ``angle`` (rad) with the tail holding, then lower it."""
    # No seeking: lifting the head off the surface is the point.
    return [
        Phase("tail", 0.0, abs(angle), PITCH_UP if angle > 0 else -PITCH_UP, seek=0.0),
        Phase("tail", 0.0, 0.0, 0.0, cycle_end=True),
    ]


def turn_phases(
    angle: float, step: float, contraction: float, min_seated: int = SEEK_MIN_MAGNETS
) -> list[Phase]:
    """Turn by ``angle`` (rad, + left) in steps: the head swings with the tail holding, then the
    tail follows with the head holding; each landing claw seats ``min_seated`` magnets."""
    n = max(1, math.ceil(abs(angle) / step - 1e-9))
    theta = abs(angle) / n
    phi = YAW_LEFT if angle > 0 else YAW_RIGHT
    phases = []
    for _ in range(n):
        phases += [
            Phase("tail", contraction, theta, phi, min_seated=min_seated),
            Phase("head", contraction, 0.0, 0.0, cycle_end=True, min_seated=min_seated),
        ]
    return phases


GaitFactory = Callable[[Params, str, dict[str, str]], "GaitController | Program"]


SEAT = Phase("both", 0.0, seat=True)  # press both claws flat on a curved surface, once


def _forward(params: Params, spec: str, opts: dict[str, str]) -> GaitController:
    stride = _number(spec, opts, "stride", 0.034, 0.002, 0.05)
    return GaitController(
        params, [SEAT, *crawl(stride)], name="forward", hold_heading=True, loop_from=1
    )


def _backward(params: Params, spec: str, opts: dict[str, str]) -> GaitController:
    stride = _number(spec, opts, "stride", 0.034, 0.002, 0.05)
    return GaitController(
        params,
        [SEAT, *crawl(stride, backward=True)],
        name="backward",
        direction="backward",
        hold_heading=True,
        loop_from=1,
    )


def _turner(
    params: Params, spec: str, opts: dict[str, str], angle: float, name: str
) -> GaitController:
    """A closed-loop turn by ``angle`` rad, with the turn's options from ``opts``."""
    contraction = _number(spec, opts, "contraction", TURN_CONTRACTION, 0.0, 0.04)
    seated = _number(spec, opts, "min_seated", TURN_MIN_SEATED, 1, names.MAGNETS_PER_CLAW)
    if seated != int(seated):
        raise ParamError(f"--gait {spec}: min_seated must be a whole number, got {seated:g}")
    return GaitController(
        params,
        [],
        repeat=False,
        name=name,
        turn_to=angle,
        turn_contraction=contraction,
        turn_min_seated=int(seated),
    )


def _turn(params: Params, spec: str, opts: dict[str, str]) -> GaitController:
    angle = math.radians(_number(spec, opts, "angle_deg", 90.0, -720.0, 720.0))
    return _turner(params, spec, opts, angle, "turn")


def _spin(params: Params, spec: str, opts: dict[str, str]) -> GaitController:
    return _turner(params, spec, opts, 2 * math.pi, "spin")


def _lateral(params: Params, spec: str, opts: dict[str, str]) -> GaitController | Program:
    side = opts.get("direction", "left")
    if side not in ("left", "right"):
        raise ParamError(f"--gait {spec}: direction must be left or right, got {side!r}")
    stride = _number(spec, opts, "stride", 0.034, 0.002, 0.05)
    quarter = math.pi / 2 if side == "left" else -math.pi / 2
    turn = _turner(params, spec, {}, quarter, "turn")
    return Program(
        [turn, GaitController(params, crawl(stride), name="forward", hold_heading=True)],
        name="lateral",
        direction=side,
    )


def _climb(
    params: Params, spec: str, opts: dict[str, str], default_lift_deg: float = 45.0
) -> GaitController:
    lift = math.radians(_number(spec, opts, "lift_deg", default_lift_deg, 0.0, 60.0))
    stride = _number(spec, opts, "stride", 0.034, 0.002, 0.05)
    return GaitController(params, crawl(stride, lift=lift), name=spec.split(":")[0])


# Crossing a ditch no wider than a claw (55 mm), the crawl bridges it with a small lift: the
# free claw goes up 15 degrees, travels, and comes down until seated. Unlifted, the claw that
# reaches out over the gap sags, its front butts the far wall and the worm anchors on one or two
# magnets; the lifts that cross under every seed are in docs/ditch.md.
_bridge = partial(_climb, default_lift_deg=15.0)


def _pitch(params: Params, spec: str, opts: dict[str, str]) -> GaitController:
    angle = math.radians(_number(spec, opts, "angle_deg", 10.0, -40.0, 40.0))
    return GaitController(params, pitch_phases(angle), name="pitch")


def _hold(params: Params, spec: str, opts: dict[str, str]) -> GaitController:
    del opts
    return GaitController(params, [Phase("both", 0.0)], repeat=False, name="hold")


GAITS: dict[str, tuple[GaitFactory, tuple[str, ...]]] = {
    "forward": (_forward, ("stride",)),
    "backward": (_backward, ("stride",)),
    "turn": (_turn, ("angle_deg", "contraction", "min_seated")),
    "spin": (_spin, ("contraction", "min_seated")),
    "lateral": (_lateral, ("direction", "stride")),
    "pitch": (_pitch, ("angle_deg",)),
    "climb-step": (_climb, ("lift_deg", "stride")),
    "cross-ditch": (_bridge, ("lift_deg", "stride")),
    "hold": (_hold, ()),
}
"""Every gait by name, with the options it takes."""


def build_gait(spec: str, params: Params) -> GaitController | Program:
    """A gait controller from ``NAME[:key=value,...]``."""
    name, options = parse_spec(spec, "gait")
    if name not in GAITS:
        raise ParamError(f"--gait {spec}: unknown gait {name!r}; allowed: {', '.join(GAITS)}")
    factory, keys = GAITS[name]
    unknown = sorted(set(options) - set(keys))
    if unknown:
        allowed = ", ".join(keys) or "none"
        raise ParamError(f"--gait {spec}: unknown option {unknown[0]!r}; allowed: {allowed}")
    return factory(params, spec, options)
