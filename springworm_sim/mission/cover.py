"""Which looks to make: a greedy set multicover of the ring points weighed by the time each look
adds (``cover``), then fewer sorties where looks from stations the others pass do as well
(``prune``); the looks as a multicover problem (``as_multicover``, ``mission.redundancy``)."""

from __future__ import annotations

import numpy as np

from springworm_sim.mission.looks import Looks
from springworm_sim.mission.reach import Tree
from springworm_sim.mission.redundancy import Multicover
from springworm_sim.mission.survey_params import SurveyParams


def cover(
    params: SurveyParams, tree: Tree, looks: Looks, problem: Multicover, demand: np.ndarray
) -> list[int]:
    """A greedy set multicover of every point the looks image, each ``looks_per_point`` times
    from stations apart where it can be (``mission.redundancy``), weighed by time: the look
    that brings the most points nearer their demand per second it adds to the survey (its
    turns and hold, and the travel: none from a station a chosen look's sortie passes, the way
    on from the end of one, else a new sortie's round trip; ties to the lower index), less
    those the others then make redundant (``Multicover.needed``)."""
    cover = problem.start(np.zeros(0, int), demand)
    own = np.array([params.station_s((float(t),)) for t in looks.turns]) + 1e-9
    every = np.arange(len(looks.states))
    chosen: list[int] = []
    passed = np.zeros(len(tree.states), bool)  # on the way to a chosen look, from the entry
    passed[0] = True
    gain = cover.gains(every)
    while gain.max() > 0:
        cost = own + _travel(tree, passed)[looks.states]
        best = int(np.argmax(gain / cost))
        chosen.append(best)
        passed[tree.chain(int(looks.states[best]))] = True
        cover.add(best)
        gain = cover.gains(every)
    return problem.needed(chosen, demand)


def as_multicover(params: SurveyParams, tree: Tree, looks: Looks) -> Multicover:
    """The looks as a multicover problem (``mission.redundancy``): a look where the worm turns
    all round counts twice (the pilot does not skip it), as do two looks from two stations:
    the states' places apart by more than twice the place tolerance (so that no one stance of
    the worm is off both), joined through any within it."""
    near = np.linalg.norm(tree.places[:, None] - tree.places[None], axis=2)
    near = near <= 2 * params.place_tolerance
    station = np.arange(len(tree.states))
    while True:  # each state takes the least label within reach, until none changes
        joined = np.where(near, station[None], len(station)).min(axis=1)
        if (joined == station).all():
            break
        station = joined
    sure = np.array([sweep.free for sweep in tree.sweeps])[looks.states]
    return Multicover(looks.seen, station[looks.states], sure)


def _travel(tree: Tree, passed: np.ndarray) -> np.ndarray:
    """The time (s) each state adds to the sorties when ``passed`` states (the entry among
    them) are on the way to chosen looks: none if it is one, the way on and back from the
    nearest one before it if none is passed beyond that, else its own round trip (a new
    sortie)."""
    parents = np.array([s.parent for s in tree.states])
    ends = passed.copy()
    ends[parents[passed & (parents >= 0)]] = False
    times = tree.times
    travel = np.zeros(len(tree.states))
    for state in range(len(tree.states)):
        base = state
        while not passed[base]:
            base = parents[base]
        if base != state:
            travel[state] = 2 * (times[state] - (times[base] if ends[base] else 0.0))
    return travel


def prune(
    tree: Tree, looks: Looks, problem: Multicover, demand: np.ndarray, chosen: list[int]
) -> list[int]:
    """Fewer sorties: a sortie's own looks (at stations no other sortie passes), farthest
    sortie first, give way to looks from stations the others pass when those give every point
    the covers its own gave (a greedy multicover); again until none does. The chosen looks'
    indices."""
    target = np.minimum(problem.covers(np.array(chosen, int)), demand)
    kept, changed = set(chosen), True
    while changed:
        changed = False
        for end in sorted(_ways(tree, looks, kept), key=lambda e: (-tree.states[e].time, e)):
            ways = _ways(tree, looks, kept)
            if end not in ways:
                continue
            others = np.zeros(len(tree.states), bool)
            for way in (w for e, w in ways.items() if e != end):
                others[way] = True
            own = {k for k in kept if not others[looks.states[k]]}
            rest = sorted(kept - own)
            swap = _greedy(problem, np.flatnonzero(others[looks.states]), rest, target)
            if swap is not None:
                kept, changed = set(rest) | swap, True
    return problem.needed(sorted(kept, key=lambda k: (looks.states[k], k)), demand)


def _ways(tree: Tree, looks: Looks, chosen: set[int]) -> dict[int, list[int]]:
    """The sorties the chosen looks need, by the state each ends at (one no other chosen
    look's chain passes beyond): the states on the way, the entry's among them."""
    ways = {int(looks.states[k]): [0, *tree.chain(int(looks.states[k]))] for k in chosen}
    passed = {s for way in ways.values() for s in way[:-1]}
    return {end: way for end, way in ways.items() if end not in passed}


def _greedy(
    problem: Multicover, candidates: np.ndarray, rest: list[int], target: np.ndarray
) -> set[int] | None:
    """Looks among ``candidates`` that with ``rest`` give every point its ``target`` covers,
    picked greedily (most points nearer their target first, ties to the lower index); None if
    they cannot."""
    cover = problem.start(np.array(rest, int), target)
    picked: set[int] = set()
    while (cover.covers < target).any():
        gain = cover.gains(candidates) if len(candidates) else np.zeros(0, int)
        if not len(gain) or gain.max() == 0:
            return None
        best = int(candidates[int(np.argmax(gain))])
        picked.add(best)
        cover.add(best)
    return picked
