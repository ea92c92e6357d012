"""The gait state machine on its own: its pure transitions driven by made-up observations,
with no simulation (the magnets' readings and the tail IMU are whatever the test says)."""

import math
from dataclasses import fields, replace
from itertools import pairwise

import numpy as np
import pytest

from springworm_sim.control.controller import GaitController
from springworm_sim.control.machine import SETTLE_S, hand_over, reel_targets, transition
from springworm_sim.control.phases import ANGLE_RESOLUTION, SEAT, SEEK_MAX, Phase, crawl
from springworm_sim.control.seek import DRAW_IN
from springworm_sim.control.state import GaitConfig, GaitState, SeekState, Stage
from springworm_sim.interfaces import Observation

DT = 0.005  # s, the simulation's control period
SWING = Phase("tail", 0.0, 0.2, 0.0)  # the tail holds, the head swings free


def sensed(touching: int = 5, seated: int = 5, held: int = 5) -> Observation:
    """Level and straight ahead; the head (the free claw) with ``touching`` magnets in range
    and ``seated`` of them flat, the tail (the holding claw) with ``held`` seated."""
    return Observation(
        np.eye(3),
        magnets_touching={"head": touching, "tail": 5},
        magnets_seated={"head": seated, "tail": held},
    )


def settling(phase: Phase = SWING, seek: SeekState | None = None) -> GaitState:
    """A phase whose reels have arrived, at t = 0, so its dwell ends at ``SETTLE_S``."""
    return GaitState(
        (phase,), stage=Stage.SETTLE, index=0, phase=phase, seek=seek or SeekState(), since=0.0
    )


def drive(config, state, obs, until, t=0.0, limit=20_000):
    """Control periods from ``t`` until ``until(state)``; the states it went through."""
    states = [state]
    for k in range(limit):
        state, _ = transition(config, state, t + k * DT, DT, obs)
        states.append(state)
        if until(state):
            return states
    raise AssertionError("the machine never got there")


def test_grip_switches_the_anchor_on_before_the_other_claw_off(params):
    """Never loose: the holding claw's magnets go on at once, the free claw's go off only
    after the relay has switched (the relay delay and a margin), and the reels wait for a
    second relay delay, until the free claw has let go."""
    config = GaitConfig(params, repeat=False)
    state = GaitState((Phase("head", 0.02),), head_on=False, tail_on=True)
    state, command = transition(config, state, 0.0, DT, sensed())
    assert state.stage is Stage.GRIP and command.head_on and command.tail_on
    relay = params.claws.relay_delay + 0.01
    states = drive(config, state, sensed(), lambda s: s.stage is not Stage.GRIP, t=DT)
    switched = states[-1]
    assert switched.stage is Stage.RELEASE and switched.head_on and not switched.tail_on
    assert switched.since == pytest.approx(relay, abs=DT)
    assert all(s.head_on and s.tail_on for s in states[:-1])
    moving = drive(config, switched, sensed(), lambda s: s.stage is Stage.MOVE, t=switched.since)
    assert moving[-1].since == switched.since and (len(moving) - 1) * DT > relay
    assert all(np.array_equal(s.reels, np.zeros(4)) for s in moving)


def test_move_runs_the_fastest_reel_at_85_rpm_and_keeps_the_others_in_proportion(params):
    config = GaitConfig(params)
    target = np.array([0.3, -0.1, 0.05, 0.0])
    state = replace(settling(), stage=Stage.MOVE, target=target)
    limit = params.cables.motor_speed_rpm * 2 * math.pi / 60 * DT
    after, command = transition(config, state, 1.0, DT, sensed())
    assert np.max(np.abs(command.reel_angles)) == pytest.approx(limit, rel=1e-9)
    assert np.allclose(command.reel_angles, target * limit / 0.3)
    assert after.stage is Stage.MOVE
    states = drive(config, after, sensed(), lambda s: s.stage is not Stage.MOVE, t=1.0 + DT)
    assert len(states) - 1 == math.ceil(0.3 / limit) - 1  # the first period was above
    assert states[-1].stage is Stage.SETTLE and np.array_equal(states[-1].reels, target)


