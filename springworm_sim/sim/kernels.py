"""The Warp kernels of the batched plant (``sim.worlds``): the robot's hardware interface for
every world at once, on the device. Typed for Warp's compiler, not for mypy (pyproject.toml).
"""

from __future__ import annotations

import warp as wp


@wp.kernel
def sense_kernel(
    nacon: wp.array(dtype=int),
    worldid: wp.array(dtype=int),
    geom: wp.array(dtype=wp.vec2i),
    dist: wp.array(dtype=float),
    slot: wp.array(dtype=int),
    face: wp.array(dtype=float),
    gap: wp.array2d(dtype=float),
    air: wp.array2d(dtype=float),
) -> None:
    """Each contact's gap into its magnet's slot (the spare slot past the magnets for a
    contact that touches no pad), by an atomic minimum: ``Plant.sense`` on the device."""
    i = wp.tid()
    if i < nacon[0]:
        g = geom[i]
        w = worldid[i]
        s = wp.min(slot[g[0]], slot[g[1]])  # a contact touches at most one pad
        wp.atomic_min(gap, w, s, dist[i])
        wp.atomic_min(air, w, s, wp.max(dist[i], 0.0) + face[g[0]] + face[g[1]])


@wp.kernel
def reel_kernel(
    target: wp.array2d(dtype=float),
    last: wp.array2d(dtype=float),
    low: wp.array(dtype=float),
    high: wp.array(dtype=float),
    max_turn: float,
    actuator: wp.array(dtype=int),
    ctrl: wp.array2d(dtype=float),
) -> None:
    """Each reel's target held to 85 rpm from its last one and to its travel."""
    w, k = wp.tid()
    step = wp.clamp(target[w, k], last[w, k] - max_turn, last[w, k] + max_turn)
    angle = wp.clamp(step, low[k], high[k])
    last[w, k] = angle
    ctrl[w, actuator[k]] = angle


@wp.kernel
def magnet_kernel(
    on: wp.array2d(dtype=float),
    air: wp.array2d(dtype=float),
    actuator: wp.array(dtype=int),
    slot: wp.array(dtype=int),
    law: int,
    scale: float,
    ctrl: wp.array2d(dtype=float),
) -> None:
    """Each magnet actuator's control: its claw's switch, times ``Claws.pull_at`` at its
    magnet's air gap where the law is applied here (one gap band)."""
    w, j = wp.tid()
    s = slot[j]
    pull = 1.0
    if law != 0:
        x = 1.0 + air[w, s] / scale
        pull = 1.0 / (x * x)
    ctrl[w, actuator[j]] = on[w, s // 5] * pull
