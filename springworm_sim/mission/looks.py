"""The looks the reached stations allow: turns from the arrival heading every ``look_step_deg``
as far as the worm stays clear, and the ring points each images wherever within the survey's
tolerances the worm really stands (``looks_from``), and from exactly its station."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from springworm_sim.mission.coverage import Camera, imaged, weld_rings
from springworm_sim.mission.inspection import Optics
from springworm_sim.mission.reach import Sweep, Tree, turned
from springworm_sim.mission.survey_params import SurveyParams
from springworm_sim.mission.viewpoint import camera_pose, head_camera
from springworm_sim.scenes.vessel import VesselLayout


@dataclass(frozen=True)
class Looks:
    """Every look the reached states allow: state, turn (degrees), the camera's position
    (n, 3) and frame (n, 3, 3), and the ring points it images (n, k * m) wherever within the
    tolerances the worm stands (``seen``) and from exactly its station (``exact``)."""

    states: np.ndarray
    turns: np.ndarray
    positions: np.ndarray
    frames: np.ndarray
    seen: np.ndarray
    exact: np.ndarray

    def joined(self, other: Looks) -> Looks:
        """These looks, then ``other``'s."""
        columns = (f.name for f in dataclasses.fields(self))
        return Looks(*(np.concatenate([getattr(self, c), getattr(other, c)]) for c in columns))

    def without(self, passed: np.ndarray) -> Looks:
        """These looks, imaging none of the ``passed`` points (k * m,): seen already."""
        return dataclasses.replace(self, seen=self.seen & ~passed, exact=self.exact & ~passed)

    def sure_or_exact(self) -> tuple[Looks, np.ndarray]:
        """These looks, counting as seen from exactly the station the points no look sees
        wherever the worm stands; and those points (k * m,)."""
        fragile = np.logical_and(~self.seen.any(axis=0), self.exact.any(axis=0))
        return dataclasses.replace(self, seen=self.seen | (self.exact & fragile)), fragile


def looks_from(
    layout: VesselLayout,
    params: SurveyParams,
    camera: Camera,
    optics: Optics,
    tree: Tree,
    first: int,
) -> Looks:
    """Every look the tree's states from ``first`` on allow within a sortie's time, and the
    ring points each images from every one of its ``_stances``: wherever within the survey's
    tolerances the worm really stands. Only the points within ``camera_reach`` of the worm are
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
    headings = turned(arrival, places, np.radians(turns))
    positions, frames = camera_pose(places, headings)
    stances = [camera_pose(*stance) for stance in _stances(params, places, headings)]
    seen = np.zeros((len(states), len(points)), bool)
    exact = seen.copy()
    for k, at in enumerate(places):
        close = np.flatnonzero(np.linalg.norm(points - at, axis=1) <= camera_reach(camera, optics))
        sure = np.ones(len(close), bool)
        for stance, (where, frame) in enumerate(stances):  # the exact stance first
            todo = close[sure]
            sure[sure] = imaged(
                where[k], frame[k], points[todo], normals[todo], layout, optics, camera
            )
            if stance == 0:
                exact[k, close] = sure
        seen[k, close] = sure
    return Looks(np.array(states, int), np.array(turns), positions, frames, seen, exact)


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
        facing = turned(headings, moved, np.full(len(places), sign * turn))
        up = moved / np.linalg.norm(moved, axis=1, keepdims=True)
        facing -= np.sum(facing * up, axis=1, keepdims=True) * up
        stances.append((moved, facing / np.linalg.norm(facing, axis=1, keepdims=True)))
    return stances


def _look_turns(params: SurveyParams, sweep: Sweep) -> tuple[float, ...]:
    """The look turns (degrees) a sweep allows: every ``look_step_deg`` within it, to the left
    up to half round and to the right short of it, nearest first."""
    step = params.look_step_deg
    turns = [0.0]
    for k in range(1, math.floor(180 / step + 1e-9) + 1):
        turns += [t for t in (k * step, -k * step) if sweep.right <= t <= sweep.left and t > -180]
    return tuple(turns)


def camera_reach(camera: Camera, optics: Optics) -> float:
    """How far (m) from the worm's centre a point it images can be: the camera's focus or
    lamp, whichever is shorter, beyond the camera's place on the worm."""
    return min(camera.focus_max, optics.lamp_range) + float(np.linalg.norm(head_camera()[0]))


def promising(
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
    headings = turned(north, at, angles)
    positions, frames = camera_pose(np.broadcast_to(at, headings.shape), headings)
    return bool(imaged(positions, frames, points, normals, layout, optics, camera).any())
