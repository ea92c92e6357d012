"""Walking on the head's sphere: points along a geodesic, the way to a point, a turn on the spot,
the worm's footprint sliding along a geodesic, and a point named by its polar and azimuth."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

SAMPLE_STEP = 0.005  # m between the points checked along a footprint's outline


def walk(at: np.ndarray, heading: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points (n, 3) and unit tangents at arc lengths ``s`` along the geodesic from ``at``."""
    radius = np.linalg.norm(at)
    a = np.asarray(s)[:, None] / radius
    normal = at / radius
    return (
        radius * (np.cos(a) * normal + np.sin(a) * heading),
        -np.sin(a) * normal + np.cos(a) * heading,
    )


def towards(at: np.ndarray, target: np.ndarray) -> tuple[np.ndarray, float]:
    """Unit tangent at ``at`` of the geodesic to ``target``, and its length (m)."""
    n, m = at / np.linalg.norm(at), target / np.linalg.norm(target)
    t = m - (m @ n) * n
    return t / np.linalg.norm(t), float(np.linalg.norm(at) * np.arccos(np.clip(n @ m, -1, 1)))


def rotate(
    heading: NDArray[np.float64], normal: NDArray[np.float64], angle: float
) -> NDArray[np.float64]:
    """``heading`` turned by ``angle`` (rad, + left) about the surface normal."""
    return math.cos(angle) * heading + math.sin(angle) * np.cross(normal, heading)


def footprint(
    at: np.ndarray, heading: np.ndarray, s0: float, s1: float, half_width: float
) -> NDArray[np.float64]:
    """Points on the outline and centre line of the worm's rectangle sliding along the
    geodesic from ``at`` (heading ``heading``), its centre from arc ``s0`` to ``s1``."""
    s = np.linspace(s0, s1, max(2, math.ceil((s1 - s0) / SAMPLE_STEP) + 1))
    centre, tangent = walk(at, heading, s)
    left = np.cross(centre / np.linalg.norm(at), tangent)
    across = np.linspace(-half_width, half_width, max(2, math.ceil(2 * half_width / SAMPLE_STEP)))
    points = np.concatenate(
        [centre + w * left for w in (-half_width, 0.0, half_width)]
        + [centre[k] + across[:, None] * left[k] for k in (0, -1)]
    )
    on_head: NDArray[np.float64] = (
        np.linalg.norm(at) * points / np.linalg.norm(points, axis=1, keepdims=True)
    )
    return on_head


def where(p: np.ndarray) -> str:
    """A point on the head as 'polar, azimuth' in degrees."""
    polar = math.degrees(math.acos(np.clip(p[2] / np.linalg.norm(p), -1, 1)))
    return f"({polar:.1f}, {math.degrees(math.atan2(p[1], p[0])):.1f}) deg"
