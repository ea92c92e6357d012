"""The whole inspection's grade: sorties joined end to end and graded as one."""

import re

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


@pytest.fixture(scope="module")
def by_port_2():
    """The plan of the inspection that enters by port 2 first."""
    from springworm_sim.mission.campaign import plan_ports

    return plan_ports("rpv:entry=2", Params())


def test_the_inspection_enters_by_port_2_first_when_the_scene_says_so(by_port_2):
    """``rpv:entry=2``: port 2's survey first, and port 1's of what port 2's fixture hides;
    the two together image every point of every ring."""
    plans = by_port_2
    assert [p.port for p in plans] == [2, 1]
    assert (
        plans[0].spec == "rpv:entry=2"
        and plans[0].scene.vessel.port is plans[0].scene.vessel.ports[1]
    )
    assert np.any([p.survey.predicted for p in plans], axis=0).all()
    assert len(plans[0].tours) > len(plans[1].tours)


def test_the_sortie_table_names_each_sorties_port_and_round_and_the_report_shows_it(
    one_leg, by_port_2, monkeypatch, tmp_path
):
    """The whole inspection's bookkeeping, on the plan by port 2 first, each sortie flown as
    the one leg (the flights themselves take an hour: ``springworm bench --only rpv_full``)."""
    from springworm_sim.mission import campaign
    from springworm_sim.mission.report import report_markdown

    scene, run = one_leg
    monkeypatch.setattr(campaign, "plan_ports", lambda *args: list(by_port_2))
    monkeypatch.setattr(campaign, "_flown", lambda params, sorties, *rest: [run] * len(sorties))
    done = campaign.inspect_head("rpv:entry=2", Params(), progress=False, revisits=0)
    table = done.campaign.joined.metrics["sortie_table"]
    assert [row["port"] for row in table] == [p.port for p in by_port_2 for _ in p.tours]
    assert {row["round"] for row in table} == {0}
    text = report_markdown(scene, done.campaign.joined, tmp_path / "r.md")
    rows = [line for line in text.splitlines() if re.match(r"\| \d+ \| [12] \| 0 \| ", line)]
    assert len(rows) == len(table) and "## Sorties" in text
    assert f"| `sim_time_s` | {done.campaign.joined.metrics['sim_time_s']:.0f} |" in text
