"""The MuJoCo Warp backend against C MuJoCo, on Warp's CPU device (no GPU needed): the device
plant's sensing and force law, the batched physics over a gait's commands, resets of some
worlds, the Gymnasium vector environment and ``bench --perf --backend warp``. Skipped without
the warp extra. Kernels compile on the first run (about a minute) and are cached after."""

from __future__ import annotations

import json
from pathlib import Path

import gymnasium as gym
import mujoco
import numpy as np
import pytest

pytest.importorskip("mujoco_warp")

from springworm_sim.cli import main
from springworm_sim.control.gaits import build_gait
from springworm_sim.params import ParamError, Params
from springworm_sim.runner.batched import OpenLoop, gait_commands, rollout_batch
from springworm_sim.runner.env import SpringWormEnv
from springworm_sim.runner.gym_env import GymGaitPolicy
from springworm_sim.scenes import build_scene
from springworm_sim.sim.simulation import SEATED_GAP, Simulation
from springworm_sim.sim.worlds import Worlds

SEEDS = (0, 1)
PERIODS = 100  # 0.5 s of the forward gait after the settle
# float32 against float64 over the settle and 0.5 s of crawl: the worlds stay within 0.1 mm
# of C here (0.07 mm measured); 0.3 mm leaves room for another CPU's rounding, and is a tenth
# of what the crawl advances in that time, so a wrong force law or reel limit shows.
TRACK_MM = 0.3


@pytest.fixture(scope="module")
def worlds(params: Params) -> Worlds:
    return Worlds(build_scene("flat", params), len(SEEDS), SEEDS, device="cpu")


@pytest.fixture(scope="module")
def c_runs(params: Params) -> list[tuple[np.ndarray, np.ndarray]]:
    """For each seed: the forward gait's actions in C MuJoCo (through the dm_env environment,
    whose reel limits the device applies too) and the plates' positions after each period."""
    runs = []
    for seed in SEEDS:
        env = SpringWormEnv("flat", params, time_limit=10.0, seed=seed)
        env.reset()
        sim, gait = env.simulation, build_gait("forward", params)
        plates, actions = [sim.data.site_xpos[sim.plant.sites].copy()], []
        for _ in range(PERIODS):
            cmd = gait(sim.data.time, env.period, sim.obs)
            actions.append(np.r_[cmd.reel_angles, float(cmd.head_on), float(cmd.tail_on)])
            env.step(actions[-1])
            plates.append(sim.data.site_xpos[sim.plant.sites].copy())
        runs.append((np.array(actions), np.array(plates)))
    return runs


@pytest.mark.parametrize("scene_name", ["flat", "pipe"])
def test_warp_plant_senses_and_pulls_as_c(params: Params, scene_name: str) -> None:
    """From the same states, the device's gaps and magnet controls are C's plant's (float32
    rounding apart): settled (seated), lifted 0.8 mm (every magnet pulling part of its force,
    on a pipe with a flat face's extra air gap) and lifted 5 cm (nothing sensed, no pull)."""
    scene = build_scene(scene_name, params)
    sim = Simulation(scene)
    sim.settle()
    batch = Worlds(scene, 1, device="cpu")
    root = sim.model.joint("root").qposadr[0]  # the free root's position
    settled = sim.data.qpos.copy()
    normal = scene.surface.normal(settled[root : root + 3])  # away from the steel
    pulls = []
    for lift in (0.0, 0.0008, 0.05):
        sim.data.qpos[:] = settled
        sim.data.qpos[root : root + 3] += lift * normal
        mujoco.mj_forward(sim.model, sim.data)
        sim.sense()
        batch.set_state(sim.data.qpos[None])
        gaps, near = batch.observe().gaps[0].ravel(), np.isfinite(sim.plant.gap.ravel())
        np.testing.assert_array_equal(np.isfinite(gaps), near)
        np.testing.assert_allclose(gaps[near], sim.plant.gap.ravel()[near], atol=2e-6)
        for on in ((True, False), (False, True)):
            sim.plant.apply(sim.data, np.zeros(4), *on)
            ctrl = batch.controls(np.zeros((1, 4)), np.array([on]))[0]
            np.testing.assert_allclose(ctrl, sim.data.ctrl, rtol=1e-4, atol=1e-6)
        pulls.append(sim.plant.pull.ravel())
    seated, lifted, far = pulls
    assert np.all(seated > 0.8) and np.all((lifted > 0.05) & (lifted < 0.9 * seated))
    assert np.all(far == 0)


@pytest.mark.parametrize(("scene_name", "payload"), [("wall", 0.5), ("sphere", 0.0), ("step", 0.0)])
def test_warp_settles_every_scene_as_c(params: Params, scene_name: str, payload: float) -> None:
    """The Gym scenes other than the floor and the pipe (which the tests above run) settle on
    the device with every magnet seated and the claws where C MuJoCo settles them."""
    scene = build_scene(scene_name, params, payload)
    batch = Worlds(scene, 1, [0], device="cpu")
    sim = Simulation(scene)
    sim.settle()
    sim.sense()
    obs = batch.observe()
    assert obs.magnets_seated.all() and sim.plant.gap.max() <= SEATED_GAP
    c_claws = np.array([sim.plant.claw_positions(sim.data)[c] for c in ("head", "tail")])
    assert np.abs(obs.claw_positions[0] - c_claws).max() < TRACK_MM * 1e-3


