"""The CRDM weld inspection mission: plan (or read) the route, drive it by remote control, and
grade the recorded trajectory: top reached, back at the start, no fall, welds inspected, no
collision with a nozzle.

Everything after the rollout is a replay of the recorded states (the head camera's pose, the
contacts with nozzles), so the physics loop stays what every other rollout runs.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.control.phases import TURN_CONTRACTION, TURN_STEP
from springworm_sim.faults import Fault
from springworm_sim.mission.coverage import cracks_found, ring_coverage
from springworm_sim.mission.geodesic import rotate
from springworm_sim.mission.inspection import WeldResult, inspect_welds, looked_at, spans
from springworm_sim.mission.leg import Leg
from springworm_sim.mission.pilot import Pilot
from springworm_sim.mission.room import RouteParams, leg_problem
from springworm_sim.mission.route import Route
from springworm_sim.params import ParamError
from springworm_sim.runner.rollout import rollout
from springworm_sim.runner.snapshot import light_up
from springworm_sim.scenes import Scene
from springworm_sim.scenes.rpv import RpvScene
from springworm_sim.scenes.vessel import VesselLayout
from springworm_sim.sim import metrics
from springworm_sim.sim.render import Decorate, render_video
from springworm_sim.sim.simulation import Trajectory, worm_geoms

HEAD_CAMERA = names.HEAD_CAMERA
OVERVIEW_CAMERA = names.OVERVIEW_CAMERA
DECK_ARRIVAL = 0.11  # m past the shelf's end: the whole worm on the deck inside the wall
LOOK_MARGIN = 0.01  # m the worm's outline keeps through a look's turn, checked from where it
# really is: the planner's 20 mm less the worm's place on arrival, which the operator sees;
# what is left is the turn's own wander (measured, scripts/fly_tour.py: up to about 10 mm)
PATH_SAMPLE_S = 1.0  # s between the points the path length is summed over (not the gait's sway)
COVERAGE_SAMPLE_S = 0.1  # s between the camera poses the coverage looks from: 10 mm of crawl
MARK_RGBA = (1.0, 0.85, 0.0, 0.9)


@dataclass(frozen=True)
class MissionParams:
    """What counts as reaching the top and coming back (m), and the time allowed (s)."""

    return_tolerance: float = 0.05  # issue: back within 50 mm of the start
    top_tolerance: float = 0.05  # assumed: within 50 mm of the route's top, as for the return
    max_duration: float = 1200.0  # s of simulated time before the mission is called off
    faults: tuple[Fault, ...] = ()  # robot faults every sortie flies with (``--fault``)
    supervise: bool | None = None  # the fault supervisor on (by default, with faults)


@dataclass(frozen=True)
class Views:
    """The replayed head camera and the nozzles the worm touched, per recorded sample."""

    positions: np.ndarray  # (n, 3)
    frames: np.ndarray  # (n, 3, 3) columns: the camera's x, y, z axes
    touching: np.ndarray  # (n, k) bool: the worm touches nozzle k (or its weld)
    rim: np.ndarray  # (n,) bool: the worm touches the access hole's rim
    reach: np.ndarray  # (n, 2) the least and most horizontal distance of the worm's geoms
    # (their bounding spheres) from the vessel's axis: wholly inside or outside the wall


def reactor_scene(scene: Scene) -> RpvScene:
    """The scene as the reactor head the mission needs, or one clear error."""
    if not isinstance(scene, RpvScene):
        raise ParamError(f"--scene {scene.name}: the mission runs on the rpv scene")
    return scene


def run_mission(
    scene: RpvScene,
    route: Route,
    params: MissionParams | None = None,
    progress: bool = True,
    seed: int = 0,
) -> tuple[Trajectory, Views]:
    """Pilot the route (or a tour, ``mission.tour``) on the scene by remote control until the
    worm is back (or the time is up), then replay what the camera saw;
    ``traj.info["commands"]`` is the stream sent."""
    params = params or MissionParams()
    turn_clear = partial(_turn_clear, scene.vessel, RouteParams(margin=LOOK_MARGIN))
    pilot = Pilot(scene.params, route, approach(scene.vessel), scene.surface, turn_clear)
    traj = rollout(
        scene,
        pilot,
        params.max_duration,
        progress,
        seed,
        until_finished=True,
        faults=params.faults,
        supervise=params.supervise,
    )
    traj.info.update(
        finished=pilot.finished,
        commands=list(pilot.sent),
        looks_skipped=pilot.skipped,
        looks_shortened=pilot.shortened,
        stances=list(pilot.stances),
    )
    return traj, replay_views(scene, traj)


@dataclass(frozen=True)
class MissionRun:
    """A flown mission: the trajectory, what the head camera saw, the grade and each weld."""

    traj: Trajectory
    views: Views
    metrics: dict[str, Any]  # ``grade``'s, lengths in mm
    welds: list[WeldResult]


def fly(
    scene: RpvScene,
    route: Route,
    params: MissionParams | None = None,
    progress: bool = True,
    seed: int = 0,
) -> MissionRun:
    """Pilot the route (``run_mission``) and grade it: what ``springworm mission`` and the
    benchmark's mission scenario both run."""
    traj, views = run_mission(scene, route, params, progress, seed)
    graded, welds = grade(scene, route, traj, views, params)
    return MissionRun(traj, views, graded, welds)


