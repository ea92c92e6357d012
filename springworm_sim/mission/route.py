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
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import NDArray

from springworm_sim.control.phases import ANGLE_RESOLUTION, STRIDE
from springworm_sim.params import ParamError
from springworm_sim.scenes.rpv import VesselLayout

SAMPLE_STEP = 0.005  # m between the points checked along a footprint's outline
SWEEP_STEP = math.radians(5.0)  # heading between the footprints checked through a turn
TURN_STEP_DEG = math.degrees(ANGLE_RESOLUTION)  # turns are whole multiples of the gait's 2 deg
MAX_LEGS = 12  # legs in a route, at most
MAX_LEGS_TRIED = 5000  # candidate legs the planner checks before it gives up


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
        for f in fields(self):
            value, (lo, hi) = getattr(self, f.name), limits[f.name]
            if not lo <= value <= hi:
                raise ParamError(f"route.{f.name}: must be in [{lo:g}, {hi:g}], got {value!r}")

    @property
    def lane(self) -> float:
        """Clearance (m) the centre line needs: half the worm's width and the margin."""
        return self.worm_width / 2 + self.margin

    @property
    def turning(self) -> float:
        """Clearance (m) a point needs for the worm to turn round there whichever way."""
        return math.hypot(self.worm_length, self.worm_width) / 2 + self.margin


