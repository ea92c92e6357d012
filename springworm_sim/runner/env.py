"""The worm in a scene as a ``dm_env`` environment, for gait search and learning.

An action is what the robot's hardware takes: four reel angles (rad paid out from rest, cables
1-4, held to the motors' 85 rpm) and the two claws' magnet switches (on at 0.5 and above). An
observation is what the robot senses, as the gaits see it: its clock, its tail IMU's
orientation, how many magnets of each claw sense steel and how many are seated, its reel
encoders and cable tensions. The reward is the body's advance (m) along the chosen direction on
the surface in the step; an episode ends when the worm falls (discount 0), as the metrics
define a fall (both claws 30 mm off the surface, or a claw whose magnets are on sliding 30 mm
since they last switched), or at its time limit. The environment steps, senses and records
through the same ``Simulation`` as ``rollout``: a gait driven through it (``GaitPolicy``) gives
the rollout's trajectory bit for bit, and ``trajectory()`` feeds the metrics and the video as a
rollout's does.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path
from typing import TypedDict

import dm_env
import numpy as np
from dm_env import specs

from springworm_sim import names
from springworm_sim.control.gaits import build_gait
from springworm_sim.faults import Fault, parse_fault
from springworm_sim.interfaces import Command, Controller, Observation
from springworm_sim.params import ParamError, Params
from springworm_sim.runner.randomize import Ranges, ranges_from
from springworm_sim.scenes import build_scene
from springworm_sim.sim.metrics import FALL_SLIP, both_off, drift_along, holding
from springworm_sim.sim.simulation import Simulation, Trajectory

DIRECTIONS = ("forward", "backward", "left", "right")


class EnvObservation(TypedDict):
    """One time step's observation (``SpringWormEnv.observation_spec`` gives shapes, bounds)."""

    time: np.float64  # s, the simulation's clock, the settle included
    tail_axes: np.ndarray  # (3, 3) the tail IMU: columns x0, y0, z0 of the tail plate
    magnets_touching: np.ndarray  # (2,) head, tail: magnets sensing steel within range
    magnets_seated: np.ndarray  # (2,) head, tail: magnets flat on the steel
    reel_angles: np.ndarray  # (4,) rad, the reels' encoders
    cable_tension: np.ndarray  # (4,) N


REELS = names.N_CABLES  # action[:4]: reel angles; action[4], action[5]: head, tail magnets


def check_episode(direction: str, time_limit: float) -> None:
    """An episode's direction and time limit, as every environment takes them."""
    if direction not in DIRECTIONS:
        raise ParamError(f"direction: {direction!r} is not one of {', '.join(DIRECTIONS)}")
    if not time_limit > 0:
        raise ParamError(f"time_limit: must be > 0 s, got {time_limit}")