def test_warp_reel_limits_on_device(worlds: Worlds) -> None:
    """A reel target far off is held to 85 rpm from the last target, then to the travel."""
    low, high = worlds.model.actuator_ctrlrange[worlds.plant.reels].T
    worlds._last.assign(np.zeros((worlds.n, 4)))
    ctrl = worlds.controls(np.full((worlds.n, 4), 1e3), np.ones((worlds.n, 2)))
    np.testing.assert_allclose(ctrl[:, worlds.plant.reels], worlds.max_turn, rtol=1e-6)
    worlds._last.assign(np.tile(high, (worlds.n, 1)))
    ctrl = worlds.controls(np.full((worlds.n, 4), 1e3), np.ones((worlds.n, 2)))
    np.testing.assert_allclose(ctrl[:, worlds.plant.reels], np.tile(high, (worlds.n, 1)))
    assert np.all(low < 0) and np.all(high > 0)


def test_warp_worlds_track_c_mujoco(
    params: Params, c_runs: list[tuple[np.ndarray, np.ndarray]]
) -> None:
    """Two worlds (seeds 0 and 1) under the forward gait's C actions stay within ``TRACK_MM``
    of C MuJoCo through the settle and 0.5 s of crawl, and advance as far."""
    batch = Worlds(build_scene("flat", params), len(SEEDS), SEEDS, device="cpu")
    actions = np.stack([a for a, _ in c_runs], axis=1)  # (periods, worlds, 6)
    record = rollout_batch(batch, _per_world(actions), PERIODS)
    c_plates = np.stack([p for _, p in c_runs], axis=1)  # (periods + 1, worlds, 2, 3)
    gap_mm = np.linalg.norm(record.plates - c_plates, axis=-1).max() * 1e3
    assert gap_mm < TRACK_MM
    c_advance = (c_plates[-1] - c_plates[0]).mean(axis=1)[:, 0]
    assert np.all(c_advance > 3 * TRACK_MM * 1e-3)  # the crawl moved more than the tolerance
    np.testing.assert_allclose(record.advance(np.array([1.0, 0, 0])), c_advance, atol=1e-4)


def _per_world(actions: np.ndarray) -> OpenLoop:
    """Each world its own actions: an ``OpenLoop`` over (periods, worlds, 6)."""

    class PerWorld(OpenLoop):
        def __call__(self, obs: object) -> tuple[np.ndarray, np.ndarray]:
            row = self.commands[self.period]
            self.period += 1
            return row[:, :4], row[:, 4:] >= 0.5

    return PerWorld(actions)


def test_warp_cuda_graph_steps_as_plain_launches(params: Params) -> None:
    """On a GPU, a control period replayed as a CUDA graph gives the states that launching its
    kernels one by one gives, to float32 rounding: a GPU gathers contacts by atomic counters,
    in an order that varies from run to run, so sums round differently (0.1 mm after 0.2 s)."""
    import warp as wp

    if wp.get_cuda_device_count() == 0:
        pytest.skip("needs CUDA: the control period's CUDA graph (Warp's CPU device has none)")
    commands, _ = gait_commands("flat", "forward", 40, params)
    states = []
    for graph in (True, False):
        batch = Worlds(build_scene("flat", params), 8, range(8), device="cuda:0", graph=graph)
        rollout_batch(batch, OpenLoop(commands), 40)
        states.append(batch.qpos())
    np.testing.assert_allclose(*states, atol=1e-4)


def test_warp_reset_of_one_world_leaves_the_other(params: Params, worlds: Worlds) -> None:
    """Resetting world 1 alone leaves world 0's state as it was, bit for bit, and starts world 1
    as a fresh batch starts it (to float32 rounding: a batch's contacts are gathered in an
    order that depends on the other worlds, so sums round differently)."""
    commands, _ = gait_commands("flat", "forward", 20, params)
    rollout_batch(worlds, OpenLoop(commands), 20)
    before = worlds.qpos()
    worlds.reset([0, 7], mask=np.array([False, True]))
    after = worlds.qpos()
    np.testing.assert_array_equal(after[0], before[0])
    fresh = Worlds(build_scene("flat", params), 1, [7], device="cpu")
    np.testing.assert_allclose(after[1], fresh.qpos()[0], atol=1e-6)
    assert worlds.observe().time.tolist() == [0.6, 0.5]


def test_warp_vector_env_refuses_faults_in_one_line() -> None:
    from springworm_sim.runner.gym_vector import SpringWormVectorEnv

    with pytest.raises(ParamError, match="not on the batched Warp worlds yet"):
        SpringWormVectorEnv(2, faults=["dead-magnet"])