@dataclass(frozen=True)
class Leg:
    """A turn on the spot (+ left, degrees), then ``strides`` strides along a geodesic."""

    start: np.ndarray  # (3,) on the head
    heading: np.ndarray  # (3,) unit tangent at the start, after the turn
    turn_deg: float
    strides: int

    @property
    def length(self) -> float:
        return self.strides * STRIDE

    @property
    def end(self) -> np.ndarray:
        """(3,) where the leg ends, on the head."""
        return self._end_pose()[0]

    @property
    def end_heading(self) -> np.ndarray:
        """(3,) unit tangent at the end."""
        return self._end_pose()[1]

    def _end_pose(self) -> tuple[np.ndarray, np.ndarray]:
        points, tangents = _walk(self.start, self.heading, np.array([self.length]))
        return points[0, :], tangents[0, :]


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
            _walk(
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


def clearance(
    layout: VesselLayout, points: np.ndarray, height: float
) -> tuple[np.ndarray, np.ndarray]:
    """Free distance (m) from the worm's column at each point on the head (the segment up the
    normal by ``height``) to the nearest nozzle or weld, or the wall, and which it is (nozzle
    index, -1 the wall)."""
    p = np.asarray(points, float).reshape(-1, 3)[:, :2]
    lean = height * p / layout.head_radius  # the column's top, relative to its foot
    a = p[:, None, :] - layout.axes[None]
    bb = np.sum(lean**2, axis=1)[:, None]
    s = np.clip(-np.sum(a * lean[:, None, :], axis=2) / np.where(bb > 0, bb, 1.0), 0.0, 1.0)
    nozzle = np.linalg.norm(a + s[..., None] * lean[:, None, :], axis=2)
    gaps = np.column_stack(
        [
            nozzle - (layout.nozzle_radius + layout.weld_size),
            layout.wall_radius - np.linalg.norm(p + lean, axis=1),
        ]
    )
    which = np.argmin(gaps, axis=1)
    return gaps[np.arange(len(p)), which], np.where(which == len(layout.axes), -1, which)


def plan_route(layout: VesselLayout, params: RouteParams | None = None) -> Route:
    """The route from the layout's start to the free place nearest the top, between nozzles."""
    params = params or RouteParams()
    step = params.grid_step
    ticks = np.arange(-layout.wall_radius, layout.wall_radius + step / 2, step)
    x, y = np.meshgrid(ticks, ticks, indexing="ij")
    inside = x**2 + y**2 < layout.wall_radius**2
    nodes = np.stack([x, y, layout.head_z(np.where(inside, x, 0), np.where(inside, y, 0))], -1)
    node_clearance = np.where(
        inside,
        clearance(layout, nodes.reshape(-1, 3), params.worm_height)[0].reshape(x.shape),
        -np.inf,
    )
    free = node_clearance >= params.lane
    start = layout.start
    start_node = _grid_node(np.argmin(np.sum((nodes - start) ** 2, axis=-1)), x.shape)
    half = params.worm_length / 2
    problem = _outline_problem(
        layout,
        params,
        "is",
        _footprint(start, layout.surface.forward_at(start), -half, half, params.worm_width / 2),
    )
    if problem is not None:
        raise ParamError(f"route: the worm at the start {problem}")
    turnable = (node_clearance >= params.turning) & (np.hypot(x, y) <= params.top_radius)
    if not turnable.any():
        raise ParamError(
            f"route: nowhere within {params.top_radius * 1e3:.0f} mm of the pole "
            f"has room for the worm to turn round ({params.turning * 1e3:.0f} mm "
            f"clear of every nozzle, weld and the wall)"
        )
    rank = np.hypot(x, y) + 1e-3 * np.linalg.norm(nodes - start, axis=-1)
    goal = _grid_node(np.argmin(np.where(turnable, rank, np.inf)), x.shape)
    if goal == start_node:
        raise ParamError(f"route: the start at {_where(start)} is already the top")
    if not _flood(free, start_node)[goal]:
        raise ParamError(
            f"route: no way from the start to the top (the free place at "
            f"{_where(nodes[goal])}): the gaps between the nozzles on the way are "
            f"narrower than the {2 * params.lane * 1e3:.0f} mm the worm needs"
        )
    factor = 1 + params.centre_weight * np.clip(
        1 - (node_clearance - params.lane) / params.prefer_spare, 0, 1
    )
    path_nodes = np.array(_astar(nodes, free, factor, start_node, goal))
    path = nodes[tuple(path_nodes.T)]
    path[0] = start
    return _simplify(layout, params, path)


def _grid_node(flat_index: np.intp, shape: tuple[int, ...]) -> tuple[int, int]:
    """The (i, j) node of the grid at a flat index."""
    i, j = np.unravel_index(flat_index, shape)
    return int(i), int(j)


def _flood(free: np.ndarray, seed: tuple[int, ...]) -> np.ndarray:
    """Nodes connected to ``seed`` through free nodes (8-connected)."""
    reach = np.zeros_like(free)
    reach[seed] = True
    while True:
        grown = reach.copy()
        grown[1:] |= reach[:-1]
        grown[:-1] |= reach[1:]
        grown[:, 1:] |= grown[:, :-1].copy()
        grown[:, :-1] |= grown[:, 1:].copy()
        grown &= free
        if np.array_equal(grown, reach):
            return reach
        reach = grown


def _astar(
    nodes: np.ndarray,
    free: np.ndarray,
    factor: np.ndarray,
    start: tuple[int, int],
    goal: tuple[int, int],
) -> list[tuple[int, int]]:
    """Cheapest 8-connected path of free nodes; a step costs its chord times the mean factor."""
    target = nodes[goal]
    best = {start: 0.0}
    came: dict[tuple[int, int], tuple[int, int]] = {}
    todo = [(0.0, start)]
    moves = [(di, dj) for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj]
    shape = free.shape
    while todo:
        _, node = heapq.heappop(todo)
        if node == goal:
            path = [node]
            while path[-1] in came:
                path.append(came[path[-1]])
            return path[::-1]
        for di, dj in moves:
            nxt = (node[0] + di, node[1] + dj)
            if not (0 <= nxt[0] < shape[0] and 0 <= nxt[1] < shape[1] and free[nxt]):
                continue
            cost = (
                best[node]
                + float(np.linalg.norm(nodes[nxt] - nodes[node])) * (factor[node] + factor[nxt]) / 2
            )
            if cost < best.get(nxt, math.inf):
                best[nxt], came[nxt] = cost, node
                heapq.heappush(todo, (cost + float(np.linalg.norm(target - nodes[nxt])), nxt))
    raise AssertionError("the goal was chosen among the nodes the start reaches")


def _simplify(layout: VesselLayout, params: RouteParams, path: np.ndarray) -> Route:
    """Depth first, the longest leg first: from each waypoint a valid leg along the A* path
    (module docstring), backing up when no leg goes on from where one ends; the top is reached
    within a stride of the path's end."""
    search = _LegSearch(layout, params, path, clearance(layout, path, params.worm_height)[0])
    legs = search.chain(path[0], layout.surface.forward_at(path[0]), 0, 0)
    if legs is None:
        raise ParamError(
            f"route: no chain of at most {MAX_LEGS} clear straight legs from the "
            f"start to the top; try a smaller margin"
        )
    return Route(tuple(legs))


@dataclass
class _LegSearch:
    """``_simplify``'s search along the A* ``path`` (whose points have ``path_clearance``),
    trying at most ``MAX_LEGS_TRIED`` legs."""

    layout: VesselLayout
    params: RouteParams
    path: np.ndarray
    path_clearance: np.ndarray
    tries_left: int = MAX_LEGS_TRIED

    def chain(self, at: np.ndarray, heading: np.ndarray, i: int, depth: int) -> list[Leg] | None:
        """Legs from ``at`` (heading ``heading``, near path point ``i``) to the top, or None;
        ``depth`` legs come before them."""
        if depth == MAX_LEGS:
            return None
        top = self.path[-1]
        for j, leg in self._candidates(at, heading, i):
            if not self._clear(leg, heading, i, j):
                continue
            if np.linalg.norm(leg.end - top) <= STRIDE:
                return [leg]
            rest = self.chain(leg.end, leg.end_heading, j, depth + 1)
            if rest is not None:
                return [leg, *rest]
        return None

    def _candidates(self, at: np.ndarray, heading: np.ndarray, i: int) -> Iterator[tuple[int, Leg]]:
        """The legs to try from path point ``i``, to each later point, the farthest first; to
        all but the path's end also with a stride less and a stride more."""
        last = len(self.path) - 1
        for j in range(last, i, -1):
            for extra in (0,) if j == last else (0, -1, 1):
                leg = _leg_to(at, heading, self.path[j], extra)
                if leg is not None:
                    yield j, leg

    def _clear(self, leg: Leg, heading: np.ndarray, i: int, j: int) -> bool:
        """Whether the leg, replacing the path from point ``i`` to ``j``, keeps its clearance
        (within ``corridor_tolerance`` of the path's) and its turn and footprint are clear."""
        self.tries_left -= 1
        if self.tries_left < 0:
            raise ParamError(
                f"route: no chain of clear straight legs found after "
                f"{MAX_LEGS_TRIED} tries; try a smaller margin"
            )
        least = self.path_clearance[i : j + 1].min() - self.params.corridor_tolerance
        return (
            _centreline_clearance(self.layout, self.params, leg) >= least
            and _leg_problem(self.layout, self.params, leg, heading) is None
        )


def read_route(
    lines: Iterable[str], layout: VesselLayout, params: RouteParams | None = None
) -> Route:
    """A hand-made route: waypoints after the start, ``polar_deg azimuth_deg`` a line."""
    params = params or RouteParams()
    at, heading = layout.start, layout.surface.forward_at(layout.start)
    legs: list[Leg] = []
    for lineno, raw in enumerate(lines, start=1):
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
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
        target = layout.head_radius * np.array(
            [
                math.sin(polar) * math.cos(azimuth),
                math.sin(polar) * math.sin(azimuth),
                math.cos(polar),
            ]
        )
        leg = _leg_to(at, heading, target)
        if leg is None:
            raise ParamError(
                f"route line {lineno}: waypoint is less than half a stride "
                f"({STRIDE / 2 * 1e3:.0f} mm) from the previous one"
            )
        problem = _leg_problem(layout, params, leg, heading)
        if problem is not None:
            raise ParamError(f"route line {lineno}: the leg there {problem}")
        legs.append(leg)
        at, heading = leg.end, leg.end_heading
    if not legs:
        raise ParamError("route: no waypoints")
    return Route(tuple(legs))


def _leg_to(at: np.ndarray, heading: np.ndarray, target: np.ndarray, extra: int = 0) -> Leg | None:
    """The quantised leg towards ``target``: the turn in 2 degree steps, then the rounded
    number of strides plus ``extra``; None if that is not at least one."""
    normal = at / np.linalg.norm(at)
    direction, distance = _towards(at, target)
    turn = math.degrees(math.atan2(normal @ np.cross(heading, direction), heading @ direction))
    turn = TURN_STEP_DEG * round(turn / TURN_STEP_DEG) + 0.0
    strides = round(distance / STRIDE) + extra
    if strides < 1:
        return None
    return Leg(at, _rotate(heading, normal, math.radians(turn)), turn, strides)


def _leg_problem(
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
            _footprint(leg.start, _rotate(heading, normal, a), -half, half, params.worm_width / 2),
        )
        for a in sweep
    ]
    checks.append(
        (
            "passes",
            _footprint(leg.start, leg.heading, -half, leg.length + half, params.worm_width / 2),
        )
    )
    return next(
        (
            p
            for verb, points in checks
            if (p := _outline_problem(layout, params, verb, points)) is not None
        ),
        None,
    )


