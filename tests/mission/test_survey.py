"""The coverage survey: looks that image every weld ring all round, in sorties from the entry."""

import math

import mujoco
import numpy as np
import pytest

from springworm_sim import names
from springworm_sim.mission.coverage import Camera, ring_coverage
from springworm_sim.mission.geodesic import rotate
from springworm_sim.mission.leg import TURN_STEP_DEG, Leg
from springworm_sim.mission.room import RouteParams, leg_problem
from springworm_sim.mission.survey import Survey, plan_survey
from springworm_sim.mission.survey_params import SurveyParams
from springworm_sim.mission.viewpoint import camera_pose
from springworm_sim.params import ParamError, Params
from springworm_sim.scenes import build_scene
from springworm_sim.scenes.vessel import RpvGeometry, vessel_layout

LAYOUT = vessel_layout(RpvGeometry())
ENTRY = LAYOUT.start  # in the corridor y = pitch / 2 near the wall, heading up to the pole
HEADING = LAYOUT.surface.forward_at(ENTRY)


@pytest.fixture(scope="module")
def survey() -> Survey:
    return plan_survey(LAYOUT, ENTRY, HEADING)


def test_the_camera_sits_on_the_worm_as_the_scene_has_it_anywhere_on_a_sphere():
    """Calibrated on the head at the start, the pose holds for the worm laid elsewhere: on
    the sphere scene, 10 degrees from its top, heading up."""
    scene = build_scene("sphere:start_deg=10", Params())
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_fwdPosition(model, data)
    camera = model.camera(names.HEAD_CAMERA).id
    polar = math.radians(10.0)
    centre = 2.178 * np.array([math.sin(polar), 0.0, math.cos(polar)])
    position, frame = camera_pose(centre, scene.surface.forward_at(centre))
    assert np.allclose(position, data.cam_xpos[camera], atol=1e-9)
    assert np.allclose(frame, data.cam_xmat[camera].reshape(3, 3), atol=1e-9)


def test_the_camera_pose_takes_many_places_at_once():
    centres = np.array([ENTRY, LAYOUT.feet[0] * 1.0])
    headings = np.array([HEADING, LAYOUT.surface.forward_at(centres[1])])
    positions, frames = camera_pose(centres, headings)
    for k in range(2):
        position, frame = camera_pose(centres[k], headings[k])
        assert np.allclose(positions[k], position)
        assert np.allclose(frames[k], frame)


def test_the_plan_images_every_point_of_every_ring(survey):
    assert survey.predicted.shape == (37, 36)
    assert survey.predicted.all()


def test_the_looks_image_what_the_plan_predicts_wherever_within_tolerance_the_worm_stands(
    survey,
):
    """The coverage module, given the looks' camera poses, sees all the plan counts; and so it
    does with every look off its station by the survey's tolerance, ahead and turned left or
    behind and turned right, or to either side: what the worm really does (the pilot stops
    within half a stride, up to about 25 mm aside, a few degrees off)."""
    assert not (survey.predicted & ~ring_coverage(*survey.look_poses(), LAYOUT)).any()
    sure = survey.predicted & ~survey.fragile
    assert survey.fragile.sum() < 0.02 * survey.fragile.size  # few seen from one place only
    limits = SurveyParams()
    off, turn = limits.place_tolerance, math.radians(limits.heading_tolerance_deg)
    for ahead, aside, sign in ((1, 0, 1), (-1, 0, -1), (0, 1, -1), (0, -1, 1)):
        centres, headings = [], []
        for sortie in survey.sorties:
            for at, arrival, turns in sortie.stops():
                normal = at / np.linalg.norm(at)
                for t in turns:
                    facing = rotate(arrival, normal, math.radians(t))
                    moved = at + off * (ahead * facing + aside * np.cross(normal, facing))
                    moved *= np.linalg.norm(at) / np.linalg.norm(moved)
                    up = moved / np.linalg.norm(moved)
                    facing = rotate(facing, normal, sign * turn)
                    facing -= (facing @ up) * up
                    centres.append(moved)
                    headings.append(facing / np.linalg.norm(facing))
        shifted = ring_coverage(*camera_pose(np.array(centres), np.array(headings)), LAYOUT)
        assert not (sure & ~shifted).any(), (ahead, aside)


def test_the_plan_sees_most_points_twice_where_one_look_sees_three_quarters_twice(survey):
    """Two covers a point (``looks_per_point``): a look where the worm turns all round, or
    looks from two stations, so that one skipped look loses nothing. Asked for one, the plan
    leaves a quarter of the ring points to a single tight station."""
    once = plan_survey(LAYOUT, ENTRY, HEADING, SurveyParams(looks_per_point=1))
    assert not (survey.twice & ~survey.predicted).any()
    assert survey.twice.mean() > 0.9 > 0.8 > once.twice.mean()
    assert once.predicted.all()