def test_warp_vector_env(params: Params) -> None:
    """``make_vec`` with the vector entry point: Gymnasium's spaces, seeded resets that replay,
    the reward's terms in ``info``, and the next-step autoreset at the time limit."""
    env = gym.make_vec(
        "SpringWorm/Flat-v0",
        num_envs=2,
        vectorization_mode="vector_entry_point",
        time_limit=0.02,
        device="cpu",
    )
    obs, info = env.reset(seed=3)
    start = obs
    assert env.observation_space.contains(obs)
    assert info["episode_seed"].tolist() == [3, 4]
    actions = np.tile(np.r_[-0.5, -0.5, 0.0, 0.0, 1.0, 1.0], (2, 1)).astype(np.float32)
    rewards, truncations = [], []
    for _ in range(5):
        obs, reward, terminated, truncated, info = env.step(actions)
        rewards.append(reward)
        truncations.append(truncated)
        assert not terminated.any()
        assert np.allclose(reward, sum(info[f"reward_{t}"] for t in ("forward", "ctrl", "fall")))
        np.testing.assert_allclose(info["reward_forward"], 100 * info["advance_m"] / 0.005)
    assert [t.all() for t in truncations] == [False, False, False, True, False]
    np.testing.assert_array_equal(rewards[-1], 0.0)  # the reset step: a kept start
    np.testing.assert_allclose(obs["time"][:, 0], 0.5)
    np.testing.assert_allclose(info["reward_ctrl"], 0.0)
    picked = info["episode_seed"] - 3  # which world's start each world got
    for key in ("claw_positions", "cable_lengths", "magnets_seated", "tail_axes"):
        np.testing.assert_array_equal(obs[key], start[key][picked])
    obs, *_ = env.step(actions)  # and it steps on from there
    assert np.all(obs["time"][:, 0] > 0.5)
    again, _ = env.reset(seed=3)
    first, _ = env.reset(seed=3)
    np.testing.assert_array_equal(again["claw_positions"], first["claw_positions"])
    env.close()


def test_warp_vector_env_is_the_gym_env_on_warp(params: Params) -> None:
    """One world of the vector environment under the actions the scripted gait gives the C
    Gym environment: the same clock and magnets, the claws within ``TRACK_MM`` and the same
    advance within 0.1 mm over 0.3 s."""
    single = gym.make("SpringWorm/Flat-v0", time_limit=1.0)
    policy = GymGaitPolicy(single.unwrapped, "forward")
    vector = gym.make_vec(
        "SpringWorm/Flat-v0", num_envs=1, vectorization_mode="vector_entry_point", device="cpu"
    )
    obs, _ = single.reset(seed=2)
    vobs, _ = vector.reset(seed=2)
    advance = np.zeros(2)
    for _ in range(60):
        action = policy(obs)
        obs, _, _, _, info = single.step(action)
        vobs, _, _, _, vinfo = vector.step(action[None])
        advance += info["advance_m"], vinfo["advance_m"][0]
        assert vobs["time"][0, 0] == pytest.approx(obs["time"][0])
        np.testing.assert_array_equal(vobs["magnets_in_range"][0], obs["magnets_in_range"])
        gap = np.abs(vobs["claw_positions"][0] - obs["claw_positions"]).max()
        assert gap < TRACK_MM * 1e-3
    assert advance[0] > 1e-3 and abs(advance[1] - advance[0]) < 1e-4
    vector.close()


def test_warp_bench_perf(tmp_path: Path) -> None:
    """``springworm bench --perf --backend warp`` writes the aggregate figures under perf.warp."""
    out = tmp_path / "warp.json"
    argv = ["bench", "--perf", "--backend", "warp", "--worlds", "1,2", "--quick", "--quiet"]
    main([*argv, "--device", "cpu", "--json", str(out)])
    warp = json.loads(out.read_text())["perf"]["warp"]
    assert warp["worlds"] == 2 and [p["worlds"] for p in warp["curve"]] == [1, 2]
    assert warp["steps_per_s"] > 0 and warp["real_time_factor"] > 0
    # every world crawled as C does on the same commands (within 0.3 mm)
    assert abs(warp["distance_mm_mean"] - warp["c_distance_mm"]) < TRACK_MM


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--perf", "--backend", "warp", "--worlds", "0"], "--worlds 0: must be integers >= 1"),
        (["--perf", "--backend", "warp", "--worlds", "x"], "--worlds x: must be integers >= 1"),
        (["--backend", "warp"], "--backend warp: only with --perf"),
        (["--perf", "--worlds", "4"], "--worlds and --device: only with --perf --backend warp"),
        (["--perf", "--backend", "warp", "--device", "tpu"], "device: 'tpu' is not a Warp"),
    ],
)
def test_warp_bench_refuses(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["bench", *argv, "--json", str(tmp_path / "w.json")]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], lines
    assert not (tmp_path / "w.json").exists()
