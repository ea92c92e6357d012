"""The coverage survey: where the worm must stop and look so that its head camera images every
point of every weld ring, in sorties from one entry point on the head, each within its limits.

Pure geometry, no physics rollout:

1. **The camera on the worm.** ``head_camera`` reads the head camera's pose once from the
   compiled ``rpv`` scene, where the worm lies straight at the start heading up, in the worm's
   frame (heading, normal x heading, normal) at the point of the head midway between its
   claws; ``camera_pose`` puts it on the worm anywhere on the head.
2. **Stations.** Where the worm may stop: the entry, and the nozzle lattice's crossings
   (between four nozzles) and empty places (where the round cut left a nozzle out) inside the
   wall where the worm's centre line keeps its lane clear.
3. **Reach.** A shortest-time tree from the entry over straight legs (``leg.leg_to``: whole
   strides, turns in 2 degree steps) between stations up to a pitch apart. A leg starts where
   the one before really ended (up to half a stride short of or past its station), so every
   place and heading is the worm's own. A leg is clear as ``room.leg_problem`` says: its turn
   sweep from the heading the worm arrived with, and its footprint. Where the worm cannot turn
   all round, the way it arrives limits which way it can turn, so such a station is reached
   once from each neighbour; where it can, once. A station is reachable when its chain of legs
   is at most ``tether`` long and its round trip fits ``max_sortie_s``.
4. **Looks.** At each reached station, turns from the arrival heading every
   ``look_step_deg``, each way as far as the worm's rectangle stays clear; one camera pose per
   look and the ring points it images (``coverage.imaged``). Where some ring points are still
   unseen, stations on the quarter-pitch lattice near them, each one leg from the tree, add
   their looks. A weld some of whose ring no look images is refused (``ParamError``).
5. **Cover.** A greedy set multicover picks looks, the most covers per second each adds (its
   turns and the travel to its station, none where a chosen sortie passes), until each point
   is seen ``looks_per_point`` times where its looks allow (``mission.redundancy``: a look
   where the worm turns all round counts twice, as do looks from two stations); then a
   sortie gives way where looks from stations the other sorties pass give every point the
   covers it gave, and looks the others make redundant are dropped.
6. **Sorties.** The chosen stations, farthest first: each sortie goes out along the tree's
   chain of legs to the farthest station still to do, looking there and at the stations on
   the way while its time allows, and comes back by retracing the legs tail first (as
   ``route.Route.commands`` does), turning back to the arrival heading after each station's
   looks.

The time estimates (``SurveyParams.stride_s``, ``turn_s_per_deg``, ``look_s``) come from the
gait's cycle, not from rollouts.
"""

from __future__ import annotations

import dataclasses
import functools
import heapq
import math
from dataclasses import dataclass

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.mission.coverage import Camera, imaged, weld_rings
from springworm_sim.mission.geodesic import footprint, rotate
from springworm_sim.mission.inspection import Optics, camera_view
from springworm_sim.mission.leg import TURN_STEP_DEG, Leg, leg_to
from springworm_sim.mission.redundancy import Multicover
from springworm_sim.mission.room import (
    SWEEP_STEP,
    RouteParams,
    clearance,
    leg_problem,
    outline_problem,
)
from springworm_sim.params import ParamError, Params
from springworm_sim.params.fields import check_ranges
from springworm_sim.scenes import build_scene
from springworm_sim.scenes.rpv import RpvScene
from springworm_sim.scenes.vessel import VesselLayout

NEAR = 1.05  # pitches: a leg joins a crossing to the next along a corridor, or diagonally to an
# empty place of the lattice
ENTRY_REACH = 1.5  # pitches: ... and the entry, wherever it is, to any station this near
LINE_SAMPLES = 12  # points along a line between stations tried for the lane (a first cut)
SWEEP_CHUNK_DEG = 30.0  # degrees of a turn checked at once: most limited turns end within it


