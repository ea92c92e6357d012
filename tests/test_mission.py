"""The inspection mission's pieces: the rpv scene, the route planner and the weld inspection."""

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from springworm_sim import names
from springworm_sim.control.remote import STRIDE, parse_commands
from springworm_sim.mission.inspection import (
    InspectionParams,
    Optics,
    inspect_welds,
    looked_at,
)
from springworm_sim.mission.route import RouteParams, plan_route, read_route
from springworm_sim.params import ParamError
from springworm_sim.scenes import build_scene
from springworm_sim.scenes.vessel import RpvGeometry, VesselLayout, vessel_layout

SMALL = RpvGeometry(nozzle_rings=2, wall_radius=1.05, start_deg=23.0)  # 21 nozzles


def _with_nozzles(layout: VesselLayout, extra: np.ndarray) -> VesselLayout:
    """The layout with more nozzles at (x, y) points ``extra``."""
    axes = np.vstack([layout.axes, extra])
    feet = np.column_stack([axes, layout.head_z(*axes.T)])
    labels = layout.labels + tuple(f"extra{k}" for k in range(len(extra)))
    return dataclasses.replace(
        layout, labels=labels, axes=axes, feet=feet, normals=feet / layout.head_radius
    )


def _dead_reckon(commands: list[str], start: np.ndarray, heading: np.ndarray) -> list:
    """Where the commands take the worm's centre on the sphere, nominally: each waypoint."""
    p, h, out = start.copy(), heading.copy(), [start.copy()]
    radius = np.linalg.norm(start)
    for line in commands:
        word, arg = line.split()
        n = p / radius
        if word == "turn":
            a = math.radians(float(arg))
            h = math.cos(a) * h + math.sin(a) * np.cross(n, h)
            continue
        a = int(arg) * STRIDE / radius * (1 if word == "forward" else -1)
        p, h = radius * (math.cos(a) * n + math.sin(a) * h), math.cos(a) * h - math.sin(a) * n
        out.append(p.copy())
    return out


def _check_route_keeps_clear(layout: VesselLayout, route, params: RouteParams) -> None:
    points = route.centreline(0.002)
    flat = points[:, :2]
    axis_gap = np.linalg.norm(flat[:, None] - layout.axes[None], axis=2)
    need = layout.nozzle_radius + layout.weld_size + params.worm_width / 2 + params.margin
    assert axis_gap.min() >= need
    assert np.linalg.norm(flat, axis=1).max() <= layout.wall_radius - params.lane
    np.testing.assert_allclose(np.linalg.norm(points, axis=1), layout.head_radius, atol=1e-9)


@pytest.mark.parametrize("plug", [False, True])
def test_planner_goes_to_the_top_and_back_keeping_clear(params, plug):
    """On a small array; with ``plug`` a nozzle blocks the straight corridor: a detour."""
    layout = vessel_layout(SMALL)
    pitch = SMALL.nozzle_pitch
    if plug:
        layout = _with_nozzles(layout, np.array([[1.5 * pitch, 0.5 * pitch]]))
    rp = RouteParams()
    route = plan_route(layout, rp)
    _check_route_keeps_clear(layout, route, rp)
    np.testing.assert_allclose(route.waypoints[0], layout.start)
    # The top: the lattice crossing next to the pole's nozzle, within a stride.
    assert np.hypot(*route.top[:2]) == pytest.approx(pitch / math.sqrt(2), abs=STRIDE)
    assert len(route.legs) > 1 if plug else len(route.legs) == 1
    commands = route.commands()
    parse_commands(commands, params)
    steps = _dead_reckon(commands, layout.start, layout.surface.forward_at(layout.start))
    n_up = len(route.legs)
    np.testing.assert_allclose(steps[1 : n_up + 1], route.waypoints[1:], atol=1e-9)
    np.testing.assert_allclose(steps[-1], layout.start, atol=1e-9)  # back where it began
    # The return retraces the way up.
    np.testing.assert_allclose(steps[n_up:], steps[n_up::-1], atol=1e-9)
    assert route.length == pytest.approx(2 * STRIDE * sum(leg.strides for leg in route.legs))


def test_planner_route_in_the_default_head(params):
    scene = build_scene("rpv", params)
    route = plan_route(scene.vessel)
    _check_route_keeps_clear(scene.vessel, route, RouteParams())
    assert route.commands()[0].startswith("turn") and route.commands()[1].startswith("forward")


