"""The gait controller's state: its stages, what stays fixed while a gait runs
(``GaitConfig``) and what changes (``GaitState``, with the free claw's ``SeekState``).

The states are frozen: ``control.machine`` computes each new state from the last, and the
``GaitController`` keeps the latest.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, TypeVar

import numpy as np
from numpy.typing import NDArray

from springworm_sim import names
from springworm_sim.control.phases import TURN_CONTRACTION, TURN_MIN_SEATED, Phase
from springworm_sim.params import Params

RELAY_MARGIN = 0.01  # s waited beyond the relay delay before a switch counts as done


class Stage(enum.Enum):
    """Where a phase is (``control.machine`` says what each does)."""

    GRIP = "grip"
    RELEASE = "release"
    MOVE = "move"
    SETTLE = "settle"
    DONE = "done"


@dataclass(frozen=True)
class GaitConfig:
    """What stays fixed while a gait runs."""

    params: Params
    repeat: bool = True  # cycle through the phases (else run them once, then hold)
    turn_to: float | None = None  # rad of heading change to reach, closing the loop on the IMU
    turn_contraction: float = TURN_CONTRACTION  # m the spring is contracted while it turns
    turn_min_seated: int = TURN_MIN_SEATED  # magnets a turn's landing claw seats
    hold_heading: bool = False  # steer each cycle back to the start's heading (the tail IMU)
    loop_from: int = 0  # a cyclic gait repeats from this phase (those before run once)

    @cached_property
    def relay(self) -> float:
        """s a magnet switch takes, with a margin."""
        return self.params.claws.relay_delay + RELAY_MARGIN

    @cached_property
    def reel_rate(self) -> float:
        """rad/s the fastest reel turns: the motor's limit."""
        return self.params.cables.max_cable_speed / self.params.cables.reel_radius


@dataclass(frozen=True)
class SeekState:
    """The free claw's search for the surface in one phase (settle, then press or draw in)."""

    press: float = 0.0  # rad of pitch towards the surface, to bring the free claw onto it
    best_score: int = -1  # the best score (magnets in range plus seated) the seek has had ...
    best_press: float = 0.0  # ... and at what press
    held: int = 0  # the holding claw's seated magnets before the first press
    over: bool = False  # a press lost magnets and was undone: the seek has ended
    drawn: bool = False  # the draw-in has been done (at most once a phase)


def _rest_reels() -> NDArray[np.float64]:
    """The reels at rest: nothing paid out, cables 1..4."""
    return np.zeros(names.N_CABLES)


@dataclass(frozen=True)
class GaitState:
    """Everything that changes while a gait runs. Arrays are never changed in place."""

    phases: tuple[Phase, ...]  # the phase list (a turn plans each cycle's two as it goes)
    stage: Stage = Stage.DONE
    index: int = -1  # of the phase being run in ``phases``
    phase: Phase | None = None  # the phase being run, as steered (None before the first)
    since: float = 0.0  # s: when the grip, the release or the settle began
    reels: NDArray[np.float64] = field(default_factory=_rest_reels)  # rad commanded, 1..4
    target: NDArray[np.float64] = field(default_factory=_rest_reels)  # rad the move goes to
    head_on: bool = True
    tail_on: bool = True
    seek: SeekState = field(default_factory=SeekState)
    start_axes: NDArray[np.float64] | None = None  # the tail's axes at the start: heading 0
    heading: float = 0.0  # rad turned left since the start (tail IMU), unwrapped
    done_turning: bool = False  # a closed-loop turn has reached its target
    shortfall: float | None = None  # rad of turn still to go when the last turn cycle began
    cycles: int = 0  # gait cycles completed
    phases_started: int = 0


State = TypeVar("State", "GaitState", SeekState)


def evolve(state: State, **changes: Any) -> State:
    """A copy of a frozen state with ``changes``: ``dataclasses.replace`` without re-running
    ``__init__`` (a sixth of the cost; the controller makes a few each 5 ms control period).
    A name that is not a field is refused, as ``replace`` refuses it."""
    unknown = changes.keys() - state.__dataclass_fields__.keys()
    if unknown:
        raise TypeError(f"{type(state).__name__} has no field {', '.join(sorted(unknown))}")
    new = object.__new__(type(state))
    new.__dict__.update(state.__dict__, **changes)
    return new


def finished(config: GaitConfig, state: GaitState) -> bool:
    """A turn has reached its heading, or a finite gait has run its last phase."""
    if config.turn_to is not None:
        return state.done_turning and state.stage is Stage.DONE
    return not config.repeat and state.index >= len(state.phases) - 1 and state.stage is Stage.DONE
