"""The worm as Gymnasium environments (``SpringWorm/Flat-v0`` and the others that
``springworm_sim`` registers on import), over the dm_env environment's plant
(``runner.env.SpringWormEnv``): one stepping loop for rollouts, dm_env and Gymnasium.
``GymGaitPolicy`` drives one with a scripted gait, a learner's baseline."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from springworm_sim import names
from springworm_sim.control.gaits import build_gait
from springworm_sim.faults import Fault
from springworm_sim.interfaces import Controller, Observation
from springworm_sim.params import ParamError, Params
from springworm_sim.runner.env import REELS, SpringWormEnv
from springworm_sim.runner.randomize import Ranges
from springworm_sim.sim.render import Image, render_frame
from springworm_sim.sim.simulation import SEATED_GAP, SENSE_RANGE

GymObservation = dict[str, Any]  # key -> array, as the Dict space says
TERMS = ("forward", "ctrl", "fall")  # the reward's terms, each in info as reward_<term>


class SpringWormGymEnv(gym.Env[GymObservation, np.ndarray]):
    """The worm in a scene, for learners written against Gymnasium.

    ## Description
    SpringWorm is a cable-driven spring worm: a backbone bent by four cables wound on reels in
    its tail, with a claw of five switchable magnets at each end. It moves inchworm-fashion on
    steel: one claw holds, the cables reshape the body, the other claw takes hold. The task is
    to advance along ``direction`` on the scene's surface (the floor, or up the wall, pipe or
    sphere) without falling. Every step is one 5 ms control period of ``SpringWormEnv``, the
    rollouts' own loop.

    ## Action Space
    ``Box(-1, 1, (6,), float32)``:

    | Num | Action                                        | Min | Max | Element          | Unit |
    |-----|-----------------------------------------------|-----|-----|------------------|------|
    | 0-3 | step of reel 1-4's target, a fraction of the  | -1  | 1   | reel1-reel4     | 1    |
    |     | most it turns in 5 ms at 85 rpm (0.0445 rad); |     |     | (position servo) |      |
    |     | + pays cable out; the target stays in travel  |     |     |                  |      |
    | 4   | head claw's magnets: on at >= 0, off below    | -1  | 1   | head_magnet*     | 1    |
    |     |                                               |     |     | 0-4 (adhesion)   |      |
    | 5   | tail claw's magnets: on at >= 0, off below    | -1  | 1   | tail_magnet*     | 1    |
    |     |                                               |     |     | 0-4 (adhesion)   |      |

    Steps, not angles: a uniformly random action then wanders the reels instead of winding the
    cables in at once (their travel is lopsided, -55 to 29 rad).

    ## Observation Space
    A ``Dict``, because its parts differ in unit and shape and a policy may want some only
    (``gymnasium.wrappers.FlattenObservation`` makes the flat vector, in the keys' sorted order):

    | Key              | Shape  | Range     | Meaning                                     | Unit |
    |------------------|--------|-----------|---------------------------------------------|------|
    | claw_positions   | (2, 3) | -inf, inf | head, tail claw: its magnets' mean (world)  | m    |
    | cable_lengths    | (4,)   | 0, inf    | cables 1-4, tail to reel (their tendons)    | m    |
    | cable_tension    | (4,)   | -inf, inf | cables 1-4, as a gauge on the line reads it | N    |
    | magnets_in_range | (2, 5) | 0, 1      | head, tail magnets 0-4 whose Hall sensor    | 1    |
    |                  |        |           | senses steel within 2 mm                    |      |
    | magnets_seated   | (2, 5) | 0, 1      | the same magnets flat on the steel (0.1 mm) | 1    |
    | reel_angles      | (4,)   | -inf, inf | reels 1-4's encoders, paid out from rest    | rad  |
    | reel_targets     | (4,)   | travel    | reels 1-4's commanded angles (the actions'  | rad  |
    |                  |        |           | steps summed, held to the reels' travel)    |      |
    | tail_axes        | (3, 3) | -1, 1     | the tail IMU: columns x0, y0, z0 of the     | 1    |
    |                  |        |           | tail plate in the world                     |      |
    | time             | (1,)   | 0, inf    | the simulation's clock, the settle included | s    |

    The magnets are per magnet, not per claw: a claw perched on an edge has some in range and
    others not. ``claw_positions`` is what an outside camera sees; the scripted gaits never use it.

    ## Rewards
    The reward is the sum of three terms, each in ``info`` as ``reward_<term>``:
    - ``reward_forward``: ``forward_reward_weight`` times the speed (m/s) of the body's centre
      along ``direction`` on the surface over the step (the article's 8.9 mm/s gives 0.89);
    - ``reward_ctrl``: minus ``ctrl_cost_weight`` times the sum of the reel steps squared;
    - ``reward_fall``: minus ``fall_penalty`` on the step that falls, else 0.

    ## Starting State
    The scene's start pose, perturbed as a rollout's seed perturbs it (+-0.5 mm, +-0.5 deg; seed
    0 not at all), then 0.5 s settled with both claws on and the reels at rest. ``reset(seed=s)``
    starts as ``rollout`` with seed ``s`` does; a reset without a seed draws the start's seed from
    the environment's generator (``info["episode_seed"]``), so a seeded sequence of episodes
    replays exactly. With ``randomize``, each episode also draws its friction, magnet pull,
    cable slack, masses and IMU noise from its seed (``runner.randomize``); ``info["faults"]``
    lists the episode's faults and variations as specs.

    ## Episode End
    - Termination: a fall, as the metrics define it: both claws 30 mm off the surface, or a claw
      whose magnets are on sliding 30 mm since they last switched.
    - Truncation: ``time_limit`` seconds after the settle, in whole 5 ms steps (the environment
      truncates itself; its registration sets no ``max_episode_steps``).

    ## Arguments
    ``gymnasium.make("SpringWorm/Flat-v0", time_limit=5.0, ...)`` overrides any of these:

    | Argument              | Default   | Meaning                                                |
    |-----------------------|-----------|--------------------------------------------------------|
    | scene                 | "flat"    | ``NAME[:key=value,...]``, as ``springworm rollout``    |
    | payload               | 0.0       | kg carried on the middle segment                       |
    | direction             | "forward" | forward, backward, left or right                       |
    | time_limit            | 20.0      | s of an episode after the settle                       |
    | params                | None      | a ``Params`` (the defaults if None)                    |
    | forward_reward_weight | 100.0     | reward per m/s of advance                              |
    | ctrl_cost_weight      | 0.01      | cost per unit of reel steps squared                    |
    | fall_penalty          | 10.0      | cost of a fall                                         |
    | render_mode           | None      | None or "rgb_array" (offscreen, EGL)                   |
    | width, height         | 640, 480  | pixels of a rendered frame                             |
    | faults                | []        | ``--fault`` specs, in every episode                    |
    | randomize             | False     | True, a ranges file or ``Ranges``: each episode drawn  |

    ## Version History
    - v0: the first version: reel steps and magnet switches; the Dict observation above;
      forward, control and fall terms.
    """

    metadata: dict[str, Any] = {"render_modes": ["rgb_array"], "render_fps": 200}  # noqa: RUF012

    def __init__(
        self,
        scene: str = "flat",
        payload: float = 0.0,
        direction: str = "forward",
        time_limit: float = 20.0,
        params: Params | None = None,
        forward_reward_weight: float = 100.0,
        ctrl_cost_weight: float = 0.01,
        fall_penalty: float = 10.0,
        render_mode: str | None = None,
        width: int = 640,
        height: int = 480,
        faults: Sequence[str | Fault] = (),
        randomize: bool | str | Path | Ranges = False,
    ) -> None:
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ParamError(f"render_mode: {render_mode!r} is not None or 'rgb_array'")
        self.env = SpringWormEnv(
            scene, params, payload, direction, time_limit, faults=faults, randomize=randomize
        )
        self.weights = {"forward": forward_reward_weight, "ctrl": ctrl_cost_weight}
        self.fall_penalty = fall_penalty
        self.render_mode, self.width, self.height = render_mode, width, height
        cables, model = self.env.params.cables, self.env.model
        self.max_turn = cables.max_cable_speed / cables.reel_radius * self.env.period  # rad a step
        spec = self.env.action_spec()
        self._low, self._high = spec.minimum[:REELS], spec.maximum[:REELS]
        self._tendons = np.array([model.tendon(names.cable(i)).id for i in range(1, REELS + 1)])
        self._targets = np.zeros(REELS)
        self._faults: list[str] = []  # the episode's faults and variations, as specs
        self.action_space = spaces.Box(-1.0, 1.0, (REELS + 2,), np.float32)
        self.observation_space = observation_space(self._low, self._high)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[GymObservation, dict[str, Any]]:
        """A new episode: ``seed``'s start (or one drawn from the generator), settled."""
        super().reset(seed=seed)
        episode_seed = seed if seed is not None else int(self.np_random.integers(2**31))
        timestep = self.env.reset(episode_seed)
        self._faults = [fault.spec for fault in self.env.episode_faults]
        self._targets = np.zeros(REELS)
        terms = dict.fromkeys(TERMS, 0.0)
        return self._observation(timestep.observation), self._info(terms)

    def step(self, action: np.ndarray) -> tuple[GymObservation, float, bool, bool, dict[str, Any]]:
        """Step the reels' targets and switch the magnets for one control period (5 ms)."""
        a = np.asarray(action, np.float64)
        if a.shape != self.action_space.shape or not np.all(np.isfinite(a)):
            raise ValueError(f"action: expected 6 finite numbers in [-1, 1], got {action!r}")
        steps = np.clip(a[:REELS], -1.0, 1.0)
        self._targets = np.clip(self._targets + steps * self.max_turn, self._low, self._high)
        timestep = self.env.step(np.r_[self._targets, (a[REELS:] >= 0).astype(np.float64)])
        fell = bool(self.env.info["fell"])
        terms = {
            "forward": self.weights["forward"] * float(timestep.reward) / self.env.period,
            "ctrl": -self.weights["ctrl"] * float(np.sum(steps**2)),
            "fall": -self.fall_penalty * fell,
        }
        truncated = timestep.last() and not fell
        obs = self._observation(timestep.observation)
        return obs, sum(terms.values()), fell, truncated, self._info(terms)

    def render(self) -> Image | None:
        """The worm now from a three-quarter tracking camera, with ``render_mode="rgb_array"``."""
        if self.render_mode is None:
            return None
        sim = self.env.simulation
        return render_frame(sim.model, sim.data, self.width, self.height)

    def _info(self, terms: dict[str, float]) -> dict[str, Any]:
        """The reward's terms and the state: the same keys at reset as after a step."""
        return {
            **{f"reward_{t}": terms[t] for t in TERMS},
            "advance_m": float(self.env.info["advance_m"]),
            "fell": bool(self.env.info["fell"]),
            "episode_seed": self.env.episode_seed,
            "faults": self._faults,
        }

    def _observation(self, observation: dict[str, Any]) -> GymObservation:
        sim = self.env.simulation
        claws = sim.plant.claw_positions(sim.data)
        return {
            "claw_positions": np.array([claws[c] for c in names.CLAWS]),
            "cable_lengths": sim.data.ten_length[self._tendons].copy(),
            "cable_tension": observation["cable_tension"],
            "magnets_in_range": (sim.plant.gap <= SENSE_RANGE).astype(np.int8),
            "magnets_seated": (sim.plant.gap <= SEATED_GAP).astype(np.int8),
            "reel_angles": observation["reel_angles"],
            "reel_targets": self._targets.copy(),
            "tail_axes": np.clip(observation["tail_axes"], -1.0, 1.0),
            "time": np.array([observation["time"]]),
        }


def observation_space(low: np.ndarray, high: np.ndarray) -> spaces.Dict:
    """The observation's Dict space (the table above), the reels' travel from ``low`` to
    ``high`` (rad): one world's, which ``SpringWormVectorEnv`` batches."""

    def box(shape: tuple[int, ...], lo: Any = -np.inf, hi: Any = np.inf) -> spaces.Box:
        return spaces.Box(lo, hi, shape, np.float64)

    magnets = (len(names.CLAWS), names.MAGNETS_PER_CLAW)
    return spaces.Dict(
        {
            "claw_positions": box((len(names.CLAWS), 3)),
            "cable_lengths": box((REELS,), 0.0),
            "cable_tension": box((REELS,)),
            "magnets_in_range": spaces.MultiBinary(magnets),
            "magnets_seated": spaces.MultiBinary(magnets),
            "reel_angles": box((REELS,)),
            "reel_targets": box((REELS,), low, high),
            "tail_axes": box((3, 3), -1.0, 1.0),
            "time": box((1,), 0.0),
        }
    )


def gait_observation(observation: GymObservation) -> Observation:
    """The Gymnasium observation as the gait controllers take it (magnets counted per claw)."""
    touching, seated = observation["magnets_in_range"], observation["magnets_seated"]
    return Observation(
        observation["tail_axes"],
        {c: int(touching[k].sum()) for k, c in enumerate(names.CLAWS)},
        magnets_seated={c: int(seated[k].sum()) for k, c in enumerate(names.CLAWS)},
    )


class GymGaitPolicy:
    """A gait (``NAME[:key=value,...]``, as ``--gait``) as a policy for a ``SpringWormGymEnv``:
    an observation in, the normalised action out (the reel steps toward the gait's angles and
    the magnets as +-1), with a fresh controller each episode (when the clock goes back)."""

    def __init__(self, env: SpringWormGymEnv, gait: str) -> None:
        self.gait, self.params = gait, env.env.params
        self.period, self.max_turn = env.env.period, env.max_turn
        self.controller: Controller = build_gait(gait, self.params)
        self._time = np.inf  # the last observation's clock

    def __call__(self, observation: GymObservation) -> np.ndarray:
        t = float(observation["time"][0])
        if t <= self._time:
            self.controller = build_gait(self.gait, self.params)
        self._time = t
        cmd = self.controller(t, self.period, gait_observation(observation))
        steps = (cmd.reel_angles - observation["reel_targets"]) / self.max_turn
        magnets = [1.0 if on else -1.0 for on in (cmd.head_on, cmd.tail_on)]
        normalised: np.ndarray = np.r_[np.clip(steps, -1.0, 1.0), magnets].astype(np.float32)
        return normalised


__all__ = ["GymGaitPolicy", "SpringWormGymEnv", "gait_observation", "observation_space"]
