"""The whole inspection's grade: sorties joined end to end and graded as one."""

import numpy as np
import pytest

from springworm_sim.params import Params


@pytest.fixture(scope="module")
def one_leg():
    """A one-leg sortie on the head, 1.5 degrees up from the start and back."""
    from springworm_sim.mission.route import read_route
    from springworm_sim.mission.run import fly, reactor_scene
    from springworm_sim.scenes import build_scene

    scene = reactor_scene(build_scene("rpv", Params()))
    return scene, fly(scene, read_route(["27.5 8.2"], scene.vessel), progress=False)


def test_sorties_joined_are_graded_as_one_inspection(one_leg):
    from springworm_sim.mission.campaign import join

    scene, run = one_leg
    joined = join(scene, [run, run], wall_time_s=2 * run.traj.wall_time_s)
    m, one = joined.metrics, run.metrics
    assert m["sorties"] == 2 and len(m["sortie_table"]) == 2
    assert m["sim_time_s"] == pytest.approx(2 * one["sim_time_s"])
    assert m["path_length_mm"] == pytest.approx(2 * one["path_length_mm"])
    # The same poses twice image what one sortie imaged, and were seen twice as long.
    assert m["weld_coverage_mean"] == one["weld_coverage_mean"]
    assert m["welds_covered"] == one["welds_covered"] < m["welds_total"]
    seen = [(a["seen_s"], b["seen_s"]) for a, b in zip(m["welds"], one["welds"], strict=True)]
    assert all(a == pytest.approx(2 * b, abs=0.02) for a, b in seen)
    # Not every weld covered: the inspection is not complete, though the sorties are.
    assert one["completed"] and not m["completed"]
    t = joined.traj.time
    assert len(t) == 2 * len(run.traj.time) and np.all(np.diff(t) > 0)
    assert joined.traj.info["sortie_starts"] == [0, len(run.traj.time)]  # the map's tracks


def test_the_inspection_enters_by_port_2_first_when_the_scene_says_so():
    """``rpv:entry=2``: port 2's survey first, and port 1's of what port 2's fixture hides;
    the two together image every point of every ring."""
    from springworm_sim.mission.campaign import plan_ports
    from springworm_sim.params import Params

    plans = plan_ports("rpv:entry=2", Params())
    assert [p.port for p in plans] == [2, 1]
    assert (
        plans[0].spec == "rpv:entry=2"
        and plans[0].scene.vessel.port is plans[0].scene.vessel.ports[1]
    )
    assert np.any([p.survey.predicted for p in plans], axis=0).all()
    assert len(plans[0].tours) > len(plans[1].tours)