@dataclass(frozen=True)
class SurveyParams:
    """The sorties' limits and the time estimate (SI units); all assumed."""

    tether: float = 3.0  # m of power and signal cable beyond the entry: the farthest along its
    # legs a sortie may go (assumed: the head's 2.5 m across, entered at its edge, with spare)
    max_sortie_s: float = 1800.0  # s of simulated time per sortie (assumed: the holding
    # electromagnets' coils warm up when on for long, and an operator's half-hour stint)
    look_step_deg: float = 10.0  # degrees between the headings looked along from a station
    # (assumed: a ring point every 10 degrees, and the camera's 93 degree wide view)
    stride_s: float = 4.0  # s per 34 mm stride (estimate: the crawl's 4 s cycle, 8.5 mm/s)
    turn_s_per_deg: float = 0.2  # s per degree turned (estimate: a turning cycle of up to 20
    # degrees takes about a crawl cycle's 4 s)
    look_s: float = 1.0  # s held still per look (assumed: the inspection's 1 s in view)
    place_tolerance: float = 0.02  # m a look's station may be off along and across the way
    # (measured, scripts/look_poses.py: the pilot stops within half a 34 mm stride along, and
    # arrives up to about 25 mm to the side)
    heading_tolerance_deg: float = 3.0  # degrees a look's heading may be off (measured: the
    # gait's 2 degree steps, turns ending up to 3 degrees short)
    looks_per_point: int = 2  # covers wanted at each ring point where its looks allow: a look
    # where the worm turns all round counts as two, looks at tight stations count one each when
    # their stations are twice the place tolerance apart (measured: with one, the whole
    # inspection lost 1 to 4 points of six rings, each seen from one tight station whose looks
    # the worm, off it, could not turn to; ``mission.redundancy``)

    def __post_init__(self) -> None:
        limits = {
            "tether": (0.1, 100.0),
            "max_sortie_s": (1.0, 1e6),
            "look_step_deg": (TURN_STEP_DEG, 180.0),
            "stride_s": (0.1, 100.0),
            "turn_s_per_deg": (0.0, 10.0),
            "look_s": (0.0, 600.0),
            "place_tolerance": (0.0, 0.2),
            "heading_tolerance_deg": (0.0, 30.0),
        }
        check_ranges(self, "survey", limits)
        if self.looks_per_point not in (1, 2):
            raise ParamError(
                f"survey.looks_per_point: must be 1 or 2, got {self.looks_per_point!r}"
            )
        steps = self.look_step_deg / TURN_STEP_DEG
        if abs(steps - round(steps)) > 1e-9:
            raise ParamError(
                f"survey.look_step_deg: must be a whole multiple of the gait's "
                f"{TURN_STEP_DEG:g} degree turns, got {self.look_step_deg:g}"
            )

    def station_s(self, turns: tuple[float, ...]) -> float:
        """Time (s) of a station's looks: out to the farthest left turn and back, the same to
        the right, and the hold of each look."""
        left = max((t for t in turns if t > 0), default=0.0)
        right = max((-t for t in turns if t < 0), default=0.0)
        return 2 * (left + right) * self.turn_s_per_deg + len(turns) * self.look_s


@functools.cache
def head_camera() -> tuple[np.ndarray, np.ndarray]:
    """The head camera's position (3,) and axes (3, 3; columns x, y, z as ``cam_xmat``) in the
    worm's frame (heading, normal x heading, normal) at the point midway between its claws:
    read from the ``rpv`` scene (default ``Params``) at its start, where the worm lies straight
    along the chord between its claws, heading up the head (``terrains.sphere_pose``)."""
    scene = build_scene("rpv", Params())
    if not isinstance(scene, RpvScene):
        raise AssertionError("the rpv scene gives its vessel's layout")
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_fwdPosition(model, data)
    camera = model.camera(names.HEAD_CAMERA).id
    start = scene.vessel.start
    normal = start / np.linalg.norm(start)
    heading = scene.surface.forward_at(start)
    worm = np.column_stack([heading, np.cross(normal, heading), normal])
    position = worm.T @ (data.cam_xpos[camera] - start)
    axes = worm.T @ data.cam_xmat[camera].reshape(3, 3)
    position.flags.writeable = axes.flags.writeable = False
    return position, axes