def render_mission(
    scene: RpvScene,
    run: MissionRun,
    path: str | Path,
    camera: str = OVERVIEW_CAMERA,
    fps: int = 10,
    progress: bool = True,
    speed: float = 1.0,
) -> int:
    """The mission replayed from ``camera`` (the overview or ``HEAD_CAMERA``) at ``speed``
    times its real pace, the weld in view ringed; returns the frame count. The vessel is
    dark: the overview is a viewer's aid, lit by a render-only headlight; the head camera sees
    by the worm's own lamp."""
    model = scene.spec.compile()
    if camera == OVERVIEW_CAMERA:
        light_up(model)
    decorate = weld_marker(scene, run.views)
    traj = run.traj
    return render_video(
        model,
        traj.time / speed,
        traj.qpos,
        path,
        camera,
        fps=fps,
        progress=progress,
        decorate=decorate,
    )


def _turn_clear(
    layout: VesselLayout,
    room: RouteParams,
    centre: np.ndarray,
    axis: np.ndarray,
    turn: float,
    shorter: float,
) -> bool:
    """Whether the worm at ``centre`` with its axis along ``axis``, its spring ``shorter`` (m)
    than at rest, can turn by ``turn`` (rad) on the spot with its outline keeping
    ``room.margin`` from every nozzle, weld and the wall, as the route planner checks a turn,
    from where the worm really is (``LOOK_MARGIN``), and in the shape it turns in: the gait
    turns with the spring contracted by ``TURN_CONTRACTION`` from the tail claw, which holds
    (so the head end comes back, and after a turn the spring stays short), and bent by up to
    a turning cycle's ``TURN_STEP``, which bows it out by the arc's sag."""
    normal = centre / np.linalg.norm(centre)
    heading = axis / np.linalg.norm(axis)
    half = room.worm_length / 2 - shorter / 2  # where the tail end is now, from the centre
    length = room.worm_length - max(shorter, TURN_CONTRACTION)
    middle = centre + (length / 2 - half) * heading
    sag = length / TURN_STEP * (1 - math.cos(TURN_STEP / 2))
    shape = dataclasses.replace(room, worm_length=length, worm_width=room.worm_width + 2 * sag)
    on_spot = Leg(middle, rotate(heading, normal, turn), math.degrees(turn), 0)
    return leg_problem(layout, shape, on_spot, heading) is None


def approach(layout: VesselLayout) -> tuple[tuple[np.ndarray, bool], ...]:
    """The way in from the start to the route's start, for a scene that enters by a port:
    along the hole's axis, unsteered, to where the whole worm is on the deck inside the wall,
    then up onto the head (``Pilot.approach``); none for a start on the head."""
    port = layout.port
    if not port.fixture:
        return ()
    deck = port.at(port.shelf_end + DECK_ARRIVAL)
    return ((layout.start, False), (deck, True))


