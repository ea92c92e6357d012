"""The whole inspection's plan: the survey by each port, its chains packed into tours."""

import numpy as np
import pytest

from springworm_sim.mission.coverage import ring_coverage
from springworm_sim.mission.survey_params import SurveyParams
from springworm_sim.mission.tour import PORT_S, REALIGN_STRIDES
from springworm_sim.mission.viewpoint import camera_pose, way_in
from springworm_sim.params import Params


@pytest.fixture(scope="module")
def plans():
    """The plan of the article's head by its ports."""
    from springworm_sim.mission.campaign import plan_ports

    return plan_ports("rpv", Params())


def test_every_chain_is_flown_once_and_tours_keep_to_the_sortie_time(plans):
    limit = SurveyParams().max_sortie_s
    for plan in plans:
        survey, tours = plan.survey, plan.tours
        assert sorted(n for t in tours for n in t.chains) == list(range(len(survey.sorties)))
        assert all(t.estimated_s <= limit for t in tours if len(t.chains) > 1)
        # Together they save travel: the chains' shared legs and the port are flown fewer times.
        own = PORT_S + 2 * REALIGN_STRIDES * SurveyParams().stride_s  # in, out, back on line
        alone = sum(s.estimated_s + own for s in survey.sorties)
        assert sum(t.estimated_s for t in tours) <= alone
    assert sum(t.estimated_s for t in plans[0].tours) < 0.8 * sum(
        s.estimated_s + PORT_S for s in plans[0].survey.sorties
    )


def test_port_1s_fixture_hides_part_of_two_rings_which_sorties_by_port_2_see(plans):
    first, second = plans  # the article's head needs both ports
    hidden = ~first.survey.predicted
    assert 0 < hidden.sum() <= 8  # the deck and its guides, 45 mm tall, hide 7 points
    assert {first.scene.vessel.labels[k] for k in np.flatnonzero(hidden.any(axis=1))} == {
        "6_3",
        "6_4",
    }  # the two nozzles either side of port 1
    assert second.survey.predicted.all()


def test_the_tours_looks_and_the_ways_in_image_every_point_of_every_ring(plans):
    """Each port's looks and way in, with that port's fixture in place (it moves with the
    worm: the other port's guides hide nothing then)."""
    seen = np.zeros((37, 36), bool)
    for plan in plans:
        looks = [g for t in plan.tours for g in t.goals if g.look is not None]
        for positions, frames in (
            way_in(plan.scene.vessel),
            camera_pose(np.array([g.point for g in looks]), np.array([g.look for g in looks])),
        ):
            seen |= ring_coverage(positions, frames, plan.scene.vessel)
    assert seen.all()


def test_a_tour_flies_each_leg_out_once_and_back_once_and_ends_back_on_its_way_in(plans):
    for plan in plans:
        entry, heading = plan.scene.vessel.inside, plan.survey.sorties[0].heading
        for tour in plan.tours:
            moves = [g for g in tour.goals if g.look is None]
            # every leg out and back, and the leg that puts the worm back on its way in
            assert sum(not g.backward for g in moves) == len(tour.legs) + 1
            assert sum(g.backward for g in moves) == len(tour.legs) + 1
            face, out, back = tour.goals[-3:]
            np.testing.assert_allclose(face.point, entry)
            np.testing.assert_allclose(face.look, heading)  # facing the way it came in
            ahead = out.point - entry
            assert not out.backward and out.steer and back.backward and back.steer
            assert np.linalg.norm(ahead) == pytest.approx(REALIGN_STRIDES * 0.034, rel=0.01)
            assert ahead @ heading > 0.99 * np.linalg.norm(ahead)
            np.testing.assert_allclose(back.point, entry)


def test_a_revisit_plans_sorties_to_what_the_footage_missed_and_none_when_nothing_is(plans):
    """After the sorties the operator reviews the footage: a revisit plans only the ring
    points not yet imaged (here a gap in 6_2, near the wall, and one in 4_6), in a sortie or
    few, by the other port first in an odd round (the first port's looks have just missed
    them), whose looks image them; with nothing missed it plans nothing."""
    from springworm_sim.mission.campaign import _flown_before, plan_ports

    labels = plans[0].scene.vessel.labels
    seen = np.any([p.survey.predicted for p in plans], axis=0)
    missed = np.zeros_like(seen)
    missed[labels.index("6_2"), 30:] = True
    missed[labels.index("4_6"), :10] = True
    more = plan_ports("rpv", Params(), seen & ~missed, round=1)
    assert more[0].port == 2 and {p.round for p in more} == {1}
    assert 1 <= sum(len(p.tours) for p in more) <= 3
    images = seen & ~missed
    for revisit in more:
        layout = revisit.scene.vessel
        images |= ring_coverage(*way_in(layout), layout)
        for tour in revisit.tours:
            looks = [g for g in tour.goals if g.look is not None]
            points, headings = np.array([g.point for g in looks]), np.array([g.look for g in looks])
            images |= ring_coverage(*camera_pose(points, headings), layout)
    assert images.all()
    assert sum(t.estimated_s for p in more for t in p.tours) < 0.25 * sum(
        t.estimated_s for p in plans for t in p.tours
    )
    assert plan_ports("rpv", Params(), np.ones_like(seen), round=1) == ()
    # The even rounds go in by the first port first, as the plan; the same gaps in a later
    # odd round plan the same sorties, which are not flown again (the flight is
    # deterministic: it would image nothing new).
    assert plan_ports("rpv", Params(), seen & ~missed, round=2)[0].port == 1
    assert _flown_before(plan_ports("rpv", Params(), seen & ~missed, round=3), [*plans, *more])
    assert not _flown_before(more, plans)