def camera_pose(
    centre: np.ndarray, heading: np.ndarray, normal: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The head camera's position (..., 3) and frame (..., 3, 3) for the worm midway between
    its claws at ``centre`` (..., 3) on the head (a sphere about the origin; or on a surface
    whose unit ``normal`` is given), heading along the unit tangents ``heading`` (..., 3)."""
    offset, axes = head_camera()
    centre, heading = np.broadcast_arrays(np.asarray(centre, float), np.asarray(heading, float))
    if normal is None:
        normal = centre / np.linalg.norm(centre, axis=-1, keepdims=True)
    worm = np.stack([heading, np.cross(normal, heading), normal], axis=-1)
    position: np.ndarray = centre + worm @ offset
    frame: np.ndarray = worm @ axes
    return position, frame


WAY_IN_STEP = 0.01  # m between the poses on the way in that the survey counts


def way_in(layout: VesselLayout) -> tuple[np.ndarray, np.ndarray] | None:
    """The head camera's poses (positions (n, 3), frames (n, 3, 3)) every sortie passes
    through on its way in from the port to the entry, along the hole's line: on the deck from
    where the whole worm is inside the wall, then on the head; None without the fixture."""
    port = layout.port
    if not port.fixture:
        return None
    half = RouteParams().worm_length / 2
    radii = np.arange(port.wall_inner - half, float(np.hypot(*layout.inside[:2])), -WAY_IN_STEP)
    on_deck = radii > port.shelf_end + half
    centres = radii[:, None] * -port.inward
    centres[:, 2] = np.where(
        on_deck,
        port.deck_z,
        np.sqrt(layout.head_radius**2 - np.minimum(radii, port.shelf_end) ** 2),
    )
    normals = np.where(on_deck[:, None], [0.0, 0.0, 1.0], centres / layout.head_radius)
    headings = port.inward - (normals @ port.inward)[:, None] * normals
    headings /= np.linalg.norm(headings, axis=1, keepdims=True)
    return camera_pose(centres, headings, normals)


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


@dataclass(frozen=True)
class _State:
    """A way to stop at a station: the worm's place (3,) and heading (3,) on arrival, the
    state it came from and the leg in (-1 and None at the entry), the outward time (s) and
    length (m)."""

    place: np.ndarray
    heading: np.ndarray
    parent: int
    leg: Leg | None
    time: float
    length: float


@dataclass(frozen=True)
class _Sweep:
    """How far (degrees, + left) the worm can turn from its arrival heading each way, and
    whether it can turn all round."""

    right: float
    left: float
    free: bool


@dataclass(frozen=True)
class _Tree:
    """The states the worm can reach from the entry (state 0), each with its sweep."""

    states: tuple[_State, ...]
    sweeps: tuple[_Sweep, ...]

    @property
    def places(self) -> np.ndarray:
        """(s, 3) where the worm stops in each state."""
        return np.array([s.place for s in self.states])

    @property
    def times(self) -> np.ndarray:
        """(s,) each state's outward time (s)."""
        return np.array([s.time for s in self.states])

    def chain(self, state: int) -> list[int]:
        """The states from the entry's first step out to ``state``."""
        path = []
        while state > 0:
            path.append(state)
            state = self.states[state].parent
        return path[::-1]


@dataclass(frozen=True)
class _Looks:
    """Every look the reached states allow: state, turn (degrees), the camera's position
    (n, 3) and frame (n, 3, 3), and the ring points it images (n, k * m) wherever within the
    tolerances the worm stands (``seen``) and from exactly its station (``exact``)."""

    states: np.ndarray
    turns: np.ndarray
    positions: np.ndarray
    frames: np.ndarray
    seen: np.ndarray
    exact: np.ndarray

    def joined(self, other: _Looks) -> _Looks:
        """These looks, then ``other``'s."""
        columns = (f.name for f in dataclasses.fields(self))
        return _Looks(*(np.concatenate([getattr(self, c), getattr(other, c)]) for c in columns))

    def without(self, passed: np.ndarray) -> _Looks:
        """These looks, imaging none of the ``passed`` points (k * m,): seen already."""
        return dataclasses.replace(self, seen=self.seen & ~passed, exact=self.exact & ~passed)

    def sure_or_exact(self) -> tuple[_Looks, np.ndarray]:
        """These looks, counting as seen from exactly the station the points no look sees
        wherever the worm stands; and those points (k * m,)."""
        fragile = np.logical_and(~self.seen.any(axis=0), self.exact.any(axis=0))
        return dataclasses.replace(self, seen=self.seen | (self.exact & fragile)), fragile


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
    stations = np.vstack([entry, _lattice(layout, route, _pitch(layout) / 2, True)])
    tree = _grow(layout, route, params, stations, entry_heading)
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
    looks = _looks(layout, route, params, camera, optics, tree, 0).without(passed)
    tree, looks = _refine(layout, route, params, camera, optics, tree, looks, stations, passed)
    looks, fragile = looks.without(passed).sure_or_exact()
    coverable = (np.any(looks.seen, axis=0) | passed).reshape(shape)
    if require_all and not coverable.all():
        raise ParamError(_refusal(layout, camera, optics, looks, ~coverable))
    multicover = _multicover(params, tree, looks)
    demand = multicover.demand(params.looks_per_point)
    chosen = _cover(params, tree, looks, multicover, demand)
    chosen = _prune(tree, looks, multicover, demand, chosen)
    predicted = (np.any(looks.seen[chosen], axis=0) | passed).reshape(shape)
    twice = (multicover.covers(np.array(chosen)) >= 2) | passed
    sorties = _sorties(params, tree, entry, entry_heading, looks, chosen)
    return Survey(
        sorties, predicted, tree.places, predicted & fragile.reshape(shape), twice.reshape(shape)
    )


def _lattice(layout: VesselLayout, route: RouteParams, spacing: float, checker: bool) -> np.ndarray:
    """The points (n, 3) on the head over a square lattice of ``spacing`` aligned with the
    nozzles' (only its checkerboard's ``checker``: at half a pitch, the crossings between
    four nozzles and the lattice's empty places, where the round cut left a nozzle out)
    inside the wall where the worm's lane is clear."""
    n = math.ceil(layout.wall_radius / spacing)
    a, b = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1), indexing="ij")
    keep = np.hypot(a, b) * spacing < layout.wall_radius
    if checker:
        keep &= (a - b) % 2 == 0
    xy = np.column_stack([a[keep], b[keep]]) * spacing
    points = np.column_stack([xy, layout.head_z(xy[:, 0], xy[:, 1])])
    clear: np.ndarray = points[clearance(layout, points, route.worm_height)[0] >= route.lane]
    return clear


