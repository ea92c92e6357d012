"""The coverage survey: where the worm must stop and look so that its head camera images every
point of every weld ring, in sorties from one entry point on the head, each within its limits.

Pure geometry, no physics rollout:

1. **The camera on the worm** (``mission.viewpoint``). ``head_camera`` reads the head camera's
   pose once from the compiled ``rpv`` scene, where the worm lies straight at the start heading
   up, in the worm's frame (heading, normal x heading, normal) at the point of the head midway
   between its claws; ``camera_pose`` puts it on the worm anywhere on the head.
2. **Stations** (``mission.reach``). Where the worm may stop: the entry, and the nozzle
   lattice's crossings (between four nozzles) and empty places (where the round cut left a
   nozzle out) inside the wall where the worm's centre line keeps its lane clear.
3. **Reach** (``mission.reach``). A shortest-time tree from the entry over straight legs
   (``leg.leg_to``: whole strides, turns in 2 degree steps) between stations up to a pitch
   apart. A leg starts where the one before really ended (up to half a stride short of or past
   its station), so every place and heading is the worm's own. A leg is clear as
   ``room.leg_problem`` says: its turn sweep from the heading the worm arrived with, and its
   footprint. Where the worm cannot turn all round, the way it arrives limits which way it can
   turn, so such a station is reached once from each neighbour; where it can, once. A station
   is reachable when its chain of legs is at most ``tether`` long and its round trip fits
   ``max_sortie_s``.
4. **Looks** (``mission.looks``). At each reached station, turns from the arrival heading every
   ``look_step_deg``, each way as far as the worm's rectangle stays clear; one camera pose per
   look and the ring points it images (``coverage.imaged``). Where some ring points are still
   unseen, stations on the quarter-pitch lattice near them, each one leg from the tree, add
   their looks. A weld some of whose ring no look images is refused (``ParamError``).
5. **Cover** (``mission.cover``). A greedy set multicover picks looks, the most covers per
   second each adds (its turns and the travel to its station, none where a chosen sortie
   passes), until each point is seen ``looks_per_point`` times where its looks allow
   (``mission.redundancy``: a look where the worm turns all round counts twice, as do looks
   from two stations); then a sortie gives way where looks from stations the other sorties pass
   give every point the covers it gave, and looks the others make redundant are dropped.
6. **Sorties.** The chosen stations, farthest first: each sortie goes out along the tree's
   chain of legs to the farthest station still to do, looking there and at the stations on the
   way while its time allows, and comes back by retracing the legs tail first (as
   ``route.Route.commands`` does), turning back to the arrival heading after each station's
   looks.

The time estimates (``survey_params.SurveyParams.stride_s``, ``turn_s_per_deg``, ``look_s``)
come from the gait's cycle, not from rollouts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from springworm_sim.mission.cover import as_multicover, cover, prune
from springworm_sim.mission.coverage import Camera, imaged, weld_rings
from springworm_sim.mission.geodesic import footprint, rotate
from springworm_sim.mission.inspection import Optics, camera_view
from springworm_sim.mission.leg import Leg
from springworm_sim.mission.looks import Looks, camera_reach, looks_from, promising
from springworm_sim.mission.reach import NEAR, Tree, grow, lattice, lattice_pitch, side_trip
from springworm_sim.mission.room import RouteParams, outline_problem
from springworm_sim.mission.survey_params import SurveyParams
from springworm_sim.mission.viewpoint import camera_pose
from springworm_sim.params import ParamError
from springworm_sim.scenes.vessel import VesselLayout


@dataclass(frozen=True)
class Sortie:
    """One sortie: from ``start`` heading ``heading``, out along ``legs``, then back down them
    tail first. ``looks`` are (leg index after whose end, or -1 at the start; turns) in order
    along the way: the turns (degrees, + left, from the heading the worm arrived with) are made
    in the order given, each from the one before, and the worm turns back to its arrival
    heading before it goes on."""

    start: np.ndarray  # (3,) the entry
    heading: np.ndarray  # (3,) the worm's heading there before the first leg's turn
    legs: tuple[Leg, ...]
    looks: tuple[tuple[int, tuple[float, ...]], ...]
    estimated_s: float  # simulated time of the round trip and its looks

    @property
    def length(self) -> float:
        """Centre-line length (m) of the round trip."""
        return 2 * sum(leg.length for leg in self.legs)

    def stops(self) -> list[tuple[np.ndarray, np.ndarray, tuple[float, ...]]]:
        """Each station looked from: its place (3,), the arrival heading (3,) and the turns."""
        places = [(self.start, self.heading)] + [(leg.end, leg.end_heading) for leg in self.legs]
        return [(*places[k + 1], turns) for k, turns in self.looks]

    def look_poses(self) -> tuple[np.ndarray, np.ndarray]:
        """The head camera's position (n, 3) and frame (n, 3, 3) at each look."""
        centres, headings = [], []
        for at, arrival, turns in self.stops():
            normal = at / np.linalg.norm(at)
            centres += [at] * len(turns)
            headings += [rotate(arrival, normal, math.radians(t)) for t in turns]
        return camera_pose(np.array(centres).reshape(-1, 3), np.array(headings).reshape(-1, 3))