def replay_views(scene: RpvScene, traj: Trajectory) -> Views:
    """Head camera pose and nozzle contacts at every recorded state (positions only)."""
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    camera = model.camera(HEAD_CAMERA).id
    layout = scene.vessel
    nozzle_of = np.full(model.ngeom, -1)
    for k, label in enumerate(layout.labels):
        for g in range(model.ngeom):
            name = model.geom(g).name
            if name == f"nozzle_{label}" or name.startswith(f"weld_{label}_"):
                nozzle_of[g] = k
    worm = worm_geoms(model)
    rim = np.array([model.geom(g).name.startswith("rim_") for g in range(model.ngeom)])
    n = len(traj.time)
    positions, frames = np.zeros((n, 3)), np.zeros((n, 3, 3))
    touching = np.zeros((n, len(layout.labels)), bool)
    on_rim, reach = np.zeros(n, bool), np.zeros((n, 2))
    bound = model.geom_rbound[worm]
    for i, qpos in enumerate(traj.qpos):
        data.qpos[:] = qpos
        mujoco.mj_fwdPosition(model, data)
        positions[i] = data.cam_xpos[camera]
        frames[i] = data.cam_xmat[camera].reshape(3, 3)
        radius = np.hypot(data.geom_xpos[worm, 0], data.geom_xpos[worm, 1])
        reach[i] = (radius - bound).min(), (radius + bound).max()
        if data.ncon:
            g1, g2 = data.contact.geom1, data.contact.geom2
            touch = data.contact.dist < 0
            hit = touch & ((worm[g1] & (nozzle_of[g2] >= 0)) | (worm[g2] & (nozzle_of[g1] >= 0)))
            touching[i, np.maximum(nozzle_of[g1[hit]], nozzle_of[g2[hit]])] = True
            on_rim[i] = bool(np.any(touch & ((worm[g1] & rim[g2]) | (worm[g2] & rim[g1]))))
    return Views(positions, frames, touching, on_rim, reach)


def surface_point(scene: RpvScene, points: np.ndarray) -> np.ndarray:
    """Points (n, 3) projected onto the surface along its normal (the worm's track on it)."""
    surface = scene.surface
    track: np.ndarray = points - surface.height(points)[:, None] * surface.normal(points)
    return track


def grade(
    scene: RpvScene,
    route: Route,
    traj: Trajectory,
    views: Views,
    params: MissionParams | None = None,
) -> tuple[dict[str, Any], list[WeldResult]]:
    """The mission metrics (lengths in mm) and each weld's inspection."""
    params = params or MissionParams()
    track = surface_point(scene, metrics.body_centre(traj))
    to_top = np.linalg.norm(track - route.top, axis=1)
    back = float(np.linalg.norm(track[-1] - scene.vessel.start))
    seen, welds = inspection(scene, traj.time, views)
    fell = metrics.fell(traj, scene.surface)
    reached = bool(to_top.min() <= params.top_tolerance)
    returned = back <= params.return_tolerance
    finished = bool(traj.info.get("finished", False))
    passage = _passage(scene.vessel, views)
    through = passage["entered"] is not False and passage["exited"] is not False
    result = {
        "completed": finished and reached and returned and not fell and through,
        "reached_top": reached,
        "returned": returned,
        "fell": fell,
        **seen,
        "collisions": _onsets(views.touching),
        **passage,
        **_timing(traj),
        "path_length_mm": _path_length_mm(traj, track),
        "planned_path_length_mm": route.length * 1e3,
        "closest_to_top_mm": float(to_top.min() * 1e3),
        "return_error_mm": back * 1e3,
        "commands_finished": finished,
        "looks_skipped": int(traj.info.get("looks_skipped", 0)),
        "looks_shortened": int(traj.info.get("looks_shortened", 0)),
        "max_slip_mm": metrics.max_slip(traj, scene.surface) * 1e3,
        "faults": traj.info.get("faults", []),
        "faults_detected": traj.info.get("faults_detected"),
    }
    return result, welds


def inspection(
    scene: RpvScene,
    time: np.ndarray,
    views: Views,
    layouts: Sequence[tuple[int, VesselLayout]] = (),
) -> tuple[dict[str, Any], list[WeldResult]]:
    """What the head camera saw over the recorded samples at ``time``: the welds inspected
    and covered, the cracks found, and each weld's inspection. ``layouts``: from which sample
    on which layout holds (the fixture moves with the worm from port to port; by default the
    scene's throughout): what its guides hide."""
    welds = inspect_welds(time, views.positions, views.frames, scene.vessel, layouts=layouts)
    every = max(1, round(COVERAGE_SAMPLE_S / (time[1] - time[0])))
    parts = [
        (views.positions[part][::every], views.frames[part][::every], layout)
        for part, layout in spans(len(time), layouts, scene.vessel)
    ]
    coverage = np.any([ring_coverage(*part) for part in parts], axis=0)
    found = np.any([cracks_found(*part, scene.cracks) for part in parts], axis=0)
    covered = coverage.mean(axis=1)  # each weld's fraction of its ring
    result = {
        "welds_total": len(welds),
        "welds_inspected": sum(w.inspected for w in welds),
        "welds_covered": int(np.sum(covered == 1.0)),
        "weld_coverage_min": float(covered.min()),
        "weld_coverage_mean": float(covered.mean()),
        "cracks_placed": len(scene.cracks),
        "cracks_found": int(found.sum()),
        "welds": [_weld_row(w, ring) for w, ring in zip(welds, coverage, strict=True)],
        "cracks": [
            {
                "weld": scene.vessel.weld_names[c.weld],
                "angle_deg": math.degrees(c.angle),
                "length_mm": c.length * 1e3,
                "found": bool(f),
            }
            for c, f in zip(scene.cracks, found, strict=True)
        ],
    }
    return result, welds


