"""The gait controllers a rollout drives (the ``Controller`` protocol): a gait's state machine,
and a program of gaits run one after the other.

Each keeps the latest state and the logs; the decisions are ``control.machine``'s."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from springworm_sim.control.machine import hand_over, reel_targets, transition
from springworm_sim.control.phases import TURN_CONTRACTION, TURN_MIN_SEATED, Phase
from springworm_sim.control.state import GaitConfig, GaitState, finished
from springworm_sim.interfaces import Command, Observation
from springworm_sim.params import Params


class GaitController:
    """Runs a cyclic list of phases (or a finite one, then holds with both claws); with
    ``turn_to`` (rad), turning cycles until the tail IMU says the heading is reached. The other
    arguments are ``GaitConfig``'s; ``direction`` is the direction of travel the metrics
    measure."""

    def __init__(
        self,
        params: Params,
        phases: Sequence[Phase],
        repeat: bool = True,
        name: str = "",
        turn_to: float | None = None,
        turn_contraction: float = TURN_CONTRACTION,
        turn_min_seated: int = TURN_MIN_SEATED,
        direction: str = "forward",
        hold_heading: bool = False,
        loop_from: int = 0,
    ) -> None:
        self.config = GaitConfig(
            params, repeat, turn_to, turn_contraction, turn_min_seated, hold_heading, loop_from
        )
        self.state = GaitState(tuple(phases))
        self.name = name
        self.direction = direction
        self.phase_log: list[tuple[float, int, str, str]] = []  # (t, index, anchor, gait)
        self.cycle_log: list[float] = []  # when each cycle completed (s)

    @property
    def phases(self) -> tuple[Phase, ...]:
        """The phase list (a turn's is the cycle it plans)."""
        return self.state.phases

    @property
    def current_phase(self) -> Phase | None:
        """The phase being run, as steered (None before the first)."""
        return self.state.phase

    @property
    def cycles(self) -> int:
        return self.state.cycles

    @property
    def finished(self) -> bool:
        return finished(self.config, self.state)

    def reel_targets(self, phase: Phase, press: float = 0.0) -> NDArray[np.float64]:
        """Reel angles (rad) for a phase's arc, plus ``press`` rad of pitch towards the
        surface."""
        return reel_targets(self.config.params, phase, press)

    def continue_from(self, other: GaitController) -> None:
        """Start where another controller left the reels and magnets (a program's next step)."""
        self.state = hand_over(self.state, other.state)

    def __call__(self, t: float, dt: float, obs: Observation) -> Command:
        """The command for time ``t``; ``dt`` is the control period."""
        before = self.state
        self.state, command = transition(self.config, before, t, dt, obs)
        phase = self.state.phase
        if phase is not None and self.state.phases_started > before.phases_started:
            self.phase_log.append((t, self.state.index, phase.anchor, self.name))
        if self.state.cycles > before.cycles:
            self.cycle_log.append(t)
        return command


@dataclass
class Program:
    """Controllers run one after the other: the remote-control stream, and composite gaits."""

    steps: list[GaitController]
    name: str = "program"
    direction: str = "forward"
    current: int = field(default=0, init=False)  # the step running
    phase_log: list[tuple[float, int, str, str]] = field(default_factory=list, init=False)

    @property
    def cycles(self) -> int:
        return sum(step.cycles for step in self.steps)

    @property
    def cycle_log(self) -> list[float]:
        return sorted(t for step in self.steps for t in step.cycle_log)

    @property
    def finished(self) -> bool:
        return self.current >= len(self.steps) - 1 and self.steps[-1].finished

    def __call__(self, t: float, dt: float, obs: Observation) -> Command:
        """The running step's command; a finished step hands the reels and magnets on."""
        step = self.steps[self.current]
        if step.finished and self.current < len(self.steps) - 1:
            self.current += 1
            self.steps[self.current].continue_from(step)
            step = self.steps[self.current]
        logged = len(step.phase_log)
        command = step(t, dt, obs)
        self.phase_log += step.phase_log[logged:]
        return command
