"""The A* path as a few straight legs, greedily the longest first (step 4 of ``route``'s
docstring): each leg passes no more than ``corridor_tolerance`` closer to a nozzle than the
path it replaces, its turn sweep and footprint keep the margin, and it ends within a stride of
the path's end or where the next leg goes on."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from springworm_sim.control.phases import STRIDE
from springworm_sim.mission.leg import Leg, leg_to
from springworm_sim.mission.room import (
    RouteParams,
    centreline_clearance,
    clearance,
    leg_problem,
)
from springworm_sim.params import ParamError
from springworm_sim.scenes.vessel import VesselLayout

MAX_LEGS = 12  # legs in a route, at most
MAX_LEGS_TRIED = 5000  # candidate legs the planner checks before it gives up


def simplify(layout: VesselLayout, params: RouteParams, path: np.ndarray) -> tuple[Leg, ...]:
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
    return tuple(legs)


@dataclass
class _LegSearch:
    """``simplify``'s search along the A* ``path`` (whose points have ``path_clearance``),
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
                leg = leg_to(at, heading, self.path[j], extra)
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
            centreline_clearance(self.layout, self.params, leg) >= least
            and leg_problem(self.layout, self.params, leg, heading) is None
        )
