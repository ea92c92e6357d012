"""The Gymnasium environments: registered on import (and by module name), they pass
Gymnasium's checker, a seed replays an episode from the rollout's start, the action is
normalised to the 85 rpm limit, the reward is its terms, and a scripted gait advances."""

import re
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import springworm_sim
from springworm_sim.control.gaits import build_gait
from springworm_sim.runner.gym_env import TERMS, GymGaitPolicy, SpringWormGymEnv
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import build_scene
from springworm_sim.sim.simulation import SETTLE_S

SHORT = 0.05  # s: episodes for the checks, ten control steps


@pytest.fixture(scope="module")
def flat() -> SpringWormGymEnv:
    return SpringWormGymEnv("flat", time_limit=1.0)


@pytest.mark.parametrize("env_id", list(springworm_sim.GYM_ENVS))
def test_every_registered_environment_passes_gymnasiums_checker(env_id):
    env = gym.make(env_id, time_limit=SHORT)
    check_env(env.unwrapped)
    assert env.action_space == gym.spaces.Box(-1.0, 1.0, (6,), np.float32)


def test_make_by_module_name_works_without_the_import_which_leaves_mujoco_out():
    def run(code: str) -> str:
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        return out.stdout.strip()

    make = "import gymnasium as gym; env = gym.make('springworm_sim:SpringWorm/Wall-v0')"
    assert run(f"{make}; print(env.unwrapped.env.scene.name)") == "wall"
    assert run("import sys, springworm_sim; print('mujoco' in sys.modules)") == "False"


def test_a_seed_replays_the_episode_from_the_rollouts_start_of_that_seed(flat, params):
    def episode(seed: int) -> list[np.ndarray]:
        obs, _ = flat.reset(seed=seed)
        flat.action_space.seed(seed)
        seen = [gym.spaces.flatten(flat.observation_space, obs)]
        for _ in range(40):
            obs, *_ = flat.step(flat.action_space.sample())
            seen.append(gym.spaces.flatten(flat.observation_space, obs))
        return seen

    first = episode(3)
    settle = flat.env.trajectory().qpos[: round(SETTLE_S / 0.01)]
    assert np.array_equal(np.array(first), np.array(episode(3)))
    assert not np.array_equal(np.array(first), np.array(episode(4)))
    traj = rollout(
        build_scene("flat", params), build_gait("forward", params), 0.01, progress=False, seed=3
    )
    assert np.array_equal(settle, traj.qpos[: len(settle)])  # the rollout's start and settle
    _, info = flat.reset(seed=3)
    assert info["episode_seed"] == 3
    unseeded = [flat.reset()[1]["episode_seed"] for _ in range(2)]
    flat.reset(seed=3)
    assert [flat.reset()[1]["episode_seed"] for _ in range(2)] == unseeded  # drawn, replayable


def test_a_full_step_turns_a_reel_as_far_as_85_rpm_allows_and_magnets_switch_by_sign(flat):
    flat.reset(seed=0)
    obs, *_ = flat.step(np.array([1.0, -1.0, 0.5, 0.0, 0.0, -0.01], np.float32))
    turn = 85 * 2 * np.pi / 60 * 0.005
    assert obs["reel_targets"] == pytest.approx([turn, -turn, turn / 2, 0.0], rel=1e-6)
    assert flat.env.simulation.plant.on == {"head": True, "tail": False}
    obs, *_ = flat.step(np.array([2.0, 0, 0, 0, -1.0, 1.0], np.float32))  # clipped to +-1
    assert obs["reel_targets"][0] == pytest.approx(2 * turn, rel=1e-6)
    assert flat.env.simulation.plant.on == {"head": False, "tail": True}
    with pytest.raises(ValueError, match="6 finite numbers"):
        flat.step(np.array([np.nan] * 6))


def test_the_reward_is_the_sum_of_its_terms_in_info_with_the_same_keys_at_reset(flat):
    _, reset_info = flat.reset(seed=1)
    flat.action_space.seed(1)
    for _ in range(20):
        _, reward, _, _, info = flat.step(flat.action_space.sample())
        assert reward == pytest.approx(sum(info[f"reward_{t}"] for t in TERMS), abs=1e-12)
        assert info["reward_ctrl"] < 0.0
    assert info.keys() == reset_info.keys()


def test_letting_go_of_the_wall_terminates_and_holding_on_truncates_at_the_time_limit():
    env = gym.make("SpringWorm/Wall-v0", time_limit=0.5)
    env.reset(seed=0)
    off, on = np.r_[np.zeros(4), -1.0, -1.0], np.zeros(6)
    total = 0.0
    for _ in range(100):
        _, reward, terminated, truncated, info = env.step(off)
        total += reward
        if terminated or truncated:
            break
    assert terminated and not truncated and info["fell"]
    assert info["reward_fall"] == -10.0 and total < -10.0  # it slid down, then fell
    env.reset(seed=0)
    ends = [env.step(on)[2:4] for _ in range(100)]  # 0.5 s of 5 ms steps
    assert ends[-1] == (False, True) and not any(map(any, ends[:-1]))


def test_the_forward_gait_through_the_gymnasium_environment_advances_as_its_rollout(params):
    env = gym.make("SpringWorm/Flat-v0", time_limit=3.0)
    policy = GymGaitPolicy(env.unwrapped, "forward")
    obs, _ = env.reset(seed=1)
    advance, done = 0.0, False
    while not done:
        obs, _, terminated, truncated, info = env.step(policy(obs))
        advance += info["advance_m"]
        done = terminated or truncated
    assert not terminated
    assert advance > 0.015  # 3 s at the article's 8.9 mm/s is 27 mm
    mirror = env.unwrapped.env.trajectory(policy.controller)
    traj = rollout(
        build_scene("flat", params), build_gait("forward", params), 3.0, progress=False, seed=1
    )
    assert mirror.phase_log == traj.phase_log
    # Not bit for bit: the float32 action rounds the gait's reel angles by ~1e-9 rad a step.
    assert np.allclose(mirror.qpos, traj.qpos, rtol=0, atol=1e-8)


def test_rgb_array_renders_the_worm_offscreen():
    env = gym.make("SpringWorm/Flat-v0", render_mode="rgb_array", width=160, height=120)
    env.reset(seed=0)
    image = env.render()
    assert image.shape == (120, 160, 3) and image.dtype == np.uint8
    assert image.std() > 5  # not blank


def test_an_async_vector_of_two_environments_steps():
    envs = gym.make_vec("SpringWorm/Flat-v0", num_envs=2, vectorization_mode="async")
    try:
        obs, _ = envs.reset(seed=0)
        for _ in range(5):
            obs, reward, *_ = envs.step(envs.action_space.sample())
        assert obs["reel_targets"].shape == (2, 4) and np.all(np.isfinite(reward))
    finally:
        envs.close()


def test_the_manual_tables_every_observation_key():
    manual = SpringWormGymEnv.__doc__ or ""
    tabled = set(re.findall(r"^\s*\| (\w+)\s+\| \(", manual, re.MULTILINE))
    assert tabled == set(SpringWormGymEnv().observation_space.spaces)