@pytest.mark.parametrize(("seated", "presses"), [(2, True), (3, False)])
def test_settle_presses_the_free_claw_on_when_too_few_magnets_are_seated(params, seated, presses):
    """After the dwell a free claw with all five magnets in range but fewer than three seated
    (tilted on a curve, nose-in on a wall) is pressed on: the backbone pitches 2 degrees
    towards the surface, with the claw's magnets switched on to pull it flat."""
    config = GaitConfig(params)
    state = replace(settling(), head_on=False)
    waiting, _ = transition(config, state, SETTLE_S - DT, DT, sensed(seated=seated))
    assert waiting.stage is Stage.SETTLE  # still dwelling
    after, command = transition(config, state, SETTLE_S, DT, sensed(seated=seated))
    if presses:
        assert after.stage is Stage.MOVE and after.seek.press == ANGLE_RESOLUTION
        assert np.array_equal(after.target, reel_targets(params, SWING, ANGLE_RESOLUTION))
        assert command.head_on and command.tail_on
    else:
        assert after.stage is Stage.DONE and after.seek.press == 0.0 and not command.head_on


@pytest.mark.parametrize(
    ("touching", "seated", "held"),
    [(2, 0, 5), (5, 1, 3)],  # the free claw pivots off its magnets; the tail is levered off
)
def test_a_press_that_loses_magnets_is_undone_and_the_seek_ends(params, touching, seated, held):
    config = GaitConfig(params)
    first, _ = transition(config, settling(), SETTLE_S, DT, sensed(touching=3, seated=1))
    assert first.seek.press == ANGLE_RESOLUTION  # pressed once: 3 in range, 1 seated
    again = replace(first, stage=Stage.SETTLE, since=0.0)
    worse = sensed(touching=touching, seated=seated, held=held)
    undone, _ = transition(config, again, SETTLE_S, DT, worse)
    assert undone.stage is Stage.MOVE and undone.seek.over and undone.seek.press == 0.0
    assert np.array_equal(undone.target, reel_targets(params, SWING, 0.0))
    back = replace(undone, stage=Stage.SETTLE, since=0.0)
    done, _ = transition(config, back, SETTLE_S, DT, sensed(touching=3, seated=1))
    assert done.stage is Stage.DONE  # no more presses, and no draw-in without a press


def test_the_holding_claw_is_compared_with_what_it_seated_before_the_first_press(params):
    """Four tail magnets seated before the first press, five after it, four again after the
    second: no loss against the start, so the seek goes on (a press is undone only when the
    holding claw seats fewer than it did before the seek began)."""
    config = GaitConfig(params)
    state = settling()
    for press, held in enumerate((4, 5, 4), start=1):
        state, _ = transition(config, state, SETTLE_S, DT, sensed(touching=3, seated=1, held=held))
        assert state.stage is Stage.MOVE and not state.seek.over
        assert state.seek.press == pytest.approx(press * ANGLE_RESOLUTION)
        state = replace(state, stage=Stage.SETTLE, since=0.0)
    state, _ = transition(config, state, SETTLE_S, DT, sensed(touching=3, seated=1, held=3))
    assert state.seek.over and state.seek.press == 0.0  # three is fewer than four: undone


def test_the_draw_in_comes_once_after_the_seek_runs_out(params):
    """A free claw that stays nose-in on two magnets: the seek presses to its limit, 2 degrees
    at a time, then the cables draw the claw 3 mm in with both claws on, once; then the
    phase ends."""
    config = GaitConfig(params, repeat=False)
    state = replace(GaitState((SWING,)), head_on=False)
    states = drive(config, state, sensed(seated=2), lambda s: s.stage is Stage.DONE)
    presses = sorted({s.seek.press for s in states if s.phase is not None})
    assert presses[-1] == pytest.approx(SEEK_MAX) and len(presses) == 11  # 0 to 20 degrees
    drawn = [s for s in states if s.seek.drawn]
    first = drawn[0]
    assert first.stage is Stage.MOVE and first.head_on and first.tail_on
    closer = replace(SWING, contraction=SWING.contraction + DRAW_IN)
    assert np.array_equal(first.target, reel_targets(params, closer, first.seek.press))
    retargets = {s.target.tobytes() for s in states}
    assert len(retargets) == 1 + 11 + 1  # rest, the phase and each press, one draw-in


