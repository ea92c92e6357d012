"""How much room the worm has on the head: the room it needs (``RouteParams``), the free
distance from its column to the nozzles, welds and wall, and why a leg or an outline lacks it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from springworm_sim.mission.geodesic import SAMPLE_STEP, footprint, rotate, walk, where
from springworm_sim.mission.leg import Leg
from springworm_sim.params.fields import check_ranges
from springworm_sim.scenes.vessel import VesselLayout

SWEEP_STEP = math.radians(5.0)  # heading between the footprints checked through a turn


@dataclass(frozen=True)
class RouteParams:
    """How much room the worm needs and how the planner searches (m)."""

    margin: float = 0.02  # beyond the worm's outline: gait wander, turn pivot, a 2 deg error
    worm_length: float = 0.206  # article: overall size 206 x 65 x 75 mm
    worm_width: float = 0.065
    worm_height: float = 0.075
    grid_step: float = 0.01  # A* grid: fine against the 47 mm a lattice corridor has to spare
    centre_weight: float = 2.0  # extra cost factor at the clearance limit, fading out ...
    prefer_spare: float = 0.04  # ... at this much spare clearance: keeps mid-gap
    corridor_tolerance: float = 0.01  # how much closer to a nozzle a leg may pass than the A*
    # path it replaces, which keeps mid-gap
    top_radius: float = 0.25  # how far from the pole the top may be: on the article's lattice
    # the crossing next to the pole's nozzle is 214 mm away

    def __post_init__(self) -> None:
        limits = {
            "margin": (0.0, 0.2),
            "worm_length": (0.05, 0.5),
            "worm_width": (0.02, 0.2),
            "worm_height": (0.0, 0.2),
            "grid_step": (0.002, 0.05),
            "centre_weight": (0.0, 100.0),
            "prefer_spare": (0.001, 0.5),
            "corridor_tolerance": (0.0, 0.2),
            "top_radius": (0.0, 2.0),
        }
        check_ranges(self, "route", limits)

    @property
    def lane(self) -> float:
        """Clearance (m) the centre line needs: half the worm's width and the margin."""
        return self.worm_width / 2 + self.margin

    @property
    def turning(self) -> float:
        """Clearance (m) a point needs for the worm to turn round there whichever way."""
        return math.hypot(self.worm_length, self.worm_width) / 2 + self.margin


def clearance(
    layout: VesselLayout, points: np.ndarray, height: float
) -> tuple[np.ndarray, np.ndarray]:
    """Free distance (m) from the worm's column at each point on the head (the segment up the
    normal by ``height``) to the nearest nozzle or weld, the wall or the entry fixture's deck,
    and which it is (nozzle index, -1 the wall, -2 the deck)."""
    p = np.asarray(points, float).reshape(-1, 3)[:, :2]
    lean = height * p / layout.head_radius  # the column's top, relative to its foot
    a = p[:, None, :] - layout.axes[None]
    bb = np.sum(lean**2, axis=1)[:, None]
    s = np.clip(-np.sum(a * lean[:, None, :], axis=2) / np.where(bb > 0, bb, 1.0), 0.0, 1.0)
    nozzle = np.linalg.norm(a + s[..., None] * lean[:, None, :], axis=2)
    deck = np.minimum(layout.port.deck_gap(p), layout.port.deck_gap(p + lean))
    gaps = np.column_stack(
        [
            nozzle - (layout.nozzle_radius + layout.weld_size),
            layout.wall_radius - np.linalg.norm(p + lean, axis=1),
            deck,
        ]
    )
    which = np.argmin(gaps, axis=1)
    return gaps[np.arange(len(p)), which], np.where(
        which >= len(layout.axes), len(layout.axes) - which - 1, which
    )


def leg_problem(
    layout: VesselLayout, params: RouteParams, leg: Leg, heading: np.ndarray
) -> str | None:
    """Why the leg is not clear (its turn sweep from ``heading`` or its footprint), or None."""
    half = params.worm_length / 2
    normal = leg.start / np.linalg.norm(leg.start)
    sweep = np.linspace(
        0,
        math.radians(leg.turn_deg),
        max(2, math.ceil(abs(math.radians(leg.turn_deg)) / SWEEP_STEP) + 1),
    )
    checks = [
        (
            "turns",
            footprint(leg.start, rotate(heading, normal, a), -half, half, params.worm_width / 2),
        )
        for a in sweep
    ]
    checks.append(
        (
            "passes",
            footprint(leg.start, leg.heading, -half, leg.length + half, params.worm_width / 2),
        )
    )
    return next(
        (
            p
            for verb, points in checks
            if (p := outline_problem(layout, params, verb, points)) is not None
        ),
        None,
    )


def outline_problem(
    layout: VesselLayout, params: RouteParams, verb: str, points: np.ndarray
) -> str | None:
    """Why points of the worm's outline are too close to a nozzle, weld or the wall, or None."""
    gap, which = clearance(layout, points, params.worm_height)
    k = np.argmin(gap)
    if gap[k] >= params.margin:
        return None
    return (
        f"{verb} {max(gap[k], 0) * 1e3:.0f} mm from {_obstacle(layout, which[k])} at "
        f"{where(points[k])}; the worm's outline needs {params.margin * 1e3:.0f} mm"
    )


def centreline_clearance(layout: VesselLayout, params: RouteParams, leg: Leg) -> float:
    """Least clearance (m) of the leg's centre line."""
    s = np.linspace(0, leg.length, max(2, math.ceil(leg.length / SAMPLE_STEP) + 1))
    return float(clearance(layout, walk(leg.start, leg.heading, s)[0], params.worm_height)[0].min())


def _obstacle(layout: VesselLayout, which: int) -> str:
    if which < 0:
        return "the wall" if which == -1 else "the entry fixture's deck"
    return layout.nozzle_names[which]
