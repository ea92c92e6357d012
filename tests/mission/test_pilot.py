"""The pilot: the commands it sends to follow the route up and back."""

import math

import numpy as np

from springworm_sim.mission.route import plan_route
from springworm_sim.scenes.vessel import vessel_layout
from tests.mission.layouts import SMALL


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