@dataclass(frozen=True)
class Survey:
    """The sorties, the coverage their looks are predicted to give (welds k, ring points m),
    where the worm can stop (s, 3): each station once for each way it can arrive there, the
    ring points predicted only with the worm exactly on its station (k, m; the rest are
    imaged wherever within ``SurveyParams``' tolerances it stands), and those seen twice
    (k, m: by a look where the worm turns all round, or from two stations; or on the way
    in, or by the other port's survey)."""

    sorties: tuple[Sortie, ...]
    predicted: np.ndarray
    stations: np.ndarray
    fragile: np.ndarray
    twice: np.ndarray

    def look_poses(self) -> tuple[np.ndarray, np.ndarray]:
        """Every sortie's look poses: camera positions (n, 3) and frames (n, 3, 3)."""
        poses = [s.look_poses() for s in self.sorties]
        return np.concatenate([p for p, _ in poses]), np.concatenate([f for _, f in poses])


def plan_survey(
    layout: VesselLayout,
    entry: np.ndarray,
    entry_heading: np.ndarray,
    params: SurveyParams | None = None,
    route: RouteParams | None = None,
    camera: Camera | None = None,
    optics: Optics | None = None,
    passing: tuple[np.ndarray, np.ndarray] | None = None,
    require_all: bool = True,
    covered: np.ndarray | None = None,
) -> Survey:
    """The sorties from ``entry`` (3,) on the head, where the worm arrives heading along the
    unit tangent ``entry_heading``, whose looks image every weld ring all round; one
    ``ParamError`` line naming the welds when some of a ring is seen from nowhere reachable.
    ``passing``: camera positions (n, 3) and frames (n, 3, 3) every sortie passes through (the
    way in, ``way_in``); what they image needs no look, nor do the ``covered`` ring points
    (k, m; another survey's ``predicted``). With ``require_all`` false, a ring point no look
    images is left out of the plan (``Survey.predicted`` shows it) instead."""
    params, route = params or SurveyParams(), route or RouteParams()
    camera, optics = camera or Camera(), optics or Optics()
    entry, entry_heading = np.asarray(entry, float), np.asarray(entry_heading, float)
    half = route.worm_length / 2
    outline = footprint(entry, entry_heading, -half, half, route.worm_width / 2)
    problem = outline_problem(layout, route, "is", outline)
    if problem is not None:
        raise ParamError(f"survey: the worm at the entry {problem}")
    stations = np.vstack([entry, lattice(layout, route, lattice_pitch(layout) / 2, True)])
    tree = grow(layout, route, params, stations, entry_heading)
    shape = (len(layout.labels), camera.ring_points)
    rings = weld_rings(layout, camera.ring_points)
    flat = rings.points.reshape(-1, 3), rings.normals.reshape(-1, 3)
    passed = (
        imaged(*passing, *flat, layout, optics, camera)
        if passing
        else np.zeros(flat[0].shape[0], bool)
    )
    if covered is not None:
        passed |= np.asarray(covered, bool).reshape(-1)
    looks = looks_from(layout, params, camera, optics, tree, 0).without(passed)
    tree, looks = _refine(layout, route, params, camera, optics, tree, looks, stations, passed)
    looks, fragile = looks.without(passed).sure_or_exact()
    coverable = (np.any(looks.seen, axis=0) | passed).reshape(shape)
    if require_all and not coverable.all():
        raise ParamError(_refusal(layout, camera, optics, looks, ~coverable))
    multicover = as_multicover(params, tree, looks)
    demand = multicover.demand(params.looks_per_point)
    chosen = cover(params, tree, looks, multicover, demand)
    chosen = prune(tree, looks, multicover, demand, chosen)
    predicted = (np.any(looks.seen[chosen], axis=0) | passed).reshape(shape)
    twice = (multicover.covers(np.array(chosen)) >= 2) | passed
    sorties = _sorties(params, tree, entry, entry_heading, looks, chosen)
    return Survey(
        sorties, predicted, tree.places, predicted & fragile.reshape(shape), twice.reshape(shape)
    )


