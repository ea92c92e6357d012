"""The gait controller's transitions: pure functions from one state to the next.

Each phase runs through the stages in order: ``GRIP`` (the holding claw's magnets switch on,
then, after the relay delay, the other claw's off), ``RELEASE`` (the relay delay again, so the
other claw has let go), ``MOVE`` (the reels run to the phase's arc together, the fastest at the
motor's 85 rpm limit), ``SETTLE`` (a dwell, then the free claw's seek, ``control.seek``: a
press towards the surface or a draw-in, and ``MOVE`` again) and ``DONE`` (the next phase
starts; a closed-loop turn first plans its next cycle).

``transition`` is one control period, a function of the configuration, the state, the time
and what the robot senses: it returns the new state and the command and changes nothing else,
so tests drive it without MuJoCo. It uses only what the robot could sense: its own reel
commands (motor encoders), its tail IMU's orientation, and which of its magnets sense steel;
never the simulator's hidden state (where a step edge is). The reel angles come from the arc by
the inverse kinematics; the bending angle is quantised at the article's 2 degree resolution.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from springworm_sim import kinematics
from springworm_sim.control.phases import (
    ANGLE_RESOLUTION,
    TURN_STEP,
    YAW_LEFT,
    YAW_RIGHT,
    Phase,
    turn_phases,
)
from springworm_sim.control.seek import DRAW_IN, draw_in, next_press
from springworm_sim.control.state import (
    GaitConfig,
    GaitState,
    SeekState,
    Stage,
    evolve,
    finished,
)
from springworm_sim.interfaces import Command, Observation
from springworm_sim.params import Params

SETTLE_S = 0.05  # s of dwell after the reels arrive, before the next phase switches magnets


def hand_over(state: GaitState, previous: GaitState) -> GaitState:
    """``state`` starting where ``previous`` left the reels and magnets (a program's next
    step)."""
    return evolve(
        state, reels=previous.reels.copy(), head_on=previous.head_on, tail_on=previous.tail_on
    )


def reel_targets(params: Params, phase: Phase, press: float = 0.0) -> NDArray[np.float64]:
    """Reel angles (rad) for a phase's arc, plus ``press`` rad of pitch towards the surface
    (-y0): inverse kinematics from arc to cables to reels."""
    bb, cb = params.backbone, params.cables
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


def _unwrap(previous: float, angle: float) -> float:
    """``angle`` shifted by whole turns to lie within pi of ``previous``."""
    return angle + 2 * math.pi * round((previous - angle) / (2 * math.pi))


def transition(
    config: GaitConfig, state: GaitState, t: float, dt: float, obs: Observation
) -> tuple[GaitState, Command]:
    """The state after time ``t`` (s) and the command for it; ``dt`` is the control period."""
    state = _sense_heading(state, obs)
    if state.stage is Stage.DONE:
        state = _next_phase(config, state, t)
    phase, stage_transition = state.phase, _STAGE_TRANSITIONS.get(state.stage)
    if phase is not None and stage_transition is not None:
        state = stage_transition(config, state, phase, t, dt, obs)
    if finished(config, state) and state.phases and state.phases[-1].anchor != "none":
        state = evolve(state, head_on=True, tail_on=True)  # a finished gait holds on
    return state, Command(state.reels.copy(), state.head_on, state.tail_on)


def _sense_heading(state: GaitState, obs: Observation) -> GaitState:
    """The heading from the tail IMU; the first observation sets the start's axes."""
    start_axes = obs.tail_axes.copy() if state.start_axes is None else state.start_axes
    heading = _unwrap(state.heading, yaw_about(obs.tail_axes, start_axes))
    return evolve(state, start_axes=start_axes, heading=heading)


def _next_phase(config: GaitConfig, state: GaitState, t: float) -> GaitState:
    """After a phase: a turn plans its next cycle at the end of one; then, unless the gait is
    finished, the next phase starts."""
    turn_to = config.turn_to
    if turn_to is not None and (state.index < 0 or state.index >= len(state.phases) - 1):
        state = _plan_turn(config, state, turn_to)
    return state if finished(config, state) else _start(config, state, t)


