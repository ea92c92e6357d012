"""The route planner: up to the top and back clear of the nozzles, a hand-made route, and the
routes it cannot plan reported."""

import math

import numpy as np
import pytest

from springworm_sim.control.remote import STRIDE, parse_commands
from springworm_sim.mission.route import RouteParams, plan_route, read_route
from springworm_sim.params import ParamError
from springworm_sim.scenes import build_scene
from springworm_sim.scenes.vessel import RpvGeometry, VesselLayout, vessel_layout
from tests.mission.layouts import SMALL, with_nozzles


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
        layout = with_nozzles(layout, np.array([[1.5 * pitch, 0.5 * pitch]]))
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
    layout = with_nozzles(vessel_layout(SMALL), ring)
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
        plan_route(with_nozzles(layout, near[None]))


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
