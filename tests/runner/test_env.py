"""The dm_env environment: it conforms to dm_env, it is the rollout's plant bit for bit, its
reward is the advance, and a worm that lets go of the wall ends its episode by falling."""

import numpy as np
import pytest
from absl.testing import absltest
from dm_env import test_utils

from springworm_sim.control.gaits import build_gait
from springworm_sim.params import ParamError, with_overrides
from springworm_sim.runner.env import GaitPolicy, SpringWormEnv
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import build_scene
from springworm_sim.sim import metrics
from springworm_sim.sim.simulation import SETTLE_S


class DmEnvConformance(test_utils.EnvironmentTestMixin, absltest.TestCase):
    """dm_env's own checks: specs, reset and step, random actions within the action spec."""

    def make_object_under_test(self):
        return SpringWormEnv("flat", time_limit=0.05)


def drive(
    env: SpringWormEnv, gait: str, policy: GaitPolicy | None = None
) -> tuple[list, GaitPolicy]:
    """An episode under a gait; the time steps after the first."""
    policy = policy or GaitPolicy(env, gait)
    timestep, steps = env.reset(), []
    while not timestep.last():
        timestep = env.step(policy(timestep))
        steps.append(timestep)
    return steps, policy


def test_a_gait_through_the_environment_is_the_rollout_bit_for_bit(params):
    traj = rollout(
        build_scene("flat", params), build_gait("forward", params), 3.0, progress=False, seed=1
    )
    env = SpringWormEnv("flat", params, time_limit=3.0, seed=1)
    _, policy = drive(env, "forward")
    mirror = env.trajectory(policy.controller)
    assert np.array_equal(mirror.qpos, traj.qpos)
    assert np.array_equal(mirror.controls, traj.controls)
    assert mirror.phase_log == traj.phase_log


def test_each_episode_is_the_rollout_of_its_own_seed(params):
    env = SpringWormEnv("flat", params, time_limit=1.5, seed=1)
    policy = GaitPolicy(env, "forward")
    drive(env, "forward", policy)
    drive(env, "forward", policy)  # a second episode: a fresh controller, a new start
    assert env.episode_seed not in (0, 1)
    traj = rollout(
        build_scene("flat", params),
        build_gait("forward", params),
        1.5,
        progress=False,
        seed=env.episode_seed,
    )
    assert np.array_equal(env.trajectory(policy.controller).qpos, traj.qpos)
    other = SpringWormEnv("flat", params, seed=2)
    other.reset()
    other.reset()
    assert other.episode_seed != env.episode_seed  # neighbouring seeds: their own starts


def test_the_reward_is_the_advance_along_the_direction(params):
    env = SpringWormEnv("flat", params, time_limit=6.0)
    steps, _ = drive(env, "forward")
    total = sum(s.reward for s in steps)
    traj = env.trajectory()
    centre = metrics.body_centre(traj)
    after_settle = int(np.searchsorted(traj.time, SETTLE_S))
    assert total > 0.03  # 6 s at about 8 mm/s
    # The steps' advances add up to the advance over the episode (the 10 ms recording is
    # a few ms off the control steps, hence the tolerance).
    overall = env.scene.surface.advance(centre[after_settle], centre[-1], "forward")
    assert total == pytest.approx(overall, abs=5e-4)
    assert steps[-1].discount == 1.0  # the time limit truncates; it is not a failure
    backward = SpringWormEnv("flat", params, direction="backward", time_limit=6.0)
    assert sum(s.reward for s in drive(backward, "forward")[0]) == pytest.approx(-total)


def test_a_worm_that_lets_go_of_the_wall_falls_and_the_episode_ends(params):
    env = SpringWormEnv("wall", params, time_limit=3.0)
    timestep, off = env.reset(), np.zeros(6)
    while not timestep.last():
        timestep = env.step(off)
    assert env.info["fell"] and timestep.discount == 0.0
    assert timestep.observation["time"] < SETTLE_S + 1.0  # it drops at once
    assert sum(timestep.observation["magnets_touching"]) == 0
    assert metrics.fell(env.trajectory(), env.scene.surface)  # the fallen state is recorded
    # Magnets on but pulling nothing (the negative control): the claws slide down the wall,
    # which the metrics call a fall before they leave it.
    weak = SpringWormEnv("wall", with_overrides(params, ["claws.magnet_force=0"]), time_limit=3.0)
    timestep, on = weak.reset(), np.r_[np.zeros(4), 1.0, 1.0]
    while not timestep.last():
        timestep = weak.step(on)
    assert weak.info["fell"] and timestep.discount == 0.0
    assert metrics.fell(weak.trajectory(), weak.scene.surface)
    held = SpringWormEnv("wall", params, time_limit=1.0)
    timestep = held.reset()
    while not timestep.last():
        timestep = held.step(on)
    assert not held.info["fell"] and timestep.discount == 1.0
    tail = held.trajectory().tail
    assert np.linalg.norm(tail[-1] - tail[0]) < 0.002  # held where it was set down


def test_the_reels_keep_to_the_motors_85_rpm(params):
    env = SpringWormEnv("flat", params, time_limit=1.0)
    env.reset()
    env.step(np.r_[np.full(4, -5.0), 1.0, 1.0])  # ask for 5 rad of winding at once
    turned = np.abs(env.trajectory().controls[-1][env.simulation.plant.reels])
    assert turned == pytest.approx(85 * 2 * np.pi / 60 * env.period, rel=1e-6)


def test_bad_actions_and_options_are_refused(params):
    env = SpringWormEnv("flat", params)
    env.reset()
    with pytest.raises(ValueError, match="6 finite numbers"):
        env.step(np.zeros(4))
    with pytest.raises(ValueError, match="6 finite numbers"):
        env.step(np.r_[np.nan, np.zeros(5)])
    with pytest.raises(ParamError, match="direction"):
        SpringWormEnv("flat", params, direction="up")
    with pytest.raises(ParamError, match="time_limit"):
        SpringWormEnv("flat", params, time_limit=0)
    with pytest.raises(ParamError, match="seed"):
        SpringWormEnv("flat", params, seed=-1)