def _refine(
    layout: VesselLayout,
    route: RouteParams,
    params: SurveyParams,
    camera: Camera,
    optics: Optics,
    tree: Tree,
    looks: Looks,
    stations: np.ndarray,
    passed: np.ndarray,
) -> tuple[Tree, Looks]:
    """More states where the stations leave ring points unseen, or seen fewer than
    ``looks_per_point`` times (``as_multicover``): the quarter-pitch lattice's points within the
    camera's reach of them and ``NEAR`` a state, from which some heading would image one, each
    one clear leg from the quickest such state; the tree and looks with theirs. ``passed``:
    the points seen on the way in already."""
    rings = weld_rings(layout, camera.ring_points)
    wanted = params.looks_per_point
    unseen = (as_multicover(params, tree, looks).demand(wanted) < wanted) & ~passed
    if not unseen.any():
        return tree, looks
    points, normals = rings.points.reshape(-1, 3)[unseen], rings.normals.reshape(-1, 3)[unseen]
    fine = lattice(layout, route, lattice_pitch(layout) / 4, False)
    gap = np.linalg.norm(fine[:, None] - points[None], axis=2).min(axis=1)
    step = np.linalg.norm(fine[:, None, :2] - tree.places[None, :, :2], axis=2).min(axis=1)
    fine = fine[(gap <= camera_reach(camera, optics)) & (step <= NEAR * lattice_pitch(layout))]
    fine = fine[~_on(fine, stations)]
    leaves = []
    for target in fine:
        if promising(layout, params, camera, optics, target, points, normals):
            leaf = side_trip(layout, route, params, tree, target)
            leaves += [] if leaf is None else [leaf]
    grown = Tree(
        tree.states + tuple(s for s, _ in leaves), tree.sweeps + tuple(w for _, w in leaves)
    )
    return grown, looks.joined(looks_from(layout, params, camera, optics, grown, len(tree.states)))


def _on(points: np.ndarray, others: np.ndarray) -> np.ndarray:
    """Which points (n, 3) are one of ``others`` (m, 3), to a micrometre."""
    on: np.ndarray = np.linalg.norm(points[:, None] - others[None], axis=2).min(axis=1) < 1e-6
    return on


def _sorties(
    params: SurveyParams,
    tree: Tree,
    entry: np.ndarray,
    heading: np.ndarray,
    looks: Looks,
    chosen: list[int],
) -> tuple[Sortie, ...]:
    """The chosen looks in sorties: out to the farthest station still to do, taking the
    stations on the way (nearest the end first) while the sortie's time allows."""
    todo: dict[int, list[float]] = {}
    for k in chosen:
        todo.setdefault(int(looks.states[k]), []).append(float(looks.turns[k]))
    sorties = []
    while todo:
        end = max(todo, key=lambda n: (tree.times[n], -n))
        stations = [n for n in [0, *tree.chain(end)] if n in todo]
        budget = params.max_sortie_s - 2 * tree.times[end]
        plan: dict[int, tuple[float, ...]] = {}
        for node in stations[::-1]:
            turns = _take(params, todo, node, budget)
            budget -= params.station_s(turns)
            plan[node] = turns
        sorties.append(_sortie(params, tree, entry, heading, end, plan))
    return tuple(sorties)