def test_a_crawl_counts_a_cycle_when_its_last_phase_is_done(params):
    """The seat runs once; the crawl loops over its two phases, a cycle each loop."""
    config = GaitConfig(params, loop_from=1)
    state = GaitState((SEAT, *crawl(0.034)))
    states = drive(config, state, sensed(), lambda s: s.phases_started == 6)
    started = [s.index for a, s in pairwise(states) if s.phases_started > a.phases_started]
    assert started == [0, 1, 2, 1, 2, 1]
    assert states[-1].cycles == 2
    ends = [s for a, s in pairwise(states) if s.cycles > a.cycles]
    assert all(s.phase.cycle_end and s.stage is Stage.DONE for s in ends)


def test_the_controller_logs_what_the_machine_does(params):
    controller = GaitController(params, [SEAT, *crawl(0.034)], loop_from=1, name="forward")
    k = 0
    while controller.cycles < 3:
        controller(k * DT, DT, sensed())
        k += 1
    assert [index for _, index, _, _ in controller.phase_log] == [0, 1, 2, 1, 2, 1, 2]
    assert [anchor for _, _, anchor, _ in controller.phase_log[1:3]] == ["head", "tail"]
    assert len(controller.cycle_log) == 3 and controller.cycle_log[-1] == (k - 1) * DT


@pytest.mark.parametrize(("anchor", "held"), [("tail", True), ("none", False)])
def test_a_finished_gait_holds_on_with_both_claws_unless_it_let_go(params, anchor, held):
    """The automatic gaits end holding with both claws; a stream whose last step switched
    every magnet off keeps them off."""
    config = GaitConfig(params, repeat=False)
    state = GaitState((Phase(anchor, 0.0, keep_arc=True),))
    states = drive(config, state, sensed(), lambda s: s.stage is Stage.DONE)
    last, command = transition(config, states[-1], 1.0, DT, sensed())
    assert last.stage is Stage.DONE  # nothing more to start
    assert command.head_on == held and command.tail_on == held


def test_a_turn_plans_each_cycle_from_the_heading_the_imu_reads(params):
    """Closed loop: 30 degrees to go is two 15-degree swings; with 21 degrees turned after a
    cycle the next plans one swing of the 9 left; within 2 degrees the turn ends."""
    config = GaitConfig(params, repeat=False, turn_to=math.radians(30.0))
    planned, _ = transition(config, GaitState(()), 0.0, DT, sensed())
    assert math.degrees(planned.phases[0].theta) == pytest.approx(15.0)
    assert [p.anchor for p in planned.phases] == ["tail", "head"]
    assert planned.index == 0 and planned.phase is planned.phases[0]  # the swing first
    turned = replace(planned, stage=Stage.DONE, index=1, heading=math.radians(21.0))
    replanned, _ = transition(config, turned, 1.0, DT, _yawed(21.0))
    assert math.degrees(replanned.phases[0].theta) == pytest.approx(9.0)
    assert replanned.index == 0 and replanned.stage is Stage.GRIP
    near = replace(replanned, stage=Stage.DONE, index=1)
    ended, command = transition(config, near, 2.0, DT, _yawed(29.0))
    assert ended.done_turning and ended.stage is Stage.DONE
    assert command.head_on and command.tail_on


def test_a_transition_changes_nothing_it_is_given(params):
    """The same state and observation give the same next state and command, and leave the
    state passed in as it was."""
    config = GaitConfig(params)
    state = replace(settling(), stage=Stage.MOVE, target=np.full(4, 0.2))
    reels = state.reels.copy()
    one, a = transition(config, state, 1.0, DT, sensed())
    two, b = transition(config, state, 1.0, DT, sensed())
    assert np.array_equal(state.reels, reels) and state.stage is Stage.MOVE
    assert np.array_equal(a.reel_angles, b.reel_angles) and (a.head_on, a.tail_on) == (
        b.head_on,
        b.tail_on,
    )
    for f in fields(GaitState):
        x, y = getattr(one, f.name), getattr(two, f.name)
        assert np.array_equal(x, y) if isinstance(x, np.ndarray) else x == y, f.name


def test_a_program_step_starts_where_the_last_left_the_reels_and_magnets(params):
    previous = replace(GaitState(()), reels=np.full(4, 0.1), head_on=False)
    state = hand_over(GaitState((SWING,)), previous)
    assert np.array_equal(state.reels, previous.reels) and state.reels is not previous.reels
    assert (state.head_on, state.tail_on) == (False, True) and state.phases == (SWING,)


def _yawed(angle_deg: float) -> Observation:
    """The tail IMU turned by ``angle_deg`` to the left about the start's up (y0)."""
    a = math.radians(angle_deg)
    axes = np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])
    return Observation(axes)
