"""Speed, measured side by side: the full pipeline, the bare step loop it drives, the same crawl
as a fresh `springworm rollout` process timed from outside, batched physics on 1 and 2 threads,
model compilation and offscreen rendering, and a yardstick: the bare step of dm_control's suite
humanoid in the same run, so that figures from different machines compare as ratios. The
pipeline, its bare loop and the batches are each timed in interleaved passes and reported as the
median pass (after an untimed warm-up crawl): this machine's speed drifts.

The bare loop replays the pipeline's own controls on the same compiled model from the same
start, so it is the limit for this model and gait (it must end in the same state, bit for bit).
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from collections import deque
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
from mujoco import rollout as mj_rollout

from springworm_sim.benchmarks.results import (
    BatchSpeed,
    ModelSize,
    Perf,
    Profile,
    Yardstick,
)
from springworm_sim.control.gaits import build_gait
from springworm_sim.params import Params, save_params
from springworm_sim.runner.batch import Metrics
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import Scene, build_scene
from springworm_sim.sim import metrics
from springworm_sim.sim.render import render_frames
from springworm_sim.sim.simulation import RECORD_S, Trajectory

BATCH_ROLLOUTS = 8  # rollouts per batch measurement: 4 per thread with 2 threads
BATCH_STEPS = 2000  # physics steps per batched rollout
BATCH_PASSES = 3  # 1 then 2 threads, this many times: the median pass, as the machine drifts
TIMING_PASSES = 5  # the pipeline and its bare replay, this many times: the medians
WARMUP_S = 2.0  # s of crawl run untimed before them
RENDER_FRAMES = 50
YARDSTICK_STEPS = 5000  # the humanoid's bare steps (25 s at its 5 ms)
COMPILES = 5


def _start(model: mujoco.MjModel, traj: Trajectory) -> mujoco.MjData:
    """Data at the trajectory's start state."""
    data = mujoco.MjData(model)
    data.qpos[:] = traj.qpos0
    mujoco.mj_forward(model, data)
    return data


# MuJoCo's stage timers in the profile (``reporting.POSITION_PARTS``: the position stage's parts).
STAGES = {
    "position": mujoco.mjtTimer.mjTIMER_POSITION,
    "kinematics_and_tendons": mujoco.mjtTimer.mjTIMER_POS_KINEMATICS,
    "inertia": mujoco.mjtTimer.mjTIMER_POS_INERTIA,
    "collision": mujoco.mjtTimer.mjTIMER_POS_COLLISION,
    "constraint_rows": mujoco.mjtTimer.mjTIMER_POS_MAKE,
    "velocity": mujoco.mjtTimer.mjTIMER_VELOCITY,
    "actuation": mujoco.mjtTimer.mjTIMER_ACTUATION,
    "constraint_solve": mujoco.mjtTimer.mjTIMER_CONSTRAINT,
    "step": mujoco.mjtTimer.mjTIMER_STEP,
}


