"""The Gymnasium environments batched on MuJoCo Warp (``pip install -e ".[warp]"``):
``gymnasium.make_vec("SpringWorm/Flat-v0", num_envs=N, vectorization_mode="vector_entry_point")``
makes N worlds of the scene stepped together (``sim.worlds.Worlds``), on a GPU where there is one.

Each sub-environment is ``SpringWormGymEnv``: the same action and observation spaces, the same
reward terms (each in ``info`` as ``reward_<term>``, an array over the worlds), the same fall and
time limit. Two things differ, both stated in docs/scale.md: the physics is MJWarp's (float32),
and the forward term measures each step's displacement along the surface's forward (or left)
direction at the step's start, which is ``Surface.advance`` to first order over a 5 ms step
(at most 0.05 mm), computed for every world at once. Episodes reset automatically on the step
after they end (Gymnasium's ``AutoresetMode.NEXT_STEP``): that step returns the new episode's
first observation, a zero reward and neither flag. An autoreset starts from one of the settled
starts of the last ``reset`` (drawn by the environment's generator; its seed in
``info["episode_seed"]``) in no time, where a fresh start would step every world through a
0.5 s settle; ``reset(seed=...)`` settles fresh starts for all.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from springworm_sim.params import ParamError, Params
from springworm_sim.runner.env import REELS, check_episode
from springworm_sim.runner.gym_env import TERMS, GymObservation, observation_space
from springworm_sim.scenes import build_scene
from springworm_sim.sim.metrics import FALL_HEIGHT, FALL_SLIP
from springworm_sim.sim.worlds import NCONMAX, NJMAX, BatchObservation, Worlds

_ALONG = {
    "forward": (False, 1.0),
    "backward": (False, -1.0),
    "left": (True, 1.0),
    "right": (True, -1.0),
}


class SpringWormVectorEnv(VectorEnv[GymObservation, np.ndarray, np.ndarray]):
    """``num_envs`` worlds of a scene on MuJoCo Warp, as one Gymnasium vector environment.

    The arguments are ``SpringWormGymEnv``'s (scene, payload, direction, time_limit, params and
    the reward's weights), with ``device`` (a Warp device, e.g. "cpu" or "cuda:0"; Warp's
    default if None) and MJWarp's per-world buffers ``nconmax`` and ``njmax``."""

    metadata: dict[str, Any] = {"autoreset_mode": AutoresetMode.NEXT_STEP}  # noqa: RUF012

    def __init__(
        self,
        num_envs: int = 1,
        scene: str = "flat",
        payload: float = 0.0,
        direction: str = "forward",
        time_limit: float = 20.0,
        params: Params | None = None,
        forward_reward_weight: float = 100.0,
        ctrl_cost_weight: float = 0.01,
        fall_penalty: float = 10.0,
        device: str | None = None,
        nconmax: int = NCONMAX,
        njmax: int = NJMAX,
        faults: Sequence[str] = (),
        randomize: bool | str = False,
    ) -> None:
        check_episode(direction, time_limit)
        if faults or randomize:
            raise ParamError(
                "faults, randomize: not on the batched Warp worlds yet; SpringWormGymEnv "
                "(gymnasium.make, or make_vec with vectorization_mode='sync') takes them"
            )
        self.params = params or Params()
        self.scene = build_scene(scene, self.params, payload)
        self.worlds = Worlds(self.scene, num_envs, device=device, nconmax=nconmax, njmax=njmax)
        self.num_envs, self.direction = num_envs, direction
        self.weights = {"forward": forward_reward_weight, "ctrl": ctrl_cost_weight}
        self.fall_penalty = fall_penalty
        self._limit = max(1, round(time_limit / self.worlds.period))
        model = self.worlds.model
        self._low, self._high = model.actuator_ctrlrange[self.worlds.plant.reels].T
        self.single_action_space = spaces.Box(-1.0, 1.0, (REELS + 2,), np.float32)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.single_observation_space = observation_space(self._low, self._high)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self._targets = np.zeros((num_envs, REELS))
        self._steps = np.zeros(num_envs, dtype=np.int64)
        self._done = np.zeros(num_envs, bool)
        self._obs: BatchObservation | None = None  # the last step's, once reset
        self._anchor_on = np.ones((num_envs, 2), bool)  # each claw's switch since it last switched
        self._anchor_at = np.zeros((num_envs, 2, 3))  # where each claw was then

    def reset(
        self, *, seed: int | list[int] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[GymObservation, dict[str, Any]]:
        """Every world anew: world i from ``seed + i`` (or ``seed[i]``), else from seeds drawn
        from the environment's generator, each settled as a rollout starts."""
        super().reset(seed=seed if isinstance(seed, int) or seed is None else seed[0])
        if seed is None:
            seeds = self.np_random.integers(2**31, size=self.num_envs)
        elif isinstance(seed, int):
            seeds = seed + np.arange(self.num_envs)
        else:
            seeds = np.asarray(seed, np.int64)
        self._start(np.ones(self.num_envs, bool), seeds)
        zeros = np.zeros(self.num_envs)
        return self._observation(), self._info(dict.fromkeys(TERMS, zeros), zeros, zeros > 0)

    def _start(self, mask: np.ndarray, seeds: np.ndarray) -> None:
        """Every world from its seed's settled start; the starts are kept for autoresets."""
        self.worlds.reset(seeds)
        self.worlds.keep_starts()
        self._begin(mask)

    def _begin(self, mask: np.ndarray) -> None:
        """New episodes in the worlds of ``mask``, whose state the worlds have just set."""
        self._targets[mask], self._steps[mask], self._done[mask] = 0.0, 0, False
        self._obs = self.worlds.observe()
        self._anchor_on[mask] = True
        self._anchor_at[mask] = self._obs.claw_positions[mask]

    def step(
        self, actions: np.ndarray
    ) -> tuple[GymObservation, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """One control period (5 ms) of every world; worlds whose episode ended on the last
        step start a new one instead."""
        a = np.asarray(actions, np.float64)
        if a.shape != self.action_space.shape or not np.all(np.isfinite(a)):
            raise ValueError(
                f"actions: expected ({self.num_envs}, 6) finite numbers in [-1, 1], got shape "
                f"{a.shape}"
            )
        if self._obs is None:
            raise RuntimeError("step: no episode yet (call reset)")
        restart = self._done.copy()
        steps = np.clip(a[:, :REELS], -1.0, 1.0) * ~restart[:, None]
        self._targets = np.clip(self._targets + steps * self.worlds.max_turn, self._low, self._high)
        on = a[:, REELS:] >= 0
        before = self._obs
        self.worlds.step(self._targets, on)
        self._obs = after = self.worlds.observe()
        self._steps += 1
        fell = self._fell(on, after)
        advance = self._advance(before, after)
        terms = {
            "forward": self.weights["forward"] * advance / self.worlds.period,
            "ctrl": -self.weights["ctrl"] * np.sum(steps**2, axis=1),
            "fall": -self.fall_penalty * fell,
        }
        truncated = (self._steps >= self._limit) & ~fell
        self._done = fell | truncated
        if restart.any():  # from one of the last reset's settled starts, drawn
            self.worlds.restart(restart, self.np_random.integers(self.num_envs, size=restart.sum()))
            self._begin(restart)
            for term in (*terms.values(), advance):
                term[restart] = 0.0
            fell[restart], truncated[restart] = False, False
        reward = sum(terms.values(), np.zeros(self.num_envs))
        return self._observation(), reward, fell, truncated, self._info(terms, advance, fell)

    def _advance(self, before: BatchObservation, after: BatchObservation) -> np.ndarray:
        """Each world's body centre's step (m) along the surface's forward (or left) direction
        at its start: ``Surface.advance`` to first order, for every world at once."""
        surface = self.scene.surface
        p0, p1 = before.plates.mean(axis=1), after.plates.mean(axis=1)
        sideways, sign = _ALONG[self.direction]
        axis = surface.left(p0) if sideways else surface.forward_at(p0)
        along: np.ndarray = sign * np.sum((p1 - p0) * np.broadcast_to(axis, p0.shape), axis=-1)
        return along

    def _fell(self, on: np.ndarray, obs: BatchObservation) -> np.ndarray:
        """The metrics' fall for every world: both claws ``FALL_HEIGHT`` off the surface, or a
        claw whose magnets are on sliding ``FALL_SLIP`` along it since they last switched."""
        surface, claws = self.scene.surface, obs.claw_positions  # (n, 2, 3)
        switched = np.any(on != self._anchor_on, axis=1)
        self._anchor_on[switched] = on[switched]
        self._anchor_at[switched] = claws[switched]
        off = np.all(surface.height(claws) > FALL_HEIGHT, axis=1)
        drift = claws - self._anchor_at
        normal = np.broadcast_to(surface.normal(self._anchor_at), drift.shape)
        along = np.linalg.norm(drift - np.sum(drift * normal, -1, keepdims=True) * normal, axis=-1)
        slid = np.any(self._anchor_on & (along > FALL_SLIP), axis=1)
        fell: np.ndarray = off | slid
        return fell

    def _observation(self) -> GymObservation:
        obs = self._obs
        assert obs is not None  # reset and step set it before they observe
        return {
            "claw_positions": obs.claw_positions,
            "cable_lengths": obs.cable_lengths,
            "cable_tension": obs.cable_tension,
            "magnets_in_range": obs.magnets_in_range.astype(np.int8),
            "magnets_seated": obs.magnets_seated.astype(np.int8),
            "reel_angles": obs.reel_angles,
            "reel_targets": self._targets.copy(),
            "tail_axes": np.clip(obs.tail_axes, -1.0, 1.0),
            "time": obs.time[:, None].astype(np.float64),
        }

    def _info(
        self, terms: dict[str, np.ndarray], advance: np.ndarray, fell: np.ndarray
    ) -> dict[str, Any]:
        """The Gym environment's info keys, each an array over the worlds."""
        return {
            **{f"reward_{t}": terms[t] for t in TERMS},
            "advance_m": advance,
            "fell": fell,
            "episode_seed": self.worlds.seeds.copy(),
        }


__all__ = ["SpringWormVectorEnv"]
