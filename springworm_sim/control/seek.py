"""The free claw's seek: after a phase's move, bring the claw that will hold next onto the
surface before the other lets go.

Pure functions of the phase, the state and what the magnets sense: each returns the state
that goes on (a press, a draw-in), or None when there is nothing more to do.
"""

from __future__ import annotations

from springworm_sim.control.phases import ANGLE_RESOLUTION, SEEK_MIN_MAGNETS, Phase
from springworm_sim.control.state import GaitState, SeekState, evolve
from springworm_sim.interfaces import Observation

DRAW_IN = 0.003  # m the cables draw a claw that the seek could not seat towards the other
OTHER_CLAW = {"head": "tail", "tail": "head"}  # the free claw when one claw anchors


def _free_claws(phase: Phase) -> tuple[str, ...]:
    """The claws the phase's seek brings onto the surface: both when it seats them, else the
    one that does not hold (none when both or neither hold)."""
    if phase.seat:
        return ("head", "tail")
    other = OTHER_CLAW.get(phase.anchor)
    return (other,) if other else ()


def next_press(phase: Phase, state: GaitState, obs: Observation) -> GaitState | None:
    """The state that presses again, or None when the seek is over: pitch towards the surface,
    2 degrees at a time, until the free claw has three magnets in range; then, with its
    magnets on as well, until three are seated. A press that loses magnets (the claw pivots
    off them, or the bend levers the holding claw off) is undone, back to the best press, and
    the seek ends; landing over an edge, a claw loses magnets on the way down and keeps going."""
    free, seek = _free_claws(phase), state.seek
    if not free or seek.over:
        return None
    in_range = min(obs.magnets_touching[c] for c in free)
    seated = min(obs.magnets_seated[c] for c in free)
    score = in_range + seated
    held = obs.magnets_seated.get(phase.anchor, 0)
    held_before = seek.held if seek.best_score >= 0 else held  # the first press records it
    if _press_lost_magnets(phase, seek, score, held, held_before):
        return evolve(state, seek=evolve(seek, press=seek.best_press, over=True, held=held_before))
    if seated >= phase.min_seated or seek.press >= phase.seek:
        return None
    # Close enough: its magnets on pull it flat as well.
    close = in_range >= SEEK_MIN_MAGNETS and not phase.land_flat
    best = score > seek.best_score
    return evolve(
        state,
        head_on=state.head_on or (close and "head" in free),
        tail_on=state.tail_on or (close and "tail" in free),
        seek=evolve(
            seek,
            press=seek.press + ANGLE_RESOLUTION,
            best_score=score if best else seek.best_score,
            best_press=seek.press if best else seek.best_press,
            held=held_before,
        ),
    )


def _press_lost_magnets(
    phase: Phase, seek: SeekState, score: int, held: int, held_before: int
) -> bool:
    """The last press lost magnets: the free claw's score fell below the best, or the holding
    claw seats fewer than it did before the first press (not when landing over an edge)."""
    return (
        not phase.land_flat
        and seek.press > seek.best_press
        and (score < seek.best_score or held < held_before)
    )


def draw_in(phase: Phase, state: GaitState, obs: Observation) -> GaitState | None:
    """The state that draws the free claw in, once, or None: when the seek could not seat it
    (a payload's moment bends the spring off a wall and the claw lands nose-in on its leading
    magnets), both claws on, the cables pull it ``DRAW_IN`` towards the holding claw; the
    pull, above the steel, levers its trailing magnets down before the other claw lets go."""
    other = OTHER_CLAW.get(phase.anchor)
    if (
        other is None
        or phase.land_flat
        or state.seek.drawn
        or state.seek.press <= 0
        or obs.magnets_seated[other] >= SEEK_MIN_MAGNETS
    ):
        return None
    return evolve(state, head_on=True, tail_on=True, seek=evolve(state.seek, drawn=True))