def _pitch(layout: VesselLayout) -> float:
    """The nozzle lattice's pitch (m): the least distance between two nozzles' axes."""
    apart = np.linalg.norm(layout.axes[:, None] - layout.axes[None], axis=2)
    return float(apart[apart > 0].min())


def _neighbours(layout: VesselLayout, route: RouteParams, stations: np.ndarray) -> list[np.ndarray]:
    """Each station's neighbours, which legs join it to, as seen from above: the next
    stations along and across the lattice (the entry's: any up to ``ENTRY_REACH``) to which
    the straight line keeps the worm's lane clear at ``LINE_SAMPLES`` points (a first cut: the
    legs are checked in full); none leads back to the entry."""
    pitch = _pitch(layout)
    apart = np.linalg.norm(stations[:, None, :2] - stations[None, :, :2], axis=2)
    near = (apart > 0) & (apart <= NEAR * pitch)
    near[0] = (apart[0] > 0) & (apart[0] <= ENTRY_REACH * pitch)
    near[:, 0] = False
    i, j = np.nonzero(near)
    s = np.linspace(0.0, 1.0, LINE_SAMPLES)[:, None, None]
    xy = (1 - s) * stations[i, :2] + s * stations[j, :2]  # (samples, pairs, 2)
    line = np.concatenate([xy, layout.head_z(xy[..., 0], xy[..., 1])[..., None]], axis=2)
    gap = clearance(layout, line.reshape(-1, 3), route.worm_height)[0].reshape(len(s), -1)
    near[i, j] = gap.min(axis=0) >= route.lane
    return [np.flatnonzero(row) for row in near]


