"""The fault supervisor: it notices what the drivers measure of a fault, from the readings
alone, adapts as documented, and on a sound robot changes nothing."""

import numpy as np
import pytest

from springworm_sim.control.gaits import build_gait
from springworm_sim.control.supervisor import Supervisor
from springworm_sim.faults import parse_faults
from springworm_sim.interfaces import Command, Observation
from springworm_sim.params import Params
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import build_scene
from springworm_sim.sim import metrics

SECONDS = 8.0


@pytest.fixture(scope="module")
def flat():
    return build_scene("flat", Params())


def _run(flat, *specs: str, supervise: bool = True):
    traj = rollout(
        flat,
        build_gait("forward", flat.params),
        SECONDS,
        progress=False,
        faults=parse_faults(specs),
        supervise=supervise,
    )
    return traj, traj.info.get("faults_detected"), metrics.advance(traj, flat.surface) * 1e3


@pytest.fixture(scope="module")
def sound(flat):
    return _run(flat, supervise=False)


def test_on_a_sound_robot_it_notices_nothing_and_changes_nothing(flat, sound):
    traj, found, _ = _run(flat)
    assert found == []
    np.testing.assert_array_equal(traj.qpos, sound[0].qpos)  # bit for bit


def test_a_dead_magnet_is_noticed_once_and_the_crawl_goes_on(flat, sound):
    _, found, mm = _run(flat, "dead-magnet:claw=tail,index=3")
    assert [(d["kind"], d["claw"], d["index"]) for d in found] == [("dead-magnet", "tail", 3)]
    assert found[0]["time_s"] < 0.6  # in the settle, as soon as the relay has closed
    assert mm > 0.9 * sound[2]


def test_a_slack_cable_is_taken_up_and_the_crawl_goes_on(flat, sound):
    _, found, mm = _run(flat, "slack-cable:cable=1,length=0.003")
    assert [d["kind"] for d in found] == ["slack-cable"]
    assert found[0]["cable"] == 1 and 1.0 <= found[0]["take_up_mm"] <= 3.5
    assert mm > 0.9 * sound[2]


def test_a_broken_cable_stops_the_worm_holding_with_both_claws(flat):
    traj, found, _ = _run(flat, "broken-cable:cable=2,at=3")
    kinds = [d["kind"] for d in found]
    assert kinds == ["broken-cable", "stopped"] and found[0]["cable"] == 2
    stop = found[1]["time_s"]
    assert 3.0 < stop < 6.0
    after = traj.time > stop + 0.1
    assert traj.magnets_on["head"][after].all() and traj.magnets_on["tail"][after].all()
    assert not metrics.fell(traj, flat.surface)


def test_a_relay_stuck_open_stops_the_worm_before_the_other_claw_lets_go(flat):
    traj, found, _ = _run(flat, "stuck-relay:claw=tail,state=off,at=3")
    assert [d["kind"] for d in found] == ["stuck-relay", "stopped"]
    assert found[0]["claw"] == "tail" and found[0]["state"] == "off"
    after = traj.time > found[0]["time_s"]
    assert traj.magnets_on["head"][after].all()  # the head kept on: the worm stays held
    assert not metrics.fell(traj, flat.surface)


class _Still:
    """A controller that asks for the same command every period."""

    name, direction, phase_log, cycles, cycle_log, finished = "still", "forward", [], 0, [], False

    def __init__(self, head_on: bool, tail_on: bool) -> None:
        self.command = Command(np.zeros(4), head_on, tail_on)

    def __call__(self, t, dt, obs):
        return self.command


def _observe(current, tension=(5.0, 5.0, 5.0, 5.0)):
    return Observation(
        np.eye(3), coil_current=np.array(current, float), cable_tension=np.array(tension)
    )


def test_a_relay_welded_shut_is_noticed_from_the_currents():
    supervisor = Supervisor(_Still(True, False), Params())
    for k in range(10):  # the tail told off, its coils still drawing
        supervisor(k * 0.005, 0.005, _observe([1.0] * 10))
    assert supervisor.stopped and supervisor.detected[0]["state"] == "on"
    assert supervisor.detected[0]["claw"] == "tail"
    last = supervisor(0.1, 0.005, _observe([1.0] * 10))
    assert last.head_on and last.tail_on and supervisor.finished
