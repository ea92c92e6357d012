"""The way up as a path of grid nodes: A* over the nodes of the head seen from above where the
worm's centre line keeps its lane clear, to the top (steps 1 to 3 of ``route``'s docstring)."""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from springworm_sim.mission.geodesic import where
from springworm_sim.mission.room import RouteParams, clearance
from springworm_sim.params import ParamError
from springworm_sim.scenes.vessel import VesselLayout


@dataclass(frozen=True)
class _Grid:
    """The ``grid_step`` grid over the wall's disc: x and y of each node, the node on the head
    (outside the wall, at the pole's height) and its clearance (-inf outside the wall)."""

    x: np.ndarray
    y: np.ndarray
    nodes: np.ndarray
    clearance: np.ndarray


def grid_path(layout: VesselLayout, params: RouteParams) -> NDArray[np.float64]:
    """The A* path (n, 3) from the layout's start (its first point) to the top, keeping to the
    middle of the gaps."""
    grid = _grid(layout, params)
    free = grid.clearance >= params.lane
    start = layout.inside
    start_node = _grid_node(np.argmin(np.sum((grid.nodes - start) ** 2, axis=-1)), grid.x.shape)
    goal = _top(params, grid, start)
    if goal == start_node:
        raise ParamError(f"route: the start at {where(start)} is already the top")
    if not _flood(free, start_node)[goal]:
        raise ParamError(
            f"route: no way from the start to the top (the free place at "
            f"{where(grid.nodes[goal])}): the gaps between the nozzles on the way are "
            f"narrower than the {2 * params.lane * 1e3:.0f} mm the worm needs"
        )
    factor = 1 + params.centre_weight * np.clip(
        1 - (grid.clearance - params.lane) / params.prefer_spare, 0, 1
    )
    path_nodes = np.array(_astar(grid.nodes, free, factor, start_node, goal))
    path: NDArray[np.float64] = grid.nodes[tuple(path_nodes.T)]
    path[0] = start
    return path


def _grid(layout: VesselLayout, params: RouteParams) -> _Grid:
    """The grid's nodes and their clearances."""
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
    return _Grid(x, y, nodes, node_clearance)


def _top(params: RouteParams, grid: _Grid, start: np.ndarray) -> tuple[int, int]:
    """The node nearest the pole, within ``top_radius``, where the worm can turn round; the
    distance from the start, weighted 1e-3, breaks ties."""
    x, y = grid.x, grid.y
    turnable = (grid.clearance >= params.turning) & (np.hypot(x, y) <= params.top_radius)
    if not turnable.any():
        raise ParamError(
            f"route: nowhere within {params.top_radius * 1e3:.0f} mm of the pole "
            f"has room for the worm to turn round ({params.turning * 1e3:.0f} mm "
            f"clear of every nozzle, weld and the wall)"
        )
    rank = np.hypot(x, y) + 1e-3 * np.linalg.norm(grid.nodes - start, axis=-1)
    return _grid_node(np.argmin(np.where(turnable, rank, np.inf)), x.shape)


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