def test_every_leg_of_every_sortie_is_clear(survey):
    """Each leg from where the one before ended, whole strides after a whole 2 degree turn,
    clear (sorties share their first legs: each is checked once)."""
    route, checked = RouteParams(), set()
    for sortie in survey.sorties:
        at, heading = sortie.start, sortie.heading
        for leg in sortie.legs:
            assert np.allclose(leg.start, at)
            assert leg.strides >= 1 and leg.turn_deg % TURN_STEP_DEG == 0
            if id(leg) not in checked:
                assert leg_problem(LAYOUT, route, leg, heading) is None
                checked.add(id(leg))
            at, heading = leg.end, leg.end_heading


def test_every_look_turns_clear_of_the_nozzles_and_the_wall(survey):
    """The farthest turn each way at each stop: its sweep holds every nearer one's."""
    route = RouteParams()
    for sortie in survey.sorties:
        for at, arrival, turns in sortie.stops():
            normal = at / np.linalg.norm(at)
            for turn in {max(turns), min(turns)} - {0.0}:
                leg = Leg(at, rotate(arrival, normal, math.radians(turn)), turn, 0)
                assert leg_problem(LAYOUT, route, leg, arrival) is None


def test_no_sortie_goes_beyond_the_tether_or_its_time(survey):
    limits = SurveyParams()
    for sortie in survey.sorties:
        assert sortie.length <= 2 * limits.tether
        assert 0 < sortie.estimated_s <= limits.max_sortie_s
        assert sortie.looks and all(turns for _, turns in sortie.looks)
        assert all(-1 <= k < len(sortie.legs) for k, _ in sortie.looks)


def test_a_sortie_is_timed_by_its_strides_turns_and_looks(survey):
    limits = SurveyParams()
    sortie = max(survey.sorties, key=lambda s: len(s.legs))
    travel = sum(
        leg.strides * limits.stride_s + abs(leg.turn_deg) * limits.turn_s_per_deg
        for leg in sortie.legs
    )
    looks = sum(limits.station_s(turns) for _, turns in sortie.looks)
    assert sortie.estimated_s == pytest.approx(2 * travel + looks)


def test_the_plan_is_the_same_each_time(survey):
    again = plan_survey(LAYOUT, ENTRY, HEADING)
    assert np.array_equal(again.predicted, survey.predicted)
    assert np.array_equal(again.stations, survey.stations)
    assert len(again.sorties) == len(survey.sorties)
    for a, b in zip(again.sorties, survey.sorties, strict=True):
        assert a.looks == b.looks and a.estimated_s == b.estimated_s
        assert [(leg.turn_deg, leg.strides) for leg in a.legs] == [
            (leg.turn_deg, leg.strides) for leg in b.legs
        ]
        assert all(np.array_equal(p.start, q.start) for p, q in zip(a.legs, b.legs, strict=True))


def test_welds_beyond_a_short_tether_are_refused_by_name():
    with pytest.raises(ParamError) as error:
        plan_survey(LAYOUT, ENTRY, HEADING, SurveyParams(tether=0.5))
    message = str(error.value)
    assert "\n" not in message
    assert "weld_0_3" in message and "weld_3_3" in message
    assert "in focus from no reachable place" in message


def test_a_camera_that_focuses_nowhere_near_the_head_is_refused_for_every_weld():
    """With its sharp range ending 50 mm out, the 67 mm-high camera sees no ring in focus."""
    camera = Camera(focus_min=0.01, focus_max=0.05)
    with pytest.raises(ParamError, match="37 of 37 welds") as error:
        plan_survey(LAYOUT, ENTRY, HEADING, SurveyParams(tether=0.5), camera=camera)
    assert all(name in str(error.value) for name in LAYOUT.weld_names)


def test_an_entry_where_the_worm_does_not_fit_is_refused():
    beside = LAYOUT.feet[0] + np.array([0.08, 0.0, 0.0])
    beside = beside / np.linalg.norm(beside) * LAYOUT.head_radius
    with pytest.raises(ParamError, match="survey: the worm at the entry is"):
        plan_survey(LAYOUT, beside, LAYOUT.surface.forward_at(beside))


@pytest.mark.parametrize(
    "bad",
    [
        {"tether": 0.0},
        {"look_step_deg": 5.0},
        {"max_sortie_s": -1.0},
        {"look_s": 1e9},
        {"looks_per_point": 3},
    ],
)
def test_survey_limits_out_of_range_are_refused(bad):
    with pytest.raises(ParamError, match="survey\\."):
        SurveyParams(**bad)
