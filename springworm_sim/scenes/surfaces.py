"""The surfaces a worm moves on, as the metrics see them: local frames and distance along each.

Pure geometry in numpy: a scene gives one with its world (``Scene.surface``), and the metrics
measure heading, advance and slip along it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


class Surface:
    """The surface the worm moves on, for metrics: local frames and distance along it.

    ``forward_at(p)`` is the gait's forward direction at a point (unit, tangent), ``normal(p)``
    points away from the surface towards the worm; ``left = normal x forward``; each takes one
    point (3,) or many (..., 3). ``advance`` measures how far the worm went along the surface
    between two points.
    """

    def normal(self, p: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def forward_at(self, p: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def height(self, points: np.ndarray) -> np.ndarray:
        """Distance (m) of points (..., 3) above the surface."""
        raise NotImplementedError

    def advance(self, p0: np.ndarray, p1: np.ndarray, direction: str) -> float:
        """Distance (m) along the surface from p0 to p1 in ``direction`` (forward, backward,
        left, right, as seen from the start's frame)."""
        raise NotImplementedError

    def left(self, p: np.ndarray) -> np.ndarray:
        return np.cross(self.normal(p), self.forward_at(p))


def _unit(v: np.ndarray) -> np.ndarray:
    """Vectors (..., 3) scaled to unit length."""
    unit: np.ndarray = v / np.linalg.norm(v, axis=-1, keepdims=True)
    return unit


@dataclass(frozen=True)
class Plane(Surface):
    """A plane through ``origin``; forward is the fixed direction ``forward``."""

    origin: np.ndarray
    plane_normal: np.ndarray
    forward: np.ndarray

    def normal(self, p: np.ndarray) -> np.ndarray:
        return self.plane_normal

    def forward_at(self, p: np.ndarray) -> np.ndarray:
        return self.forward

    def height(self, points: np.ndarray) -> np.ndarray:
        above: np.ndarray = (np.asarray(points) - self.origin) @ self.plane_normal
        return above

    def advance(self, p0: np.ndarray, p1: np.ndarray, direction: str) -> float:
        sideways, sign = {
            "forward": (False, 1.0),
            "backward": (False, -1.0),
            "left": (True, 1.0),
            "right": (True, -1.0),
        }[direction]
        return float(sign * ((p1 - p0) @ (self.left(p0) if sideways else self.forward)))


@dataclass(frozen=True)
class Terrace(Plane):
    """A plane that rises by ``rise`` beyond ``edge`` (m along ``forward``): a step's top is
    surface too, so a worm standing on it has not fallen."""

    edge: float = 0.0
    rise: float = 0.0

    def height(self, points: np.ndarray) -> np.ndarray:
        """Distance to the steel: above the top beyond the edge; before it, the nearer of the
        floor and the step (a claw seated on the top with its centre just short of the edge
        is on the surface, not ``rise`` above the floor)."""
        offset = np.asarray(points) - self.origin
        up, along = offset @ self.plane_normal, offset @ self.forward
        to_step = np.hypot(self.edge - along, np.maximum(up - self.rise, 0.0))
        above: np.ndarray = np.where(along > self.edge, up - self.rise, np.minimum(up, to_step))
        return above


@dataclass(frozen=True)
class VerticalCylinder(Surface):
    """The outside of a vertical cylinder (axis along z through ``centre``); forward is up."""

    centre: np.ndarray
    radius: float

    def normal(self, p: np.ndarray) -> np.ndarray:
        r = (np.asarray(p, float) - self.centre) * np.array([1.0, 1.0, 0.0])
        return _unit(r)

    def forward_at(self, p: np.ndarray) -> np.ndarray:
        return np.array([0.0, 0.0, 1.0])

    def height(self, points: np.ndarray) -> np.ndarray:
        r = (np.asarray(points) - self.centre)[..., :2]
        above: np.ndarray = np.linalg.norm(r, axis=-1) - self.radius
        return above

    def advance(self, p0: np.ndarray, p1: np.ndarray, direction: str) -> float:
        if direction in ("forward", "backward"):
            return float((p1[2] - p0[2]) * (1 if direction == "forward" else -1))
        a0 = np.arctan2(*(p0 - self.centre)[1::-1])
        a1 = np.arctan2(*(p1 - self.centre)[1::-1])
        # Seen from outside with its head up, the worm's left (normal x up) is -angle.
        arc = -float(np.angle(np.exp(1j * (a1 - a0)))) * self.radius
        return arc if direction == "left" else -arc


@dataclass(frozen=True)
class Sphere(Surface):
    """The outside of a sphere; forward is up its surface, towards the top (the pole)."""

    centre: np.ndarray
    radius: float

    def normal(self, p: np.ndarray) -> np.ndarray:
        return _unit(np.asarray(p, float) - self.centre)

    def forward_at(self, p: np.ndarray) -> np.ndarray:
        n = self.normal(p)
        t = np.array([0.0, 0.0, 1.0]) - n[..., 2:] * n  # z less its normal part
        return _unit(t)

    def height(self, points: np.ndarray) -> np.ndarray:
        above: np.ndarray = np.linalg.norm(np.asarray(points) - self.centre, axis=-1) - self.radius
        return above

    def advance(self, p0: np.ndarray, p1: np.ndarray, direction: str) -> float:
        n0, n1 = self.normal(p0), self.normal(p1)
        if direction in ("forward", "backward"):
            polar0, polar1 = np.arccos(np.clip(n0[2], -1, 1)), np.arccos(np.clip(n1[2], -1, 1))
            up = (polar0 - polar1) * self.radius
            return float(up if direction == "forward" else -up)
        # Sideways: the geodesic step projected on the start's left direction.
        step = np.arccos(np.clip(n0 @ n1, -1, 1)) * self.radius
        chord = n1 - n0
        norm = np.linalg.norm(chord)
        side = 0.0 if norm == 0 else float(step * (chord / norm) @ self.left(p0))
        return side if direction == "left" else -side


@dataclass(frozen=True)
class Decked(Surface):
    """A sphere with a level deck laid into it along a horizontal line from outside: on the
    deck (at least ``shelf_end`` out from the vertical axis along ``-inward``, within
    ``half_width`` of that line) the plane z = ``deck_z``, forward along ``inward``; elsewhere
    the sphere, forward up towards its top. Along the way the distance is the deck's length
    and then the sphere's arc from where the deck meets it."""

    sphere: Sphere
    deck_z: float
    inward: np.ndarray  # horizontal unit vector, towards the axis
    shelf_end: float
    half_width: float

    def _on_deck(self, p: np.ndarray) -> np.ndarray:
        p = np.asarray(p, float)
        out = -(p[..., :2] @ self.inward[:2])
        across = p[..., 0] * self.inward[1] - p[..., 1] * self.inward[0]
        on: np.ndarray = (out >= self.shelf_end) & (np.abs(across) <= self.half_width)
        return on

    def normal(self, p: np.ndarray) -> np.ndarray:
        up = np.broadcast_to([0.0, 0.0, 1.0], np.shape(p))
        return np.where(self._on_deck(p)[..., None], up, self.sphere.normal(p))

    def forward_at(self, p: np.ndarray) -> np.ndarray:
        inward = np.broadcast_to(self.inward, np.shape(p))
        return np.where(self._on_deck(p)[..., None], inward, self.sphere.forward_at(p))

    def height(self, points: np.ndarray) -> np.ndarray:
        points = np.asarray(points, float)
        above: np.ndarray = np.where(
            self._on_deck(points), points[..., 2] - self.deck_z, self.sphere.height(points)
        )
        return above

    def along(self, p: np.ndarray) -> float:
        """Distance (m) along the way in from where the deck meets the sphere to point p."""
        p = np.asarray(p, float)
        if self._on_deck(p):
            return float(self.shelf_end + p[:2] @ self.inward[:2])
        polar = math.acos(min(1.0, p[2] / float(np.linalg.norm(p - self.sphere.centre))))
        return (math.asin(self.shelf_end / self.sphere.radius) - polar) * self.sphere.radius

    def advance(self, p0: np.ndarray, p1: np.ndarray, direction: str) -> float:
        if direction not in ("forward", "backward"):
            return self.sphere.advance(p0, p1, direction)
        ahead = self.along(p1) - self.along(p0)
        return ahead if direction == "forward" else -ahead
