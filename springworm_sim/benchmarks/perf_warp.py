"""Throughput of the batched MuJoCo Warp backend (``springworm bench --perf --backend warp``):
N worlds of the flat crawl's model stepped together under the forward gait's commands, for each
N asked, timed after a settle that also compiles the kernels (and, on a GPU, captures the
control period's CUDA graph). Figures are aggregates over the worlds.

The commands are the forward gait's as it drives seed 0 in C MuJoCo (``gait_commands``), played
open loop to worlds started from seeds 0..N-1; each world's advance is reported beside C's, so
that a fast number cannot hide worlds that do not crawl.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import TypedDict

import numpy as np

from springworm_sim.params import Params
from springworm_sim.runner.batched import gait_commands
from springworm_sim.scenes import build_scene
from springworm_sim.sim.worlds import Worlds, warp_device

X = np.array([1.0, 0.0, 0.0])  # the flat crawl's forward


class WarpPoint(TypedDict):
    """The figures for one number of worlds."""

    worlds: int
    steps_per_s: float  # physics steps a second, all worlds together
    real_time_factor: float  # simulated s a wall s, all worlds together
    us_per_step: float  # wall time of one batched step (every world)
    sim_time_s: float  # simulated s each world ran, timed
    wall_s: float
    settle_wall_s: float  # the untimed settle, with compilation and capture
    distance_mm_mean: float  # each world's advance along x over the timed span
    distance_mm_min: float
    distance_mm_max: float


class WarpPerf(WarpPoint):
    """``perf.warp``: the figures for the largest N, the curve over every N asked, the device,
    and C MuJoCo's advance on the same commands."""

    device: str
    c_distance_mm: float
    curve: list[WarpPoint]


def measure_point(
    params: Params, n: int, commands: np.ndarray, device: str | None = None
) -> WarpPoint:
    """Step ``n`` worlds through ``commands`` (periods, 6), after their settle, timed."""
    scene = build_scene("flat", params)
    start = time.perf_counter()
    worlds = Worlds(scene, n, range(n), device=device)
    settle_s = time.perf_counter() - start
    before = worlds.observe().plates.mean(axis=1)
    start = time.perf_counter()
    for row in commands:
        worlds.step(row[:4], row[4:] >= 0.5)
    after = worlds.observe().plates.mean(axis=1)  # waits for the device
    wall = time.perf_counter() - start
    worlds.check()
    steps = len(commands) * worlds.control_every
    distance = (after - before) @ X * 1e3
    return {
        "worlds": n,
        "steps_per_s": n * steps / wall,
        "real_time_factor": n * steps * worlds.dt / wall,
        "us_per_step": wall / steps * 1e6,
        "sim_time_s": steps * worlds.dt,
        "wall_s": wall,
        "settle_wall_s": settle_s,
        "distance_mm_mean": float(distance.mean()),
        "distance_mm_min": float(distance.min()),
        "distance_mm_max": float(distance.max()),
    }


def measure(
    params: Params | None,
    worlds: Sequence[int],
    duration: float,
    device: str | None = None,
    progress: Callable[[WarpPoint], None] | None = None,
) -> WarpPerf:
    """``measure_point`` for each of ``worlds``, ``duration`` simulated s each after the
    settle."""
    params = params or Params()
    name = warp_device(device)
    periods = max(1, round(duration / 0.005))
    commands, c_advance = gait_commands("flat", "forward", periods, params)
    curve = []
    for n in worlds:
        curve.append(measure_point(params, n, commands, name))
        if progress:
            progress(curve[-1])
    top = max(curve, key=lambda p: p["worlds"])
    return {**top, "device": name, "c_distance_mm": c_advance * 1e3, "curve": curve}


def warp_table(perf: WarpPerf) -> str:
    """The curve as lines of text."""
    head = f"MuJoCo Warp on {perf['device']}: the flat crawl, {perf['sim_time_s']:g} s a world"
    rows = [
        f"{p['worlds']:>6} worlds  {p['steps_per_s']:>10.0f} steps/s  "
        f"{p['real_time_factor']:>8.2f}x real time  {p['distance_mm_mean']:6.2f} mm"
        for p in perf["curve"]
    ]
    return "\n".join(
        [head, *rows, f"C MuJoCo on the same commands: {perf['c_distance_mm']:.2f} mm"]
    )


__all__ = ["WarpPerf", "WarpPoint", "measure", "measure_point", "warp_table"]
