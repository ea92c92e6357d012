"""Headless rollouts: a controller drives the simulation for a while; the trajectory comes back.

Rendering never happens here: ``sim.render.render_video`` replays a recorded trajectory afterwards.
"""

from __future__ import annotations

import time

from tqdm import tqdm

from springworm_sim.interfaces import Controller
from springworm_sim.scenes import Scene
from springworm_sim.sim.simulation import SETTLE_S, Simulation, Trajectory


def rollout(
    scene: Scene,
    controller: Controller,
    duration: float,
    progress: bool = True,
    seed: int = 0,
    until_finished: bool = False,
) -> Trajectory:
    """Simulate ``duration`` seconds of gait (after a settle with both claws on), in whole
    control periods, as the environment does; with ``until_finished``, stop ``SETTLE_S`` after
    a finite controller (a command stream) ends, ``duration`` being then the most it may take."""
    sim = Simulation(scene, seed, label=f"{scene.name} {controller.name}")
    data, every = sim.data, sim.control_every
    period = every * sim.model.opt.timestep
    start = time.perf_counter()
    bar = tqdm(
        total=None if until_finished else round(SETTLE_S + duration),
        unit="sim s",
        disable=not progress,
        desc=f"{scene.name} {controller.name}",
        leave=False,
    )
    sim.settle()
    shown = 0
    k, periods = 0, max(1, round(duration / period))
    while k < periods:
        cmd = controller(data.time, period, sim.sense())
        sim.apply(cmd.reel_angles, cmd.head_on, cmd.tail_on)
        if until_finished and controller.finished:
            periods = min(periods, k + round(SETTLE_S / period))
        sim.advance(every)
        k += 1
        if int(data.time) > shown:
            bar.update(int(data.time) - shown)
            shown = int(data.time)
    bar.close()
    sim.sense()
    sim.record()  # the final state, which comes after the last sample
    return sim.trajectory(time.perf_counter() - start, controller)