def _replay(model: mujoco.MjModel, traj: Trajectory) -> Iterator[mujoco.MjData]:
    """Step from the trajectory's start with its recorded controls; the data after each step."""
    data = _start(model, traj)
    every, controls = traj.control_every, traj.controls
    for k in range(len(controls) * every):
        if k % every == 0:
            data.ctrl[:] = controls[k // every]
        mujoco.mj_step(model, data)
        yield data


def bare_replay(model: mujoco.MjModel, traj: Trajectory) -> tuple[float, np.ndarray]:
    """Wall time (s) of ``mj_step`` alone over the trajectory's steps with its recorded
    controls, and the final qpos."""
    start = time.perf_counter()
    data = deque(_replay(model, traj), maxlen=1)[0]  # run it through, keep the last
    return time.perf_counter() - start, data.qpos.copy()


def profile_replay(model: mujoco.MjModel, traj: Trajectory) -> Profile:
    """Where the step time goes over the same replay (MuJoCo's stage timers, us a step), with
    the mean contacts, constraint rows and solver iterations a step; a pass of its own, so that
    reading them does not slow the bare loop."""
    counts, n = np.zeros(3), 0
    for data in _replay(model, traj):
        counts += data.ncon, data.nefc, data.solver_niter[0]
        n += 1
    counts /= n
    return {
        "stages_us": {
            name: data.timer[t].duration / max(data.timer[t].number, 1) * 1e6
            for name, t in STAGES.items()
        },
        "contacts": counts[0],
        "constraint_rows": counts[1],
        "solver_iterations": counts[2],
    }


def batch_steps_per_s(model: mujoco.MjModel, traj: Trajectory, threads: int) -> float:
    """Physics steps per second of ``BATCH_ROLLOUTS`` open-loop rollouts of the recorded
    controls, batched by ``mujoco.rollout`` on ``threads`` threads."""
    data = _start(model, traj)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.zeros(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, state, spec)
    control = np.repeat(traj.controls, traj.control_every, axis=0)[:BATCH_STEPS][None]
    datas = [mujoco.MjData(model) for _ in range(threads)]
    with mj_rollout.Rollout(nthread=threads) as runner:
        start = time.perf_counter()
        runner.rollout(model, datas, np.tile(state, (BATCH_ROLLOUTS, 1)), control)
        wall = time.perf_counter() - start
    steps: int = control.shape[1]
    return BATCH_ROLLOUTS * steps / wall


def yardstick(passes: int = TIMING_PASSES) -> Yardstick:
    """The bare ``mj_step`` loop of dm_control's suite humanoid (nv 27, 5 ms), falling from its
    start with zero controls: the median of ``passes`` timings of ``YARDSTICK_STEPS`` steps."""
    from dm_control import suite

    physics = suite.load("humanoid", "walk", task_kwargs={"random": 0}).physics
    model, data = physics.model.ptr, physics.data.ptr
    start_state = (data.qpos.copy(), data.qvel.copy())
    times: list[float] = []
    for _ in range(passes):
        mujoco.mj_resetData(model, data)
        data.qpos[:], data.qvel[:] = start_state
        start = time.perf_counter()
        for _ in range(YARDSTICK_STEPS):
            mujoco.mj_step(model, data)
        times.append(time.perf_counter() - start)
    step_s = float(np.median(times)) / YARDSTICK_STEPS
    return {
        "humanoid_real_time_factor": model.opt.timestep / step_s,
        "humanoid_us_per_step": step_s * 1e6,
        "humanoid_timestep": model.opt.timestep,
        "humanoid_nv": model.nv,
        "humanoid_contacts_at_end": int(data.ncon),
    }


def whole_process(params: Params, duration: float) -> tuple[float, float]:
    """(simulated s, wall s) of the flat crawl as a fresh ``springworm rollout`` process, timed
    from outside: interpreter start, imports, compilation, the rollout and the metrics file."""
    with tempfile.TemporaryDirectory() as tmp:
        save_params(params, Path(tmp) / "params.toml")
        command = [
            sys.executable,
            "-m",
            "springworm_sim.cli",
            "rollout",
            "--scene",
            "flat",
            "--gait",
            "forward",
            "--duration",
            str(duration),
            "--quiet",
            "--params",
            str(Path(tmp) / "params.toml"),
            "--metrics",
            str(Path(tmp) / "m.json"),
        ]
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True)
        wall = time.perf_counter() - start
        return json.loads((Path(tmp) / "m.json").read_text())["sim_time_s"], wall


@dataclass(frozen=True)
class _Passes:
    """The interleaved timing passes of the flat crawl: each pass's pipeline and bare-loop wall
    times (s), whether its bare replay ended in the pipeline's state, and the last pass's
    trajectory and metrics."""

    traj: Trajectory
    summary: Metrics
    pipeline: list[float]
    bare: list[float]
    identical: list[bool]


def _timed_passes(scene: Scene, model: mujoco.MjModel, duration: float) -> _Passes:
    """``TIMING_PASSES`` passes, each the pipeline then the bare loop on its controls, after an
    untimed warm-up crawl."""
    params = scene.params
    # An untimed pass first, as benchmark harnesses do: the process's first rollout also pays
    # for first calls (imports inside functions, allocator growth), which is not the loop.
    bare_replay(model, rollout(scene, build_gait("forward", params), WARMUP_S, progress=False))
    pipeline, bare, identical = [], [], []
    for _ in range(TIMING_PASSES):  # each pass: the pipeline, then the bare loop on its controls
        traj = rollout(scene, build_gait("forward", params), duration, progress=False)
        start = time.perf_counter()
        summary = metrics.summarise(traj, scene.surface)
        pipeline.append(traj.wall_time_s + time.perf_counter() - start)
        bare_pass, bare_qpos = bare_replay(model, traj)
        bare.append(bare_pass)
        identical.append(bool(np.array_equal(bare_qpos, traj.qpos_final)))
    return _Passes(traj, summary, pipeline, bare, identical)