def _outline_problem(
    layout: VesselLayout, params: RouteParams, verb: str, points: np.ndarray
) -> str | None:
    """Why points of the worm's outline are too close to a nozzle, weld or the wall, or None."""
    gap, which = clearance(layout, points, params.worm_height)
    k = np.argmin(gap)
    if gap[k] >= params.margin:
        return None
    return (
        f"{verb} {max(gap[k], 0) * 1e3:.0f} mm from {_obstacle(layout, which[k])} at "
        f"{_where(points[k])}; the worm's outline needs {params.margin * 1e3:.0f} mm"
    )


def _centreline_clearance(layout: VesselLayout, params: RouteParams, leg: Leg) -> float:
    """Least clearance (m) of the leg's centre line."""
    s = np.linspace(0, leg.length, max(2, math.ceil(leg.length / SAMPLE_STEP) + 1))
    return float(
        clearance(layout, _walk(leg.start, leg.heading, s)[0], params.worm_height)[0].min()
    )


def _footprint(
    at: np.ndarray, heading: np.ndarray, s0: float, s1: float, half_width: float
) -> NDArray[np.float64]:
    """Points on the outline and centre line of the worm's rectangle sliding along the
    geodesic from ``at`` (heading ``heading``), its centre from arc ``s0`` to ``s1``."""
    s = np.linspace(s0, s1, max(2, math.ceil((s1 - s0) / SAMPLE_STEP) + 1))
    centre, tangent = _walk(at, heading, s)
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


