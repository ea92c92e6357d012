"""Batched rollouts on MuJoCo Warp (``sim.worlds.Worlds``): open-loop commands or a vectorised
controller for every world at once, recorded as they go; for sweeps and the speed figures.

A gait controller is a state machine per robot, so the scripted gaits reach the batch as open
loop: ``gait_commands`` records what a gait commands as it drives one world in C MuJoCo, and
``OpenLoop`` plays that to every world. A learner's policy is vectorised already
(``runner.gym_vector``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from springworm_sim.params import Params, SimulationError
from springworm_sim.runner.env import GaitPolicy, SpringWormEnv
from springworm_sim.sim.worlds import BatchObservation, Worlds

# A vectorised controller: every world's observation in, (n, 4) reel targets (rad) and (n, 2)
# head and tail claw switches out.
BatchController = Callable[[BatchObservation], tuple[np.ndarray, np.ndarray]]


def gait_commands(
    scene: str, gait: str, periods: int, params: Params | None = None, seed: int = 0
) -> tuple[np.ndarray, float]:
    """What ``gait`` commands over ``periods`` control periods as it drives the world of
    ``seed`` in C MuJoCo (``SpringWormEnv``, after the settle): the (periods, 6) actions (four
    reel angles, the head and tail switches) and the advance (m) they made there."""
    probe = SpringWormEnv(scene, params)
    env = SpringWormEnv(scene, params, time_limit=periods * probe.period, seed=seed)
    policy = GaitPolicy(env, gait)
    timestep = env.reset()
    actions, advance = [], 0.0
    while not timestep.last():
        actions.append(policy(timestep))
        timestep = env.step(actions[-1])
        advance += float(timestep.reward)
    if env.info["fell"]:
        raise SimulationError(
            f"gait {gait} fell in {scene} (seed {seed}) after {len(actions)} periods"
        )
    return np.array(actions), advance


@dataclass
class OpenLoop:
    """Plays recorded ``commands`` (periods, 6) to every world, one row a control period."""

    commands: np.ndarray
    period: int = 0

    def __call__(self, obs: BatchObservation) -> tuple[np.ndarray, np.ndarray]:
        row = self.commands[min(self.period, len(self.commands) - 1)]
        self.period += 1
        n = len(obs.time)
        return np.broadcast_to(row[:4], (n, 4)), np.broadcast_to(row[4:] >= 0.5, (n, 2))


@dataclass(frozen=True)
class BatchRecord:
    """What a batched rollout recorded (first axes: sample, world; m, s)."""

    time: np.ndarray  # (k, n)
    plates: np.ndarray  # (k, n, 2, 3) the tail and head plates' centres
    claws: np.ndarray  # (k, n, 2, 3) the head and tail claws

    def advance(self, axis: np.ndarray) -> np.ndarray:
        """(n,) each world's body centre's displacement (m) along ``axis`` (3,) from the
        first sample to the last: the flat crawl's distance."""
        centre = self.plates.mean(axis=2)
        along: np.ndarray = (centre[-1] - centre[0]) @ axis
        return along


def rollout_batch(
    worlds: Worlds, controller: BatchController, periods: int, record_every: int = 1
) -> BatchRecord:
    """Every world for ``periods`` control periods under ``controller``, recorded every
    ``record_every`` periods (the start included); raises if a world diverged."""
    samples = [worlds.observe()]
    for k in range(1, periods + 1):
        worlds.step(*controller(samples[-1] if k == 1 else worlds.observe()))
        if k % record_every == 0:
            samples.append(worlds.observe())
    worlds.check()
    return BatchRecord(
        time=np.array([s.time for s in samples]),
        plates=np.array([s.plates for s in samples]),
        claws=np.array([s.claw_positions for s in samples]),
    )


__all__ = ["BatchController", "BatchRecord", "OpenLoop", "gait_commands", "rollout_batch"]