def compile_ms(params: Params) -> float:
    """The flat scene's compile time (ms): the median of ``COMPILES`` fresh specs."""
    compile_s = []
    for _ in range(COMPILES):
        spec = build_scene("flat", params).spec
        start = time.perf_counter()
        spec.compile()
        compile_s.append(time.perf_counter() - start)
    return float(np.median(compile_s) * 1e3)


def batch_speed(model: mujoco.MjModel, traj: Trajectory) -> BatchSpeed:
    """``batch_steps_per_s`` on 1 then 2 threads, ``BATCH_PASSES`` times: the medians."""
    passes = [{n: batch_steps_per_s(model, traj, n) for n in (1, 2)} for _ in range(BATCH_PASSES)]
    scalings = [p[2] / p[1] for p in passes]
    sps = {n: float(np.median([p[n] for p in passes])) for n in (1, 2)}
    return {
        "rollouts": BATCH_ROLLOUTS,
        "steps_each": BATCH_STEPS,
        "steps_per_s": {str(n): v for n, v in sps.items()},
        "scaling": float(np.median(scalings)),
        "scaling_passes": scalings,
    }


def render_fps(model: mujoco.MjModel, traj: Trajectory) -> float:
    """Offscreen frames per second (640x480) replaying the trajectory's first states."""
    start = time.perf_counter()
    frames = sum(
        1
        for _ in render_frames(model, traj.time[:RENDER_FRAMES], traj.qpos, fps=round(1 / RECORD_S))
    )
    return frames / (time.perf_counter() - start)


def measure(params: Params | None = None, duration: float = 45.0) -> Perf:
    """Every figure of ``springworm bench --perf``."""
    params = params or Params()
    scene = build_scene("flat", params)
    model = scene.spec.compile()
    timed = _timed_passes(scene, model, duration)
    traj = timed.traj
    sim_s = float(len(traj.controls) * traj.control_every * scene.params.sim.timestep)
    pipeline_s, bare_s = float(np.median(timed.pipeline)), float(np.median(timed.bare))
    ratios = [p / b for p, b in zip(timed.pipeline, timed.bare, strict=True)]
    profile = profile_replay(model, traj)
    compiled_ms = compile_ms(params)
    process_sim_s, process_wall_s = whole_process(params, duration)
    batch = batch_speed(model, traj)
    ruler = yardstick()
    fps = render_fps(model, traj)
    return {
        "flat_forward": {
            "sim_time_s": sim_s,
            "real_time_factor": sim_s / pipeline_s,
            "whole_process_real_time_factor": process_sim_s / process_wall_s,
            "whole_process_s": process_wall_s,
            "bare_step_real_time_factor": sim_s / bare_s,
            "overhead_ratio": float(np.median(ratios)),
            "overhead_ratio_passes": ratios,
            "bare_replay_identical": all(timed.identical),
            "us_per_step": bare_s / (sim_s / scene.params.sim.timestep) * 1e6,
            "mean_speed_mm_s": timed.summary["mean_speed_mm_s"],
            "profile": profile,
        },
        "batch": batch,
        "yardstick": ruler,
        "compile_ms": compiled_ms,
        "render_fps": fps,
        "render_size": [640, 480],
        "model": model_size(model, params),
    }


def model_size(model: mujoco.MjModel, params: Params) -> ModelSize:
    """The measured model's size and solver options."""
    return {
        "nv": model.nv,
        "ngeom": model.ngeom,
        "timestep": model.opt.timestep,
        "integrator": params.sim.integrator,
        "solver": params.contact.solver,
        "cone": params.contact.cone,
        "segments": params.backbone.segments,
    }