def _walk(at: np.ndarray, heading: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points (n, 3) and unit tangents at arc lengths ``s`` along the geodesic from ``at``."""
    radius = np.linalg.norm(at)
    a = np.asarray(s)[:, None] / radius
    normal = at / radius
    return (
        radius * (np.cos(a) * normal + np.sin(a) * heading),
        -np.sin(a) * normal + np.cos(a) * heading,
    )


def _towards(at: np.ndarray, target: np.ndarray) -> tuple[np.ndarray, float]:
    """Unit tangent at ``at`` of the geodesic to ``target``, and its length (m)."""
    n, m = at / np.linalg.norm(at), target / np.linalg.norm(target)
    t = m - (m @ n) * n
    return t / np.linalg.norm(t), float(np.linalg.norm(at) * np.arccos(np.clip(n @ m, -1, 1)))


def _rotate(
    heading: NDArray[np.float64], normal: NDArray[np.float64], angle: float
) -> NDArray[np.float64]:
    """``heading`` turned by ``angle`` (rad, + left) about the surface normal."""
    return math.cos(angle) * heading + math.sin(angle) * np.cross(normal, heading)


def _obstacle(layout: VesselLayout, which: int) -> str:
    return "the wall" if which < 0 else layout.nozzle_names[which]


def _where(p: np.ndarray) -> str:
    """A point on the head as 'polar, azimuth' in degrees."""
    polar = math.degrees(math.acos(np.clip(p[2] / np.linalg.norm(p), -1, 1)))
    return f"({polar:.1f}, {math.degrees(math.atan2(p[1], p[0])):.1f}) deg"