def _take(
    params: SurveyParams, todo: dict[int, list[float]], node: int, budget: float
) -> tuple[float, ...]:
    """As many of a station's remaining looks as fit in ``budget`` (s), in look order (left
    outwards, then right outwards); they leave ``todo``."""
    turns: list[float] = []
    for turn in _look_order(todo[node]):
        if params.station_s((*turns, turn)) > budget:
            break
        turns.append(turn)
    left = [t for t in todo[node] if t not in turns]
    if left:
        todo[node] = left
    else:
        del todo[node]
    return tuple(turns)


def _look_order(turns: list[float]) -> list[float]:
    """Turns in the order a station's looks are made: left outwards, then right outwards."""
    return sorted(t for t in turns if t >= 0) + sorted((t for t in turns if t < 0), reverse=True)


def _sortie(
    params: SurveyParams,
    tree: Tree,
    entry: np.ndarray,
    heading: np.ndarray,
    end: int,
    plan: dict[int, tuple[float, ...]],
) -> Sortie:
    """The sortie out to station ``end`` with the looks ``plan`` (station -> turns)."""
    chain = tree.chain(end)
    legs = tuple(leg for leg in (tree.states[n].leg for n in chain) if leg is not None)
    index = {node: k - 1 for k, node in enumerate([0, *chain])}
    stops = tuple((index[n], plan[n]) for n in sorted(plan, key=index.__getitem__) if plan[n])
    estimated = 2 * float(tree.times[end]) + sum(params.station_s(t) for _, t in stops)
    return Sortie(np.asarray(entry, float), np.asarray(heading, float), legs, stops, estimated)


def _refusal(
    layout: VesselLayout, camera: Camera, optics: Optics, looks: Looks, unseen: np.ndarray
) -> str:
    """The one-line refusal: each weld with ring points no look images, how much, and why."""
    rings = weld_rings(layout, camera.ring_points)
    parts = []
    for weld in np.flatnonzero(unseen.any(axis=1)):
        points, normals = rings.points[weld, unseen[weld]], rings.normals[weld, unseen[weld]]
        why = _why(camera, optics, looks, points, normals)
        parts.append(
            f"{layout.weld_names[weld]}: {100 * unseen[weld].mean():.0f} % of its ring {why}"
        )
    return (
        f"survey: {len(parts)} of {len(layout.labels)} welds cannot be imaged all round from "
        f"where the worm can go; " + "; ".join(parts)
    )


def _why(
    camera: Camera, optics: Optics, looks: Looks, points: np.ndarray, normals: np.ndarray
) -> str:
    """Why no look images most of these points of one ring: the first of the camera's
    conditions (``coverage``'s) that, with those before it, no look meets for most of them."""
    view = camera_view(looks.positions, looks.frames, points, normals, optics)
    far = min(camera.focus_max, optics.lamp_range)
    span = f"{camera.focus_min * 1e3:.0f} to {far * 1e3:.0f} mm"
    conditions = [
        (
            (view.distance >= camera.focus_min) & (view.distance <= far),
            f"is in focus from no reachable place (the camera comes no nearer than "
            f"{view.distance.min() * 1e3:.0f} mm, it focuses {span})",
        ),
        (
            view.in_image & (view.off_axis <= optics.lamp_cutoff),
            "is out of the lit image from every reachable place in focus range",
        ),
        (
            view.facing >= math.cos(math.radians(camera.max_incidence_deg)),
            f"is seen only more than {camera.max_incidence_deg:g} degrees oblique from every "
            f"reachable place",
        ),
    ]
    ok = np.ones(view.distance.shape, bool)
    for condition, why in conditions:
        ok &= condition
        if ok.any(axis=0).mean() <= 0.5:
            return why
    return "is hidden behind nozzles from every reachable place that faces it"
