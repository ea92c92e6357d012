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


def test_pilot_follows_a_tours_goals_looking_round_then_going_on(params):
    from springworm_sim.mission.geodesic import rotate
    from springworm_sim.mission.pilot import Goal, Pilot
    from springworm_sim.mission.tour import Tour

    route = plan_route(vessel_layout(SMALL))
    start, heading = route.waypoints[0], route.legs[0].heading
    normal = start / np.linalg.norm(start)
    left = rotate(heading, normal, math.radians(40))
    goals = (Goal(start, False, False, left), Goal(start, False, False, heading))
    end = route.legs[0].end
    tour = Tour(route.legs[:1], goals=(*goals, Goal(end, False, True), Goal(start, True, True)))
    pilot = Pilot(params, tour, burst=3)
    assert pilot.next_commands(start - 0.06 * heading, start + 0.06 * heading) == ["turn 40"]
    assert pilot.next_commands(start - 0.06 * left, start + 0.06 * left) == ["turn -40"]
    assert pilot.next_commands(start - 0.06 * heading, start + 0.06 * heading) == ["forward 3"]
    # at the leg's end it comes back tail first, and then it is done
    back = pilot.next_commands(end - 0.06 * heading, end + 0.06 * heading)
    assert back[-1].startswith("backward")
    assert pilot.next_commands(start - 0.06 * heading, start + 0.06 * heading) == []


def test_pilot_holds_its_course_on_an_unsteered_approach_and_steers_after_it(params):
    from springworm_sim.mission.pilot import Pilot

    route = plan_route(vessel_layout(SMALL))
    start, heading = route.waypoints[0], route.legs[0].heading
    normal = start / np.linalg.norm(start)
    outside = start - 0.3 * heading
    pilot = Pilot(params, route, approach=((outside, False),), burst=3)
    right = math.radians(-10)
    yawed = math.cos(right) * heading + math.sin(right) * np.cross(normal, heading)
    # 10 degrees off on the approach: it goes straight on (a turn in the hole would hit its rim)
    assert pilot.next_commands(outside - 0.06 * yawed, outside + 0.06 * yawed) == ["forward 3"]
    # on the route's first leg it steers again
    assert pilot.next_commands(start - 0.06 * yawed, start + 0.06 * yawed)[0] == "turn 10"


def test_pilot_steers_back_onto_the_planned_line_not_straight_at_the_waypoint(params):
    from springworm_sim.mission.geodesic import rotate
    from springworm_sim.mission.pilot import Goal, Pilot
    from springworm_sim.mission.tour import Tour

    route = plan_route(vessel_layout(SMALL))
    leg = route.legs[0]
    start, heading = leg.start, leg.heading
    normal = start / np.linalg.norm(start)
    left = np.cross(normal, heading)
    tour = Tour(route.legs[:1], goals=(Goal(leg.end, False, True),))
    pilot = Pilot(params, tour, burst=3)
    # 50 mm to the left of the line, facing along it, the leg's end well ahead
    at = start + 0.05 * left
    first = pilot.next_commands(at - 0.06 * heading, at + 0.06 * heading)[0]
    straight = math.degrees(math.atan2(-0.05, leg.length))
    turn = float(first.split()[1])
    assert first.startswith("turn") and turn < straight - 4  # harder right than the bearing
    assert rotate(heading, normal, math.radians(turn)) @ left < 0


def test_pilot_turns_a_look_as_far_as_is_clear_and_skips_one_it_cannot_half_make(params):
    from springworm_sim.mission.geodesic import rotate
    from springworm_sim.mission.pilot import Goal, Pilot
    from springworm_sim.mission.tour import Tour

    route = plan_route(vessel_layout(SMALL))
    start, heading = route.waypoints[0], route.legs[0].heading
    normal = start / np.linalg.norm(start)
    looks = [rotate(heading, normal, math.radians(a)) for a in (40, 80)]
    goals = tuple(Goal(start, False, False, h) for h in looks)
    tour = Tour(route.legs[:1], goals=goals)

    def clear(centre, axis, turn, shorter):  # room to turn 30 degrees either way, no more
        return abs(math.degrees(turn)) <= 30 + 1e-9

    pilot = Pilot(params, tour, turn_clear=clear)
    on = start - 0.06 * heading, start + 0.06 * heading
    assert pilot.next_commands(*on) == ["turn 30"]
    assert (pilot.shortened, pilot.skipped) == (1, 0)
    assert pilot.next_commands(*on) == []  # 80 degrees: not even half is clear
    assert pilot.skipped == 1