class SpringWormEnv(dm_env.Environment):
    """A scene (``NAME[:key=value,...]`` as on the command line) with the worm in it.

    Every episode settles for 0.5 s with both claws on, as rollouts do, from a start perturbed
    as a rollout's seed perturbs it: the first episode's seed is ``seed``, so that it is the
    rollout with that seed; later episodes draw theirs from ``(seed, episode)``, so that
    environments with different seeds do not replay each other's starts. ``time_limit`` counts
    from the end of the settle, in whole 5 ms control steps; the ``time`` observation is the
    simulation's clock, the settle included.

    ``faults`` (specs as ``--fault`` takes them, or ``faults.Fault``) are in every episode;
    with ``randomize`` (True for the default ranges, a ranges file, or ``Ranges``) each episode
    also draws its friction, magnet pull, cable slack, masses and IMU noise from the episode's
    seed (``runner.randomize``); ``episode_faults`` says what it drew.
    """

    def __init__(
        self,
        scene: str = "flat",
        params: Params | None = None,
        payload: float = 0.0,
        direction: str = "forward",
        time_limit: float = 60.0,
        seed: int = 0,
        faults: Sequence[str | Fault] = (),
        randomize: bool | str | Path | Ranges = False,
    ) -> None:
        check_episode(direction, time_limit)
        _check_seed(seed)
        self.faults = tuple(parse_fault(f) if isinstance(f, str) else f for f in faults)
        self.ranges = ranges_from(randomize)
        self.episode_faults: tuple[Fault, ...] = self.faults
        self.params = params or Params()
        self.scene = build_scene(scene, self.params, payload)
        self.model = self.scene.spec.compile()
        self.direction, self.time_limit, self.seed = direction, time_limit, seed
        cables = self.params.cables
        self._radius = cables.reel_radius
        self._episodes = 0
        self._sim: Simulation | None = None
        self._last: dm_env.TimeStep | None = None
        probe = Simulation(self.scene, model=self.model)
        low, high = self.model.actuator_ctrlrange[probe.plant.reels].T
        self._action_spec = specs.BoundedArray(
            (REELS + 2,), np.float64, np.r_[low, 0.0, 0.0], np.r_[high, 1.0, 1.0], "action"
        )
        self.period = probe.control_every * self.model.opt.timestep  # s, the control loop's
        self._limit = max(1, round(time_limit / self.period))  # control steps an episode
        # The most a reel may turn in a control period, with a hair of slack so that a gait
        # that already keeps to 85 rpm passes unchanged, bit for bit.
        self._max_turn = cables.max_cable_speed / self._radius * self.period * (1 + 1e-9)
        self.episode_seed = seed  # the current episode's start perturbation (rollout's seed)
        # The last step's reward terms and fall, overwritten by every step and reset.
        self.info: dict[str, float | bool] = {}

    def reset(self, seed: int | None = None) -> dm_env.TimeStep:
        """A new episode: the perturbed start, settled with both claws on. With ``seed``, the
        episode starts as the rollout with that seed and the episodes after it draw theirs from
        ``(seed, episode)``, as from the constructor's seed."""
        if seed is not None:
            _check_seed(seed)
            self.seed, self._episodes = seed, 0
        self._start = time.perf_counter()
        k = self._episodes
        self.episode_seed = (
            self.seed
            if k == 0
            else int(np.random.SeedSequence([self.seed, k]).generate_state(1)[0])
        )
        drawn: tuple[Fault, ...] = ()
        if self.ranges is not None:
            drawn = self.ranges.draw(np.random.default_rng([self.episode_seed, 11]))
        self.episode_faults = self.faults + drawn
        self._sim = sim = Simulation(
            self.scene,
            self.episode_seed,
            model=self.model,
            label=f"{self.scene.name} environment",
            faults=self.episode_faults,
        )
        self._episodes += 1
        sim.settle()
        sim.sense()
        self._reels = np.zeros(REELS)
        self._centre = self._body_centre()
        self._steps = 0
        self._phases: list[tuple[float, int, str, str]] = []
        self._anchor: tuple[str, dict[str, np.ndarray]] | None = None
        self.info = {"advance_m": 0.0, "fell": False}
        self._last = dm_env.restart(self._observation())
        return self._last

    def step(self, action: np.ndarray) -> dm_env.TimeStep:
        """Command the reels and magnets for one control period (5 ms), then sense."""
        if self._sim is None or self._last is None or self._last.last():
            return self.reset()
        sim, spec = self._sim, self._action_spec
        action = np.asarray(action, np.float64)
        if action.shape != spec.shape or not np.all(np.isfinite(action)):
            raise ValueError(
                f"action: expected {spec.shape[0]} finite numbers (4 reel angles, "
                f"head and tail magnets), got {action!r}"
            )
        action = np.clip(action, spec.minimum, spec.maximum)
        self._reels = np.clip(
            action[:REELS], self._reels - self._max_turn, self._reels + self._max_turn
        )
        head_on, tail_on = bool(action[REELS] >= 0.5), bool(action[REELS + 1] >= 0.5)
        self._log_phase(head_on, tail_on)
        sim.apply(self._reels, head_on, tail_on)
        sim.advance(sim.control_every)
        sim.sense()
        self._steps += 1
        centre = self._body_centre()
        advance = self.scene.surface.advance(self._centre, centre, self.direction)
        self._centre = centre
        fell = self._fell()
        self.info = {"advance_m": advance, "fell": fell}
        obs = self._observation()
        if fell or self._steps >= self._limit:
            sim.record()  # the final state, which comes after the last sample
        if fell:
            self._last = dm_env.termination(advance, obs)
        elif self._steps >= self._limit:
            self._last = dm_env.truncation(advance, obs)
        else:
            self._last = dm_env.transition(advance, obs)
        return self._last

    def trajectory(self, controller: Controller | None = None) -> Trajectory:
        """The episode so far, recorded as a rollout records it (for ``metrics`` and video):
        its phases are the magnets' on/off spans, or ``controller``'s phases and cycles."""
        if self._sim is None:
            raise RuntimeError("trajectory: no episode yet (call reset)")
        return self._sim.trajectory(time.perf_counter() - self._start, controller, self._phases)

    def _log_phase(self, head_on: bool, tail_on: bool) -> None:
        """A new phase whenever the magnets switch: which claws hold, and where they were."""
        anchor = {
            (True, True): "both",
            (True, False): "head",
            (False, True): "tail",
            (False, False): "none",
        }[head_on, tail_on]
        sim = self.simulation
        if self._anchor is None or self._anchor[0] != anchor:
            self._phases.append((sim.data.time, len(self._phases), anchor, "policy"))
            self._anchor = (anchor, sim.plant.claw_positions(sim.data))

    def _fell(self) -> bool:
        """The metrics' fall, step by step: both claws off the surface, or a claw whose
        magnets are on sliding ``FALL_SLIP`` along it since the magnets last switched."""
        if self._anchor is None:
            raise RuntimeError("fell: no phase yet (step logs one before it asks)")
        sim = self.simulation
        surface, claws = self.scene.surface, sim.plant.claw_positions(sim.data)
        anchor, start = self._anchor
        return bool(both_off(surface, claws.values())) or any(
            drift_along(surface, start[c], claws[c]) > FALL_SLIP for c in holding(anchor, claws)
        )

    @property
    def simulation(self) -> Simulation:
        """The episode's model, data and plant, for rewards or observations of one's own."""
        if self._sim is None:
            raise RuntimeError("simulation: no episode yet (call reset)")
        return self._sim

    def _body_centre(self) -> np.ndarray:
        """Midpoint of the tail and head plates, where the metrics measure the advance."""
        sim = self.simulation
        sites = sim.plant.sites
        centre: np.ndarray = (sim.data.site_xpos[sites[0]] + sim.data.site_xpos[sites[1]]) / 2
        return centre

    def _observation(self) -> EnvObservation:
        sim = self.simulation
        obs, reels = sim.obs, sim.plant.reels
        return {
            "time": np.float64(sim.data.time),
            "tail_axes": obs.tail_axes,
            "magnets_touching": np.array([obs.magnets_touching[c] for c in names.CLAWS]),
            "magnets_seated": np.array([obs.magnets_seated[c] for c in names.CLAWS]),
            "reel_angles": sim.data.actuator_length[reels].copy(),
            "cable_tension": -sim.data.actuator_force[reels] / self._radius,
        }

    def action_spec(self) -> specs.BoundedArray:
        return self._action_spec

    def observation_spec(self) -> dict[str, specs.Array]:
        return {
            "time": specs.Array((), np.float64, "time"),
            "tail_axes": specs.Array((3, 3), np.float64, "tail_axes"),
            "magnets_touching": specs.BoundedArray(
                (2,), np.int64, 0, names.MAGNETS_PER_CLAW, "magnets_touching"
            ),
            "magnets_seated": specs.BoundedArray(
                (2,), np.int64, 0, names.MAGNETS_PER_CLAW, "magnets_seated"
            ),
            "reel_angles": specs.Array((REELS,), np.float64, "reel_angles"),
            "cable_tension": specs.Array((REELS,), np.float64, "cable_tension"),
        }