def _grow(
    layout: VesselLayout,
    route: RouteParams,
    params: SurveyParams,
    stations: np.ndarray,
    heading: np.ndarray,
) -> _Tree:
    """The shortest-time tree of clear legs from the entry (station 0) to the stations it
    reaches within the tether and the sortie's time, each leg from where the one before ended.
    A station is reached once from each neighbour (the arrival heading decides which way the
    worm can turn there) unless it was already reached where the worm can turn all round.
    Ties go to the lower state index, so the tree is deterministic."""
    near, reach = _neighbours(layout, route, stations), ENTRY_REACH * _pitch(layout)
    states = [_State(stations[0], heading, -1, None, 0.0, 0.0)]
    keys = {(0, -1): 0}  # (station, station come from) -> state
    at = [0]  # each state's station
    settled: dict[int, _Sweep] = {}  # the states settled, in order, and their sweeps
    turns_freely: set[int] = set()  # stations settled where the worm can turn all round
    todo = [(0.0, 0)]
    while todo:
        index = heapq.heappop(todo)[1]
        state, station = states[index], at[index]
        if index in settled or station in turns_freely:
            continue
        local = _nearby(layout, route, state.place, reach)
        settled[index] = sweep = _sweep(local, route, params, state.place, state.heading)
        if sweep.free:
            turns_freely.add(station)
        for k, after in _steps(local, route, params, stations[near[station]], index, state, sweep):
            key = (int(near[station][k]), station)
            old = keys.get(key)
            if old is None:
                keys[key] = old = len(states)
                states.append(after)
                at.append(key[0])
            elif old in settled or after.time >= states[old].time:
                continue
            states[old] = after
            heapq.heappush(todo, (after.time, old))
    renumber = {old: new for new, old in enumerate(settled)}
    kept = tuple(
        dataclasses.replace(states[k], parent=renumber.get(states[k].parent, -1)) for k in settled
    )
    return _Tree(kept, tuple(settled.values()))


def _steps(
    layout: VesselLayout,
    route: RouteParams,
    params: SurveyParams,
    targets: np.ndarray,
    index: int,
    state: _State,
    sweep: _Sweep,
) -> list[tuple[int, _State]]:
    """The states one clear leg from ``state`` (state ``index``, whose turns ``sweep``
    allows) towards each of ``targets`` (by its index there) within the tether and the
    sortie's time."""
    after = []
    for k, target in enumerate(targets):
        leg = leg_to(state.place, state.heading, target)
        if leg is None or not _clear(layout, route, leg, state.heading, sweep):
            continue
        time, length = state.time + _leg_s(params, leg), state.length + leg.length
        if length <= params.tether and 2 * time + params.look_s <= params.max_sortie_s:
            after.append((k, _State(leg.end, leg.end_heading, index, leg, time, length)))
    return after


def _clear(
    layout: VesselLayout, route: RouteParams, leg: Leg, heading: np.ndarray, sweep: _Sweep
) -> bool:
    """Whether the leg is clear (``leg_problem``) from ``heading``: a turn beyond the sweep is
    not, nor tried; then its footprint, which most legs that are not clear fail; then, where
    the worm cannot turn all round (``sweep.free``), the whole of ``leg_problem``, against the
    nozzles near the turn only (the footprint is clear of the rest)."""
    if not sweep.right <= leg.turn_deg <= sweep.left:
        return False
    half = route.worm_length / 2
    outline = footprint(leg.start, leg.heading, -half, leg.length + half, route.worm_width / 2)
    if outline_problem(layout, route, "passes", outline) is not None:
        return False
    return (
        sweep.free
        or leg_problem(_nearby(layout, route, leg.start, 0.0), route, leg, heading) is None
    )