def test_nozzles_too_close_for_the_worm_are_reported():
    # A 160 mm pitch leaves 34 mm between welds: nowhere near the top for a 65 mm worm.
    layout = vessel_layout(
        RpvGeometry(nozzle_pitch=0.16, nozzle_rings=2, wall_radius=0.8, start_deg=17.0)
    )
    with pytest.raises(
        ParamError,
        match=r"route: nowhere within 250 mm of the pole has room "
        r"for the worm to turn round",
    ):
        plan_route(layout)


def test_a_top_walled_in_by_nozzles_is_reported():
    # A ring of nozzles 120 mm apart around the top: 6 mm gaps between their welds.
    angles = np.linspace(0, 2 * math.pi, 24, endpoint=False)
    ring = 0.45 * np.column_stack([np.cos(angles), np.sin(angles)])
    layout = _with_nozzles(vessel_layout(SMALL), ring)
    with pytest.raises(
        ParamError,
        match=r"route: no way from the start to the top .*: the gaps "
        r"between the nozzles on the way are narrower than "
        r"the 105 mm the worm needs",
    ):
        plan_route(layout)


def test_a_start_against_a_nozzle_is_reported():
    layout = vessel_layout(SMALL)
    near = layout.start[:2] + np.array([0.0, 0.08])
    with pytest.raises(
        ParamError, match=r"route: the worm at the start is \d+ mm from nozzle_extra0"
    ):
        plan_route(_with_nozzles(layout, near[None]))


def test_hand_made_route(params):
    layout = vessel_layout(SMALL)
    top = np.array([SMALL.nozzle_pitch / 2] * 2)
    polar, azimuth = (
        math.degrees(math.asin(np.hypot(*top) / layout.head_radius)),
        math.degrees(math.atan2(top[1], top[0])),
    )
    route = read_route(["# up the corridor", f"{polar} {azimuth}  # the crossing"], layout)
    assert np.linalg.norm(route.top[:2] - top) < STRIDE
    parse_commands(route.commands(), params)
    with pytest.raises(ParamError, match=r"route line 2: expected two numbers"):
        read_route(["# comment", "5 north"], layout)
    with pytest.raises(ParamError, match=r"route line 1: expected 'polar_deg azimuth_deg'"):
        read_route(["5"], layout)
    with pytest.raises(ParamError, match=r"route line 1: expected a polar angle in \[0, "):
        read_route(["40 0"], layout)
    # Straight at the pole's nozzle: through the nozzles of the corridor's side.
    with pytest.raises(
        ParamError,
        match=r"route line 1: the leg there passes 0 mm from "
        r"nozzle_\d_\d",
    ):
        read_route(["0.5 0"], layout)
    with pytest.raises(ParamError, match=r"route: no waypoints"):
        read_route(["# nothing"], layout)


def test_route_parameters_are_checked():
    with pytest.raises(ParamError, match=r"route.margin: must be in \[0, 0.2\], got -0.1"):
        RouteParams(margin=-0.1)


