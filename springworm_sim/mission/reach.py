"""Where the worm can go from the entry: the stations (the nozzle lattice's crossings and empty
places where its lane is clear, ``lattice``), and the shortest-time tree of clear legs between
them (``grow``), each leg from where the one before really ended, each station with how far
the worm can turn there (``Sweep``). Side trips to one more station (``leaf``) grow it."""

from __future__ import annotations

import dataclasses
import heapq
import math
from dataclasses import dataclass

import numpy as np

from springworm_sim.mission.geodesic import footprint
from springworm_sim.mission.leg import Leg, leg_to
from springworm_sim.mission.room import (
    SWEEP_STEP,
    RouteParams,
    clearance,
    leg_problem,
    outline_problem,
)
from springworm_sim.mission.survey_params import SurveyParams
from springworm_sim.scenes.vessel import VesselLayout

NEAR = 1.05  # pitches: a leg joins a crossing to the next along a corridor, or diagonally to an
# empty place of the lattice
ENTRY_REACH = 1.5  # pitches: ... and the entry, wherever it is, to any station this near
LINE_SAMPLES = 12  # points along a line between stations tried for the lane (a first cut)
SWEEP_CHUNK_DEG = 30.0  # degrees of a turn checked at once: most limited turns end within it


@dataclass(frozen=True)
class State:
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
class Sweep:
    """How far (degrees, + left) the worm can turn from its arrival heading each way, and
    whether it can turn all round."""

    right: float
    left: float
    free: bool


@dataclass(frozen=True)
class Tree:
    """The states the worm can reach from the entry (state 0), each with its sweep."""

    states: tuple[State, ...]
    sweeps: tuple[Sweep, ...]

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


def lattice(layout: VesselLayout, route: RouteParams, spacing: float, checker: bool) -> np.ndarray:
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


def lattice_pitch(layout: VesselLayout) -> float:
    """The nozzle lattice's pitch (m): the least distance between two nozzles' axes."""
    apart = np.linalg.norm(layout.axes[:, None] - layout.axes[None], axis=2)
    return float(apart[apart > 0].min())


def _neighbours(layout: VesselLayout, route: RouteParams, stations: np.ndarray) -> list[np.ndarray]:
    """Each station's neighbours, which legs join it to, as seen from above: the next
    stations along and across the lattice (the entry's: any up to ``ENTRY_REACH``) to which
    the straight line keeps the worm's lane clear at ``LINE_SAMPLES`` points (a first cut: the
    legs are checked in full); none leads back to the entry."""
    pitch = lattice_pitch(layout)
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


def grow(
    layout: VesselLayout,
    route: RouteParams,
    params: SurveyParams,
    stations: np.ndarray,
    heading: np.ndarray,
) -> Tree:
    """The shortest-time tree of clear legs from the entry (station 0) to the stations it
    reaches within the tether and the sortie's time, each leg from where the one before ended.
    A station is reached once from each neighbour (the arrival heading decides which way the
    worm can turn there) unless it was already reached where the worm can turn all round.
    Ties go to the lower state index, so the tree is deterministic."""
    near, reach = _neighbours(layout, route, stations), ENTRY_REACH * lattice_pitch(layout)
    states = [State(stations[0], heading, -1, None, 0.0, 0.0)]
    keys = {(0, -1): 0}  # (station, station come from) -> state
    at = [0]  # each state's station
    settled: dict[int, Sweep] = {}  # the states settled, in order, and their sweeps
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
    return Tree(kept, tuple(settled.values()))


def _steps(
    layout: VesselLayout,
    route: RouteParams,
    params: SurveyParams,
    targets: np.ndarray,
    index: int,
    state: State,
    sweep: Sweep,
) -> list[tuple[int, State]]:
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
            after.append((k, State(leg.end, leg.end_heading, index, leg, time, length)))
    return after


def _clear(
    layout: VesselLayout, route: RouteParams, leg: Leg, heading: np.ndarray, sweep: Sweep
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


def side_trip(
    layout: VesselLayout, route: RouteParams, params: SurveyParams, tree: Tree, target: np.ndarray
) -> tuple[State, Sweep] | None:
    """The quickest state one clear leg from a state of the tree within ``NEAR`` to
    ``target``, and its sweep; None if there is none."""
    reach = NEAR * lattice_pitch(layout)
    best: State | None = None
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
) -> Sweep:
    """How far the worm at ``at`` can turn from ``heading`` each way, up to half round: all
    round where it is ``_free``, else as far as its rectangle keeps the margin at every
    sampled heading (every ``SWEEP_STEP`` or finer, so that each look's heading is one, as
    ``leg_problem`` samples a turn), checked ``SWEEP_CHUNK_DEG`` at a time."""
    if _free(layout, route, at):
        return Sweep(-180.0, 180.0, True)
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
            points = turned(outline, at, np.radians(sign * angles)[:, None])
            gap = clearance(layout, points.reshape(-1, 3), route.worm_height)[0]
            clear = gap.reshape(len(angles), -1).min(axis=1) >= route.margin
            if not clear.all():
                turn += step * float(np.argmin(clear))
                break
            turn = float(angles[-1])
        ends.append(sign * turn)
    return Sweep(ends[0], ends[1], False)


def turned(vectors: np.ndarray, at: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """Vectors (..., 3) turned by ``angles`` (rad, + left) about the head's axis through
    ``at`` (its normal there), as ``geodesic.rotate`` turns a heading; broadcast together."""
    n = at / np.linalg.norm(at, axis=-1, keepdims=True)
    c, s = np.cos(angles)[..., None], np.sin(angles)[..., None]
    along = np.sum(vectors * n, axis=-1, keepdims=True) * n
    turned: np.ndarray = c * vectors + s * np.cross(n, vectors) + (1 - c) * along
    return turned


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