def _refine(
    layout: VesselLayout,
    route: RouteParams,
    params: SurveyParams,
    camera: Camera,
    optics: Optics,
    tree: _Tree,
    looks: _Looks,
    stations: np.ndarray,
    passed: np.ndarray,
) -> tuple[_Tree, _Looks]:
    """More states where the stations leave ring points unseen, or seen fewer than
    ``looks_per_point`` times (``_multicover``): the quarter-pitch lattice's points within the
    camera's reach of them and ``NEAR`` a state, from which some heading would image one, each
    one clear leg from the quickest such state; the tree and looks with theirs. ``passed``:
    the points seen on the way in already."""
    rings = weld_rings(layout, camera.ring_points)
    wanted = params.looks_per_point
    unseen = (_multicover(params, tree, looks).demand(wanted) < wanted) & ~passed
    if not unseen.any():
        return tree, looks
    points, normals = rings.points.reshape(-1, 3)[unseen], rings.normals.reshape(-1, 3)[unseen]
    fine = _lattice(layout, route, _pitch(layout) / 4, False)
    gap = np.linalg.norm(fine[:, None] - points[None], axis=2).min(axis=1)
    step = np.linalg.norm(fine[:, None, :2] - tree.places[None, :, :2], axis=2).min(axis=1)
    fine = fine[(gap <= _reach(camera, optics)) & (step <= NEAR * _pitch(layout))]
    fine = fine[~_on(fine, stations)]
    leaves = []
    for target in fine:
        if _promising(layout, params, camera, optics, target, points, normals):
            leaf = _leaf(layout, route, params, tree, target)
            leaves += [] if leaf is None else [leaf]
    grown = _Tree(
        tree.states + tuple(s for s, _ in leaves), tree.sweeps + tuple(w for _, w in leaves)
    )
    return grown, looks.joined(
        _looks(layout, route, params, camera, optics, grown, len(tree.states))
    )


def _on(points: np.ndarray, others: np.ndarray) -> np.ndarray:
    """Which points (n, 3) are one of ``others`` (m, 3), to a micrometre."""
    on: np.ndarray = np.linalg.norm(points[:, None] - others[None], axis=2).min(axis=1) < 1e-6
    return on


def _promising(
    layout: VesselLayout,
    params: SurveyParams,
    camera: Camera,
    optics: Optics,
    at: np.ndarray,
    points: np.ndarray,
    normals: np.ndarray,
) -> bool:
    """Whether the worm at ``at`` would image any of the points heading some way (every
    ``look_step_deg``), were it free to."""
    normal = at / np.linalg.norm(at)
    north = np.array([0.0, 0.0, 1.0]) - normal[2] * normal
    north = north / np.linalg.norm(north) if np.linalg.norm(north) > 0 else np.array([1.0, 0, 0])
    angles = np.radians(np.arange(0.0, 360.0, params.look_step_deg))
    headings = _turned(north, at, angles)
    positions, frames = camera_pose(np.broadcast_to(at, headings.shape), headings)
    return bool(imaged(positions, frames, points, normals, layout, optics, camera).any())


def _leaf(
    layout: VesselLayout, route: RouteParams, params: SurveyParams, tree: _Tree, target: np.ndarray
) -> tuple[_State, _Sweep] | None:
    """The quickest state one clear leg from a state of the tree within ``NEAR`` to
    ``target``, and its sweep; None if there is none."""
    reach = NEAR * _pitch(layout)
    best: _State | None = None
    for index in np.flatnonzero(np.linalg.norm(tree.places[:, :2] - target[:2], axis=1) <= reach):
        state, sweep = tree.states[index], tree.sweeps[index]
        local = _nearby(layout, route, state.place, reach)
        for _, after in _steps(local, route, params, target[None], int(index), state, sweep):
            best = after if best is None or after.time < best.time else best
    if best is None:
        return None
    return best, _sweep(
        _nearby(layout, route, best.place, 0.0), route, params, best.place, best.heading
    )