def _look(eye: np.ndarray, target: np.ndarray) -> np.ndarray:
    """A camera frame at ``eye`` looking at ``target`` (columns x right, y up, z backwards)."""
    z = eye - target
    z /= np.linalg.norm(z)
    x = np.cross([0.0, 0.0, 1.0], z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def _weld_views(layout: VesselLayout) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """A camera's track past the welds of ``SMALL`` with an extra nozzle by weld_4_2: (camera
    position, frame, seconds) a segment, each one case of seen well enough or not."""
    weld = {name: layout.feet[k] for k, name in enumerate(layout.weld_names)}
    n = {name: layout.normals[k] for k, name in enumerate(layout.weld_names)}

    def above(name: str, back: float, up: float) -> np.ndarray:
        """A point ``back`` m from the weld along the head, away from the pole, and ``up``
        along the normal."""
        out = np.array([*weld[name][:2], 0.0])
        out -= (out @ n[name]) * n[name]
        return weld[name] + back * out / np.linalg.norm(out) + up * n[name]

    segments = []  # (camera position, frame, seconds)

    def hold(eye: np.ndarray, target: np.ndarray, seconds: float) -> None:
        segments.append((eye, _look(eye, target), seconds))

    hold(above("weld_3_2", 0.12, 0.08), weld["weld_3_2"], 2.0)  # good: inspected
    hold(above("weld_4_2", 0.12, 0.08), weld["weld_4_2"], 0.5)  # too briefly
    hold(above("weld_1_2", 0.35, 0.10), weld["weld_1_2"], 3.0)  # too far
    hold(above("weld_2_1", 0.15, 0.08), weld["weld_2_1"] + [0, 0, 1.0], 3.0)  # looks away
    hold(above("weld_2_3", 0.15, 0.006), weld["weld_2_3"], 3.0)  # edge-on: too steep
    hold(above("weld_3_4", 0.12, 0.08), weld["weld_3_4"], 0.6)  # twice 0.6 s: 1.2 s in all
    hold(weld["weld_3_1"] + [0.0, 0.0, 0.3], weld["weld_3_1"] + [0.3, 0, 1.0], 1.0)  # upwards
    hold(above("weld_3_4", 0.12, 0.08), weld["weld_3_4"], 0.6)
    # Behind the extra nozzle (whose own weld, right below, the camera sees well).
    hold(weld["weld_4_2"] + [0.0, 0.2, 0.08], weld["weld_4_2"], 3.0)
    return segments


def _sampled(segments: list[tuple[np.ndarray, np.ndarray, float]]) -> tuple[list, list, list]:
    """The track's times, camera positions and frames every 50 ms; at the end, out of sight."""
    rate = 0.05
    times, positions, frames = [], [], []
    t = 0.0
    for eye, frame, seconds in segments:
        for _ in range(round(seconds / rate)):
            times.append(t)
            positions.append(eye)
            frames.append(frame)
            t += rate
    times.append(t)
    positions.append(segments[-1][0] + [0, 0, 5.0])  # the end: out of sight
    frames.append(segments[-1][1])
    return times, positions, frames


def test_inspection_counts_the_welds_seen_well_enough():
    # An extra nozzle stands between weld_4_2 and the last view of it.
    layout = _with_nozzles(vessel_layout(SMALL), np.array([[2 * SMALL.nozzle_pitch, 0.1]]))
    names_ = list(layout.weld_names)
    segments = _weld_views(layout)
    times, positions, frames = _sampled(segments)
    results = inspect_welds(np.array(times), np.array(positions), np.array(frames), layout)
    by_name = {r.name: r for r in results}
    assert {r.name for r in results if r.inspected} == {"weld_3_2", "weld_3_4", "weld_extra0"}
    assert by_name["weld_3_2"].seen_s == pytest.approx(2.0)
    assert by_name["weld_3_4"].seen_s == pytest.approx(1.2)
    assert by_name["weld_4_2"].seen_s == pytest.approx(0.5)  # not from behind the nozzle
    assert by_name["weld_1_2"].seen_s == 0 and by_name["weld_1_2"].closest_m > 0.25
    assert by_name["weld_2_1"].seen_s == 0 and by_name["weld_2_3"].seen_s == 0
    assert by_name["weld_3_2"].closest_m == pytest.approx(math.hypot(0.12, 0.08))
    # Without the occlusion check, the hidden weld counts.
    free = inspect_welds(
        np.array(times),
        np.array(positions),
        np.array(frames),
        layout,
        params=InspectionParams(occlusion=False),
    )
    assert {r.name for r in free if r.inspected} == {
        "weld_3_2",
        "weld_3_4",
        "weld_4_2",
        "weld_extra0",
    }
    # Looked at off the image centre, still seen; a narrow lamp beam leaves it dark.
    eye, frame, _ = segments[0]
    k = names_.index("weld_3_2")
    assert looked_at(eye, frame, layout) == k
    turned = _look(eye, layout.feet[k] + np.array([0.0, 0.05, 0.0]))  # 19 deg off
    assert looked_at(eye, turned, layout) == k
    assert looked_at(eye, turned, layout, Optics(lamp_cutoff=math.radians(3.0))) is None
    assert looked_at(segments[6][0], segments[6][1], layout) is None


def _check_nozzles_are_where_the_layout_says(model, layout: VesselLayout) -> None:
    """The nozzles, their welds and sites are where the layout says; the magnets ignore them."""
    assert len(layout.labels) == 37 and "3_3" in layout.labels  # the pole's nozzle
    for k, label in enumerate(layout.labels):
        nozzle = model.geom(f"nozzle_{label}")
        np.testing.assert_allclose(nozzle.pos[:2], layout.axes[k])
        assert nozzle.conaffinity[0] == names.INERT_CONAFFINITY
        weld = model.site(f"weld_{label}")
        np.testing.assert_allclose(weld.pos, layout.feet[k])
        ring = model.geom(f"weld_{label}_0")
        assert ring.conaffinity[0] == names.INERT_CONAFFINITY
        np.testing.assert_allclose(
            np.hypot(*(ring.pos[:2] - layout.axes[k])), layout.weld_radius, rtol=0.05
        )


def _check_access_hole_is_open(model, data) -> None:
    """The access hole is open: a ray along its axis passes the wall, one above or beside it
    does not."""
    hole = model.site("access_hole")
    axis = hole.quat  # the site's z axis points through the hole, inwards
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, axis)
    inward = mat.reshape(3, 3)[:, 2]
    geomid = np.zeros(1, np.int32)
    walls = {k for k in range(model.ngeom) if model.geom(k).name.startswith("wall_")}

    def first_hit(origin: np.ndarray) -> int:
        mujoco.mj_ray(model, data, origin, inward, None, 1, -1, geomid)
        return int(geomid[0])

    outside = hole.pos - 0.1 * inward
    assert first_hit(outside) not in walls
    assert first_hit(outside + np.array([0, 0, 0.065])) in walls
    assert first_hit(outside + 0.065 * np.cross(inward, [0, 0, 1.0])) in walls