def _plan_turn(config: GaitConfig, state: GaitState, turn_to: float) -> GaitState:
    """Closed loop on heading: another turning cycle for what is left, until within 2 deg,
    or until a correction under half a turning step gains less than half that: on a wall
    each swing sags by more than such a correction, and the loop went on for six cycles
    short of the target, sinking 20 mm a cycle. A larger shortfall is tried again."""
    left, last = turn_to - state.heading, state.shortfall
    stalled = (
        last is not None
        and abs(last) < TURN_STEP / 2
        and abs(left) > abs(last) - ANGLE_RESOLUTION / 2
    )
    overshot = last is not None and left * last < 0 and abs(left) < TURN_STEP / 2
    if abs(left) < ANGLE_RESOLUTION or stalled or overshot:
        return evolve(state, done_turning=True)
    phases = turn_phases(left, TURN_STEP, config.turn_contraction, config.turn_min_seated)
    return evolve(state, shortfall=left, phases=tuple(phases[:2]), index=-1)


def _start(config: GaitConfig, state: GaitState, t: float) -> GaitState:
    """The next phase (after the last, the one the gait loops from), steered, in ``GRIP``."""
    index = state.index + 1
    if index >= len(state.phases):
        index = config.loop_from
    phase = _steer(config, state.heading, state.phases[index])
    target = state.reels.copy() if phase.keep_arc else reel_targets(config.params, phase)
    return evolve(
        state,
        index=index,
        phase=phase,
        seek=SeekState(),
        target=target,
        stage=Stage.GRIP,
        since=t,
        phases_started=state.phases_started + 1,
    )


def _steer(config: GaitConfig, heading: float, phase: Phase) -> Phase:
    """With ``hold_heading``, the cycle's last phase (the leading claw swinging free on the
    extending spring) bends back towards the start's heading when the tail IMU says it is
    off by the 2-degree resolution or more; the next phase straightens the spring and the
    other claw follows, as in a turn. A head-anchored swing turns the tail the other way."""
    if not (config.hold_heading and phase.cycle_end) or abs(heading) < ANGLE_RESOLUTION:
        return phase
    correction = -heading if phase.anchor == "tail" else heading
    theta = min(abs(correction), TURN_STEP)
    return replace(phase, theta=theta, phi=YAW_LEFT if correction > 0 else YAW_RIGHT)


def _grip(
    config: GaitConfig, state: GaitState, phase: Phase, t: float, dt: float, obs: Observation
) -> GaitState:
    """The holding claw grips first, so the worm is never loose; after the relay delay the
    other claw's magnets switch off."""
    holds_head = phase.anchor in ("head", "both")
    holds_tail = phase.anchor in ("tail", "both")
    if t - state.since >= config.relay:
        return evolve(state, head_on=holds_head, tail_on=holds_tail, stage=Stage.RELEASE, since=t)
    return evolve(state, head_on=state.head_on or holds_head, tail_on=state.tail_on or holds_tail)


def _release(
    config: GaitConfig, state: GaitState, phase: Phase, t: float, dt: float, obs: Observation
) -> GaitState:
    """The released claw's magnets take the relay delay to let go before the backbone moves."""
    return evolve(state, stage=Stage.MOVE) if t - state.since >= config.relay else state


def _move(
    config: GaitConfig, state: GaitState, phase: Phase, t: float, dt: float, obs: Observation
) -> GaitState:
    """The reels run together towards the target, the fastest at the motor's limit."""
    step = state.target - state.reels
    biggest = np.max(np.abs(step))
    limit = config.reel_rate * dt
    if biggest <= limit:
        return evolve(state, reels=state.target.copy(), stage=Stage.SETTLE, since=t)
    return evolve(state, reels=state.reels + step * (limit / biggest))


def _settle(
    config: GaitConfig, state: GaitState, phase: Phase, t: float, dt: float, obs: Observation
) -> GaitState:
    """After the dwell: press again, or draw the free claw in, or the phase is done."""
    if t - state.since < max(SETTLE_S, phase.dwell):
        return state
    pressed = next_press(phase, state, obs)
    if pressed is not None:
        target = reel_targets(config.params, phase, pressed.seek.press)
        return evolve(pressed, target=target, stage=Stage.MOVE)
    drawn = draw_in(phase, state, obs)
    if drawn is not None:
        closer = replace(phase, contraction=phase.contraction + DRAW_IN)
        target = reel_targets(config.params, closer, drawn.seek.press)
        return evolve(drawn, target=target, stage=Stage.MOVE)
    cycles = state.cycles + 1 if phase.cycle_end else state.cycles
    return evolve(state, stage=Stage.DONE, cycles=cycles)


StageTransition = Callable[[GaitConfig, GaitState, Phase, float, float, Observation], GaitState]
_STAGE_TRANSITIONS: dict[Stage, StageTransition] = {
    Stage.GRIP: _grip,
    Stage.RELEASE: _release,
    Stage.MOVE: _move,
    Stage.SETTLE: _settle,
}
