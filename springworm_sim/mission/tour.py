"""Tours: sorties that fly several of the survey's chains in one trip from the hole.

The survey (``mission.survey``) plans each sortie as one chain of legs out from the entry and
back, so chains that share their first legs each fly those legs again, and each pays the way
in through the port and out. A tour flies the chains one after another, in the order of the
tree (chains that share the most legs side by side): out along a chain, back tail first to
where the next one leaves it, turn back there to the heading the worm arrived with, out along
the next, and at the end back to the entry. Every station's looks happen the first time the
tour reaches it going out. Each leg is flown out once and back once, every turn is one the
survey checked (a leg's turn from the heading the worm arrived with, the looks' sweeps, or
their reverse), and a tour takes as many chains as its estimated time allows
(``SurveyParams.max_sortie_s``, with ``PORT_S`` for the way in and out).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from springworm_sim.mission.geodesic import rotate
from springworm_sim.mission.leg import Leg
from springworm_sim.mission.pilot import Goal
from springworm_sim.mission.room import RouteParams, leg_problem
from springworm_sim.mission.route import Route
from springworm_sim.mission.survey import Sortie, Survey
from springworm_sim.mission.survey_params import SurveyParams
from springworm_sim.scenes.vessel import VesselLayout

REALIGN_STRIDES = 5  # strides of the leg out and back that puts the worm on its way out:
# farther than the pilot's 2.5 strides without steering
PORT_S = 200.0  # s in through the port onto the head and back out (estimate: 0.55 m each way)


@dataclass(frozen=True)
class Tour(Route):
    """A sortie flying several chains: ``legs`` every leg once, in the order first flown out;
    ``goals`` the pilot's, from the entry back to it; ``chains`` the survey's sorties it flies."""

    goals: tuple[Goal, ...] = ()
    chains: tuple[int, ...] = ()
    estimated_s: float = 0.0

    @property
    def top(self) -> np.ndarray:
        """The tour's station nearest the head's pole."""
        ends = np.array([leg.end for leg in self.legs])
        top: np.ndarray = ends[np.argmax(ends[:, 2])]
        return top


def plan_tours(
    survey: Survey, params: SurveyParams | None = None, layout: VesselLayout | None = None
) -> tuple[Tour, ...]:
    """The survey's chains packed into tours, in tree order, each within the sortie time; on
    ``layout``, each ending with ``realign_leg``'s leg out and back where it is clear."""
    params = params or SurveyParams()
    order = sorted(range(len(survey.sorties)), key=lambda n: _tree_key(survey.sorties[n]))
    realign = realign_leg(survey, layout) if layout is not None and survey.sorties else None
    tours: list[Tour] = []
    group: list[int] = []
    for n in order:
        trial = _tour(survey.sorties, [*group, n], params, realign)
        if group and trial.estimated_s > params.max_sortie_s:
            tours.append(_tour(survey.sorties, group, params, realign))
            group = [n]
        else:
            group.append(n)
    if group:
        tours.append(_tour(survey.sorties, group, params, realign))
    return tuple(tours)


def realign_leg(survey: Survey, layout: VesselLayout) -> Leg | None:
    """A leg straight on from the entry along the heading the worm came in with, if clear: the
    tour's last turn, to face the way out, pivots on a claw and leaves the worm a few
    centimetres off its line in; out along this leg and back tail first puts it back on it,
    steering, before it goes out between the nozzles either side of the way (None: no room)."""
    first = survey.sorties[0]
    leg = Leg(first.start, first.heading, 0.0, REALIGN_STRIDES)
    return leg if leg_problem(layout, RouteParams(), leg, first.heading) is None else None


def _tree_key(sortie: Sortie) -> tuple[tuple[float, float], ...]:
    """The chain's stations in order (rounded, mm): sorted, chains sharing legs sit together."""
    return tuple((round(leg.end[0] * 1e3), round(leg.end[1] * 1e3)) for leg in sortie.legs)


def _shared(a: Sequence[Leg], b: Sequence[Leg]) -> int:
    """How many first legs two chains share (the survey's tree gives them the same legs)."""
    k = 0
    while k < min(len(a), len(b)) and a[k] is b[k]:
        k += 1
    return k


def _tour(
    sorties: Sequence[Sortie], chains: list[int], params: SurveyParams, realign: Leg | None
) -> Tour:
    """The tour flying these chains in order: its goals and its estimated time."""
    looks = _looks_by_station(sorties, chains)
    first = sorties[chains[0]]
    goals: list[Goal] = list(_look_goals(first.start, first.heading, looks.pop(-1, ())))
    path: tuple[Leg, ...] = ()
    legs: list[Leg] = []
    for n in chains:
        chain = sorties[n].legs
        k = _shared(path, chain)
        goals += _back(path, k, first)
        for leg in chain[k:]:
            goals.append(Goal(leg.end, False, True))
            goals += _look_goals(leg.end, leg.end_heading, looks.pop(id(leg), ()))
            legs.append(leg)
        path = chain
    goals += _back(path, 0, first)
    if realign is not None:
        goals += [Goal(realign.end, False, True), Goal(realign.start, True, True)]
    travel = sum(
        2 * (abs(leg.turn_deg) * params.turn_s_per_deg + leg.strides * params.stride_s)
        for leg in [*legs, *([realign] if realign else [])]
    )
    looked = sum(params.station_s(t) for s in (sorties[n] for n in chains) for _, t in s.looks)
    return Tour(tuple(legs), tuple(goals), tuple(chains), travel + looked + PORT_S)


def _looks_by_station(sorties: Sequence[Sortie], chains: list[int]) -> dict[int, tuple[float, ...]]:
    """Every look turn (degrees from the arrival heading) of the chains, by station: the id of
    the leg ending there, or -1 at the entry."""
    looks: dict[int, tuple[float, ...]] = {}
    for n in chains:
        sortie = sorties[n]
        for k, turns in sortie.looks:
            key = -1 if k < 0 else id(sortie.legs[k])
            looks[key] = tuple(sorted({*looks.get(key, ()), *turns}, key=lambda t: (t < 0, abs(t))))
    return looks


def _look_goals(at: np.ndarray, arrival: np.ndarray, turns: tuple[float, ...]) -> list[Goal]:
    """Turn to each look, left ones outwards first, back to the arrival heading, the right ones
    outwards, and back again: every turn within a sweep the survey checked."""
    if not turns:
        return []
    normal = at / np.linalg.norm(at)
    left = [t for t in turns if t > 0]
    right = [t for t in turns if t < 0]
    headings = [rotate(arrival, normal, math.radians(t)) for t in left]
    if left and right:
        headings.append(arrival)
    headings += [rotate(arrival, normal, math.radians(t)) for t in right]
    return [Goal(at, False, False, h) for h in (*headings, arrival)]


def _back(path: Sequence[Leg], depth: int, first: Sortie) -> list[Goal]:
    """Tail first from the end of ``path`` back to the end of its leg ``depth - 1`` (the entry
    at 0), then facing the way the worm first arrived there."""
    if len(path) <= depth:
        return []
    goals = [Goal(leg.start, True, True) for leg in reversed(path[depth:])]
    at, heading = (
        (path[depth - 1].end, path[depth - 1].end_heading)
        if depth
        else (first.start, first.heading)
    )
    return [*goals, Goal(at, False, False, heading)]