def _onsets(touching: np.ndarray) -> int:
    """How many times the worm came to touch something (a nozzle (n, k), the rim (n,)): the
    samples where a touch begins."""
    onsets = touching & ~np.concatenate([np.zeros_like(touching[:1]), touching[:-1]])
    return int(onsets.sum())


def _passage(layout: VesselLayout, views: Views) -> dict[str, Any]:
    """Through the port: ``entered`` once the whole worm is inside the wall's inner face,
    ``exited`` once, after that, it is wholly outside its outer face again; touches of the rim
    (``rim_contacts``). None for a start on the head."""
    port = layout.port
    if not port.fixture:
        return {"entered": None, "exited": None, "rim_contacts": _onsets(views.rim)}
    inside = np.flatnonzero(views.reach[:, 1] < port.wall_inner)
    entered = inside.size > 0
    exited = entered and bool(np.any(views.reach[inside[0] :, 0] > port.wall_outer))
    return {"entered": entered, "exited": exited, "rim_contacts": _onsets(views.rim)}


def _timing(traj: Trajectory) -> dict[str, float | None]:
    """Simulated and wall-clock time (s), and how many times faster than real time it ran."""
    sim_time = float(traj.time[-1])
    return {
        "sim_time_s": sim_time,
        "wall_time_s": traj.wall_time_s,
        "real_time_factor": sim_time / traj.wall_time_s if traj.wall_time_s > 0 else None,
    }


def _path_length_mm(traj: Trajectory, track: np.ndarray) -> float:
    """Length (mm) of the track summed over points ``PATH_SAMPLE_S`` apart, and its end: the
    route the worm took, not its gait's sway."""
    every = max(1, round(PATH_SAMPLE_S / (traj.time[1] - traj.time[0])))
    coarse = np.vstack([track[::every], track[-1:]])
    return float(np.linalg.norm(np.diff(coarse, axis=0), axis=1).sum() * 1e3)


def _weld_row(weld: WeldResult, ring: np.ndarray) -> dict[str, Any]:
    """A weld's inspection as the metrics list it (lengths in mm): seen at all, the fraction
    of its ring imaged (``mission.coverage``; ``ring``: which of its points) and the angles
    (degrees, as ``coverage.weld_rings`` counts them) of the points not imaged."""
    return {
        "name": weld.name,
        "inspected": weld.inspected,
        "seen_s": weld.seen_s,
        "closest_mm": weld.closest_m * 1e3,
        "coverage": float(ring.mean()),
        "missed_deg": [360.0 * m / len(ring) for m in np.flatnonzero(~ring)],
    }


def weld_marker(scene: RpvScene, views: Views) -> Decorate:
    """A ``render_frames`` decoration: a ring of light on the weld the head camera is looking
    at in each frame."""
    layout = scene.vessel

    def decorate(
        model: mujoco.MjModel, data: mujoco.MjData, vscene: mujoco.MjvScene, k: int
    ) -> None:
        weld = looked_at(views.positions[k], views.frames[k], layout)
        if weld is None or vscene.ngeom >= vscene.maxgeom:
            return
        normal = layout.normals[weld]
        mat = _frame_with_z(normal)
        geom = vscene.geoms[vscene.ngeom]
        mujoco.mjv_initGeom(
            geom,
            mujoco.mjtGeom.mjGEOM_CYLINDER,
            np.array([layout.weld_radius + 0.012, 0.0, 0.004]),
            layout.feet[weld] + normal * 0.01,
            mat.ravel(),
            np.array(MARK_RGBA, np.float32),
        )
        geom.emission = 1.0
        vscene.ngeom += 1

    return decorate


def _frame_with_z(z: np.ndarray) -> np.ndarray:
    """A rotation matrix whose third column is the unit vector ``z``."""
    x = np.cross([0.0, 1.0, 0.0], z) if abs(z[1]) < 0.9 else np.cross([1.0, 0.0, 0.0], z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])