def _sweep(
    layout: VesselLayout,
    route: RouteParams,
    params: SurveyParams,
    at: np.ndarray,
    heading: np.ndarray,
) -> _Sweep:
    """How far the worm at ``at`` can turn from ``heading`` each way, up to half round: all
    round where it is ``_free``, else as far as its rectangle keeps the margin at every
    sampled heading (every ``SWEEP_STEP`` or finer, so that each look's heading is one, as
    ``leg_problem`` samples a turn), checked ``SWEEP_CHUNK_DEG`` at a time."""
    if _free(layout, route, at):
        return _Sweep(-180.0, 180.0, True)
    step = params.look_step_deg / math.ceil(params.look_step_deg / math.degrees(SWEEP_STEP))
    half = route.worm_length / 2
    outline = footprint(at, heading, -half, half, route.worm_width / 2)
    ends = []
    for sign in (-1, 1):
        turn = 0.0
        while turn < 180.0:
            chunk = min(SWEEP_CHUNK_DEG, 180.0 - turn)
            angles = turn + step * np.arange(1, round(chunk / step) + 1)
            # The worm turned about its normal: the outline rotated about the head's axis there.
            points = _turned(outline, at, np.radians(sign * angles)[:, None])
            gap = clearance(layout, points.reshape(-1, 3), route.worm_height)[0]
            clear = gap.reshape(len(angles), -1).min(axis=1) >= route.margin
            if not clear.all():
                turn += step * float(np.argmin(clear))
                break
            turn = float(angles[-1])
        ends.append(sign * turn)
    return _Sweep(ends[0], ends[1], False)