def test_rpv_scene_compiles_steps_and_is_dark(params):
    scene = build_scene("rpv", params)
    layout = scene.vessel
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    magnets = [
        model.actuator(names.scoped(names.magnet_actuator(c, j))).id
        for c in names.CLAWS
        for j in range(names.MAGNETS_PER_CLAW)
    ]
    data.ctrl[magnets] = 1.0
    for _ in range(int(0.2 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning)
    # Darkness: the head lamp is the only light, the headlight is off, no sky.
    assert [model.light(i).name for i in range(model.nlight)] == [names.scoped(names.HEAD_LAMP)]
    assert not model.vis.headlight.diffuse.any() and not model.vis.headlight.ambient.any()
    assert model.ntex == 1  # the steel texture only
    _check_nozzles_are_where_the_layout_says(model, layout)
    assert model.geom("head").conaffinity[0] == names.STEEL_CONAFFINITY
    # The worm lies at the start, heading up: its claws straddle the start point.
    mid = (
        data.site(names.scoped(names.TAIL_ORIGIN)).xpos
        + data.site(names.scoped(names.HEAD_ORIGIN)).xpos
    ) / 2
    foot = mid / np.linalg.norm(mid) * layout.head_radius
    assert np.linalg.norm(foot - layout.start) < 0.01
    _check_access_hole_is_open(model, data)


def test_rpv_geometry_is_checked(params):
    with pytest.raises(ParamError, match=r"rpv.nozzle_rings: must be a whole number"):
        RpvGeometry(nozzle_rings=2.5)
    with pytest.raises(ParamError, match=r"rpv.nozzle_diameter: .* must be < nozzle_pitch"):
        build_scene("rpv:nozzle_pitch=0.1", params)
    with pytest.raises(ParamError, match=r"rpv.wall_radius: must be > "):
        RpvGeometry(wall_radius=0.9)
    with pytest.raises(ParamError, match=r"rpv.start_deg: the start must lie inside the wall"):
        RpvGeometry(start_deg=40.0)


def test_pilot_steers_to_each_waypoint_and_retraces_the_route_tail_first(params):
    from springworm_sim.mission.pilot import Pilot

    layout = vessel_layout(SMALL)
    route = plan_route(layout)
    pilot = Pilot(params, route, burst=3)
    start, top = route.waypoints[0], route.top
    heading = route.legs[0].heading  # already facing the first leg: no turn needed
    half = 0.06 * heading
    assert pilot.next_commands(start - half, start + half) == ["forward 3"]
    # Yawed 10 degrees to the right of the leg: it turns back left first.
    n = start / np.linalg.norm(start)
    right = math.radians(-10)
    yawed = math.cos(right) * heading + math.sin(right) * np.cross(n, heading)
    assert pilot.next_commands(start - 0.06 * yawed, start + 0.06 * yawed)[0] == "turn 10"
    # At the top it sets off back down, tail first, towards the previous waypoint.
    n_top = top / np.linalg.norm(top)
    down = route.waypoints[-2] - top
    down -= (down @ n_top) * n_top
    down /= np.linalg.norm(down)
    lines = pilot.next_commands(top + 0.06 * down, top - 0.06 * down)
    assert lines[-1].startswith("backward") and not lines[0].startswith("turn")
    # Back at the start: nothing left to send.
    assert pilot.next_commands(start - half, start + half) == []


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--scene", "flat"], "the mission runs on the rpv scene"),
        (["--camera", "side"], "expected overview or head"),
        (["--route", "missing.txt"], "--route missing.txt: file not found"),
        (["--video", "m.avi"], "expected an .mp4 or .gif file"),
        (["--phases", "p.json"], "--phases p.json: expected a .csv file"),
    ],
)
def test_bad_mission_input_is_one_line_and_exit_2(tmp_path, args, fragment):
    import subprocess
    import sys

    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "springworm_sim.cli",
            "mission",
            "--metrics",
            str(tmp_path / "m.json"),
            *args,
        ],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], result.stderr
    assert not any(tmp_path.iterdir())
