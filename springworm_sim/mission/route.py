"""The route on the closure head: start -> top -> start between the nozzles, as commands.

The head is a sphere centred at the origin and the nozzles are vertical, so in the chart of the
head seen from above (x, y) every nozzle with its weld is exactly a disc. The planner:

1. marks the nodes of a ``grid_step`` grid over the wall's disc where the worm's centre line
   keeps ``worm_width / 2 + margin`` from every nozzle, weld and the wall; the worm is
   ``worm_height`` tall and stands on the tilted head, so its top leans outwards: clearances are
   measured from the whole column above each point, not only its foot;
2. takes as the top the node nearest the pole where the worm can turn round whichever way (a
   disc of its half-diagonal plus the margin is clear: next to the pole's nozzle, a lattice
   crossing); it must be within ``top_radius`` of the pole and reachable from the start;
3. finds the shortest path there by A* on 8-connected nodes, each step's cost its length on the
   head, raised near the clearance limit so the path keeps to the middle of the gaps;
4. simplifies the path into a few straight legs (geodesics), greedily the longest first: a leg
   is a turn in whole multiples of the gait's 2 degree resolution, then a whole number of
   34 mm strides (so the planned legs are exactly what the commands say), whose centre line
   passes no more than ``corridor_tolerance`` closer to a nozzle than the A* path it replaces
   did, whose turn sweep and whose sliding footprint (the
   worm's rectangle, ``worm_length`` by ``worm_width``, from the leg's start to its end) keep the
   margin, and, except the last, that ends where the worm can turn round.

The return retraces the legs backwards with ``backward N`` and the opposite turns at the same
waypoints: the body passes exactly where it passed going up, every turn happens where one was
already checked, and it needs no turn round at the top, where the pole's nozzle leaves the
least room. The worm ends at the start, heading up as it began.

A route can also be given by hand: a text file of waypoints after the start, one
``polar_deg azimuth_deg`` a line (degrees from the pole, and about z from +x), ``#`` comments;
the last waypoint is the top. Each leg is quantised and checked as the planner's are.

The pieces, one module each: ``geodesic`` (walking on the sphere), ``leg`` (a quantised leg),
``room`` (the room the worm needs and has), ``grid`` (steps 1 to 3), ``simplify`` (step 4).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from springworm_sim.control.phases import STRIDE
from springworm_sim.mission.geodesic import SAMPLE_STEP, footprint, walk
from springworm_sim.mission.grid import grid_path
from springworm_sim.mission.leg import Leg, leg_to
from springworm_sim.mission.room import RouteParams, leg_problem, outline_problem
from springworm_sim.mission.simplify import simplify
from springworm_sim.params import ParamError
from springworm_sim.scenes.vessel import VesselLayout

# Leg and RouteParams live in their own modules now; they stay importable from here.
__all__ = ["Leg", "Route", "RouteParams", "plan_route", "read_route"]


@dataclass(frozen=True)
class Route:
    """The legs from the start to the top; the return retraces them backwards."""

    legs: tuple[Leg, ...]

    @property
    def waypoints(self) -> np.ndarray:
        """(m + 1, 3) the start and each leg's end; the last is the top."""
        return np.array([self.legs[0].start, *(leg.end for leg in self.legs)])

    @property
    def top(self) -> np.ndarray:
        return self.legs[-1].end

    @property
    def length(self) -> float:
        """Centre-line length (m) of the round trip."""
        return 2 * sum(leg.length for leg in self.legs)

    def centreline(self, step: float = SAMPLE_STEP) -> np.ndarray:
        """(n, 3) points every ``step`` or less along the way up (the return retraces them)."""
        parts = [
            walk(
                leg.start,
                leg.heading,
                np.linspace(0, leg.length, max(2, math.ceil(leg.length / step) + 1)),
            )[0]
            for leg in self.legs
        ]
        return np.concatenate(parts)

    def commands(self) -> list[str]:
        """The remote-control stream: up the legs, back down them backwards."""
        up: list[str] = []
        down: list[str] = []
        for leg in self.legs:
            turn = [f"turn {leg.turn_deg:g}"] if leg.turn_deg else []
            up += [*turn, f"forward {leg.strides}"]
            down = [f"backward {leg.strides}", *(f"turn {-leg.turn_deg:g}" for _ in turn), *down]
        return up + down


def plan_route(layout: VesselLayout, params: RouteParams | None = None) -> Route:
    """The route from the layout's start to the free place nearest the top, between nozzles."""
    params = params or RouteParams()
    start = layout.inside
    half = params.worm_length / 2
    problem = outline_problem(
        layout,
        params,
        "is",
        footprint(start, layout.surface.forward_at(start), -half, half, params.worm_width / 2),
    )
    if problem is not None:
        raise ParamError(f"route: the worm at the start {problem}")
    return Route(simplify(layout, params, grid_path(layout, params)))


def read_route(
    lines: Iterable[str], layout: VesselLayout, params: RouteParams | None = None
) -> Route:
    """A hand-made route: waypoints after the start, ``polar_deg azimuth_deg`` a line."""
    params = params or RouteParams()
    at, heading = layout.inside, layout.surface.forward_at(layout.inside)
    legs: list[Leg] = []
    for lineno, raw in enumerate(lines, start=1):
        target = _waypoint(raw, lineno, layout)
        if target is None:
            continue
        leg = leg_to(at, heading, target)
        if leg is None:
            raise ParamError(
                f"route line {lineno}: waypoint is less than half a stride "
                f"({STRIDE / 2 * 1e3:.0f} mm) from the previous one"
            )
        problem = leg_problem(layout, params, leg, heading)
        if problem is not None:
            raise ParamError(f"route line {lineno}: the leg there {problem}")
        legs.append(leg)
        at, heading = leg.end, leg.end_heading
    if not legs:
        raise ParamError("route: no waypoints")
    return Route(tuple(legs))


def _waypoint(raw: str, lineno: int, layout: VesselLayout) -> NDArray[np.float64] | None:
    """The point on the head a route file's line names, or None for a blank or comment line."""
    words = raw.split("#", 1)[0].split()
    if not words:
        return None
    if len(words) != 2:
        raise ParamError(
            f"route line {lineno}: expected 'polar_deg azimuth_deg', got {raw.strip()!r}"
        )
    try:
        polar, azimuth = (math.radians(float(w)) for w in words)
    except ValueError:
        raise ParamError(
            f"route line {lineno}: expected two numbers in degrees, got {raw.strip()!r}"
        ) from None
    if not (0 <= polar < layout.wall_polar and math.isfinite(azimuth)):
        raise ParamError(
            f"route line {lineno}: expected a polar angle in [0, "
            f"{math.degrees(layout.wall_polar):.1f}) degrees (inside the wall) "
            f"and a finite azimuth, got {raw.strip()!r}"
        )
    point: NDArray[np.float64] = layout.head_radius * np.array(
        [
            math.sin(polar) * math.cos(azimuth),
            math.sin(polar) * math.sin(azimuth),
            math.cos(polar),
        ]
    )
    return point