def _check_seed(seed: int) -> None:
    """A seed is a whole number >= 0 (it picks the start's perturbation)."""
    if not (isinstance(seed, int | np.integer) and seed >= 0):
        raise ParamError(f"seed: must be an integer >= 0, got {seed!r}")


def gait_observation(observation: EnvObservation) -> Observation:
    """The environment's observation as the gait controllers take it."""
    touching, seated = observation["magnets_touching"], observation["magnets_seated"]
    return Observation(
        observation["tail_axes"],
        {c: int(touching[k]) for k, c in enumerate(names.CLAWS)},
        magnets_seated={c: int(seated[k]) for k, c in enumerate(names.CLAWS)},
    )


def action(command: Command) -> np.ndarray:
    """A controller's command as the environment's action."""
    return np.array([*command.reel_angles, float(command.head_on), float(command.tail_on)])


class GaitPolicy:
    """A gait (``NAME[:key=value,...]``, as ``--gait``) as a policy for ``env``: a time step in,
    an action out, with a fresh controller each episode. A start for search or learning, and
    the check that the environment is the rollout's plant. (The mission's pilot steers by an
    outside camera's view, which the environment does not observe.)"""

    def __init__(self, env: SpringWormEnv, gait: str) -> None:
        self.gait, self.params, self.period = gait, env.params, env.period
        self.controller: Controller = build_gait(gait, self.params)  # the episode's

    def __call__(self, timestep: dm_env.TimeStep) -> np.ndarray:
        if timestep.first():
            self.controller = build_gait(self.gait, self.params)
        obs = timestep.observation
        return action(self.controller(float(obs["time"]), self.period, gait_observation(obs)))


__all__ = ["GaitPolicy", "SpringWormEnv", "action", "check_episode", "gait_observation"]