def _turned(vectors: np.ndarray, at: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """Vectors (..., 3) turned by ``angles`` (rad, + left) about the head's axis through
    ``at`` (its normal there), as ``geodesic.rotate`` turns a heading; broadcast together."""
    n = at / np.linalg.norm(at, axis=-1, keepdims=True)
    c, s = np.cos(angles)[..., None], np.sin(angles)[..., None]
    along = np.sum(vectors * n, axis=-1, keepdims=True) * n
    turned: np.ndarray = c * vectors + s * np.cross(n, vectors) + (1 - c) * along
    return turned


def _look_turns(params: SurveyParams, sweep: _Sweep) -> tuple[float, ...]:
    """The look turns (degrees) a sweep allows: every ``look_step_deg`` within it, to the left
    up to half round and to the right short of it, nearest first."""
    step = params.look_step_deg
    turns = [0.0]
    for k in range(1, math.floor(180 / step + 1e-9) + 1):
        turns += [t for t in (k * step, -k * step) if sweep.right <= t <= sweep.left and t > -180]
    return tuple(turns)


def _free(layout: VesselLayout, route: RouteParams, place: np.ndarray) -> bool:
    """Whether the worm can turn all round at ``place``: its clearance covers the margin and
    the worm's half-diagonal, stretched by the lean (the worm's column tilts out by its height
    over the head's radius, so a point of its outline that far from its centre can be that
    much nearer an obstacle than the centre's column)."""
    lean = 1 + route.worm_height / layout.head_radius
    reach = math.hypot(route.worm_length, route.worm_width) / 2 * lean + route.margin
    return bool(clearance(layout, place[None], route.worm_height)[0][0] >= reach)


def _nearby(layout: VesselLayout, route: RouteParams, at: np.ndarray, reach: float) -> VesselLayout:
    """The layout less the nozzles too far to come within the margin of the worm's outline
    anywhere within ``reach`` of ``at``: the same clearance checks there, cheaper."""
    limit = reach + route.worm_length + route.worm_height + route.margin
    limit += layout.nozzle_radius + layout.weld_size
    keep = np.flatnonzero(np.linalg.norm(layout.axes - at[:2], axis=1) <= limit)
    return dataclasses.replace(
        layout,
        labels=tuple(layout.labels[k] for k in keep),
        axes=layout.axes[keep],
        feet=layout.feet[keep],
        normals=layout.normals[keep],
    )


def _leg_s(params: SurveyParams, leg: Leg) -> float:
    """Estimated time (s) of a leg one way: its turn and its strides."""
    return abs(leg.turn_deg) * params.turn_s_per_deg + leg.strides * params.stride_s


def _reach(camera: Camera, optics: Optics) -> float:
    """How far (m) from the worm's centre a point it images can be: the camera's focus or
    lamp, whichever is shorter, beyond the camera's place on the worm."""
    return min(camera.focus_max, optics.lamp_range) + float(np.linalg.norm(head_camera()[0]))


def _looks(
    layout: VesselLayout,
    route: RouteParams,
    params: SurveyParams,
    camera: Camera,
    optics: Optics,
    tree: _Tree,
    first: int,
) -> _Looks:
    """Every look the tree's states from ``first`` on allow within a sortie's time, and the
    ring points each images from every one of its ``_stances``: wherever within the survey's
    tolerances the worm really stands. Only the points within ``_reach`` of the worm are
    tried (a cheap cut that loses none)."""
    rings = weld_rings(layout, camera.ring_points)
    points, normals = rings.points.reshape(-1, 3), rings.normals.reshape(-1, 3)
    states, turns = [], []
    for index in range(first, len(tree.states)):
        for turn in _look_turns(params, tree.sweeps[index]):
            if 2 * tree.states[index].time + params.station_s((turn,)) <= params.max_sortie_s:
                states.append(index)
                turns.append(turn)
    places = tree.places[states].reshape(-1, 3)
    arrival = np.array([tree.states[k].heading for k in states]).reshape(-1, 3)
    headings = _turned(arrival, places, np.radians(turns))
    positions, frames = camera_pose(places, headings)
    stances = [camera_pose(*stance) for stance in _stances(params, places, headings)]
    seen = np.zeros((len(states), len(points)), bool)
    exact = seen.copy()
    for k, at in enumerate(places):
        close = np.flatnonzero(np.linalg.norm(points - at, axis=1) <= _reach(camera, optics))
        sure = np.ones(len(close), bool)
        for stance, (where, frame) in enumerate(stances):  # the exact stance first
            todo = close[sure]
            sure[sure] = imaged(
                where[k], frame[k], points[todo], normals[todo], layout, optics, camera
            )
            if stance == 0:
                exact[k, close] = sure
        seen[k, close] = sure
    return _Looks(np.array(states, int), np.array(turns), positions, frames, seen, exact)


def _stances(
    params: SurveyParams, places: np.ndarray, headings: np.ndarray
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Where the worm may really stand for looks planned at ``places`` (n, 3) heading along
    ``headings`` (n, 3): there, and off by ``place_tolerance`` ahead, behind, left and right,
    each turned by ``heading_tolerance_deg`` one way or the other (places (n, 3), headings)."""
    normals = places / np.linalg.norm(places, axis=1, keepdims=True)
    left = np.cross(normals, headings)
    off, turn = params.place_tolerance, math.radians(params.heading_tolerance_deg)
    stances = [(places, headings)]
    for ahead, aside, sign in ((1, 0, 1), (-1, 0, -1), (0, 1, -1), (0, -1, 1)):
        moved = places + off * (ahead * headings + aside * left)
        moved *= np.linalg.norm(places, axis=1, keepdims=True) / np.linalg.norm(
            moved, axis=1, keepdims=True
        )
        facing = _turned(headings, moved, np.full(len(places), sign * turn))
        up = moved / np.linalg.norm(moved, axis=1, keepdims=True)
        facing -= np.sum(facing * up, axis=1, keepdims=True) * up
        stances.append((moved, facing / np.linalg.norm(facing, axis=1, keepdims=True)))
    return stances


def _cover(
    params: SurveyParams, tree: _Tree, looks: _Looks, problem: Multicover, demand: np.ndarray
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


def _multicover(params: SurveyParams, tree: _Tree, looks: _Looks) -> Multicover:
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


def _travel(tree: _Tree, passed: np.ndarray) -> np.ndarray:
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


def _prune(
    tree: _Tree, looks: _Looks, problem: Multicover, demand: np.ndarray, chosen: list[int]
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


def _ways(tree: _Tree, looks: _Looks, chosen: set[int]) -> dict[int, list[int]]:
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


def _sorties(
    params: SurveyParams,
    tree: _Tree,
    entry: np.ndarray,
    heading: np.ndarray,
    looks: _Looks,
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
    tree: _Tree,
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
    layout: VesselLayout, camera: Camera, optics: Optics, looks: _Looks, unseen: np.ndarray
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
    camera: Camera, optics: Optics, looks: _Looks, points: np.ndarray, normals: np.ndarray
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
