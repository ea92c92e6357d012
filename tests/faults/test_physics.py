"""Each fault in the physics, against what it should change and nothing else: the model's copy,
the magnets' commands and readings, the reels' play, the snapping cable, the push, the IMU."""

import math

import mujoco
import numpy as np
import pytest

from springworm_sim import names
from springworm_sim.faults import parse_fault, parse_faults
from springworm_sim.params import ParamError, Params, with_overrides
from springworm_sim.robot.cables import cable_tensions
from springworm_sim.scenes import build_scene
from springworm_sim.sim.faults import FaultRig, Relay, faulted_model
from springworm_sim.sim.simulation import Simulation


@pytest.fixture(scope="module")
def flat():
    return build_scene("flat", Params())


@pytest.fixture(scope="module")
def model(flat):
    return flat.spec.compile()


def _settled(flat, model, *specs: str) -> Simulation:
    sim = Simulation(flat, model=model, faults=parse_faults(specs), monitor=True)
    sim.settle()
    sim.sense()
    return sim


def test_model_faults_change_a_copy_only(model):
    friction, ranges = model.geom_friction.copy(), model.tendon_range.copy()
    faults = parse_faults(
        ["friction:scale=0.5", "slack-cable:cable=3,length=0.004", "mass:scale=1.2"]
    )
    copy = faulted_model(model, faults)
    np.testing.assert_allclose(copy.geom_friction[:, 0], 0.5 * friction[:, 0])
    cable = model.tendon(names.cable(3)).id
    assert copy.tendon_range[cable, 1] == pytest.approx(ranges[cable, 1] + 0.004)
    worm = model.body_rootid == model.body_rootid[model.body(names.TAIL).id]
    np.testing.assert_allclose(copy.body_mass[worm], 1.2 * model.body_mass[worm])
    np.testing.assert_array_equal(copy.body_mass[~worm], model.body_mass[~worm])
    np.testing.assert_array_equal(model.geom_friction, friction)  # the original untouched
    np.testing.assert_array_equal(model.tendon_range, ranges)


def test_a_dead_magnet_seats_but_pulls_nothing_and_draws_no_current(flat, model):
    sim = _settled(flat, model, "dead-magnet:claw=head,index=2")
    dead = model.actuator(names.magnet_actuator("head", 2)).id
    alive = model.actuator(names.magnet_actuator("head", 1)).id
    assert sim.data.ctrl[dead] == 0.0 and sim.data.ctrl[alive] > 0.9
    current = sim.obs.coil_current
    assert current[2] == 0.0 and current.sum() == 9.0
    assert sim.obs.magnets_seated["head"] == 5  # its pad still sits on the steel


def test_the_drivers_are_read_only_where_a_supervisor_watches(flat, model):
    unwatched = Simulation(flat, model=model).obs
    assert unwatched.coil_current is None and unwatched.cable_tension is None
    watched = Simulation(flat, model=model, monitor=True).obs
    np.testing.assert_array_equal(watched.coil_current, np.ones(10))
    assert watched.cable_tension.shape == (4,)


def test_a_weak_magnet_pulls_its_fraction(flat, model):
    sim = _settled(flat, model, "weak-magnet:claw=tail,index=0,fraction=0.4")
    weak = model.actuator(names.magnet_actuator("tail", 0)).id
    full = model.actuator(names.magnet_actuator("tail", 1)).id
    assert sim.data.ctrl[weak] == pytest.approx(0.4 * sim.data.ctrl[full], rel=0.02)
    assert sim.obs.coil_current[5] == 1.0  # its coil draws its rated current


def test_paint_is_an_air_gap_in_every_magnets_law(flat, model):
    sim = _settled(flat, model, "paint:gap=0.0003")
    claws = flat.params.claws
    expected = claws.pull_at(0.0003)  # seated on the paint: the gap is the paint's alone
    np.testing.assert_allclose(sim.plant.pull, expected, rtol=0.01)


def test_paint_needs_the_law_in_python():
    scene = build_scene("flat", with_overrides(Params(), ["claws.gap_levels=8"]))
    with pytest.raises(ParamError, match="paint: needs the force-gap law in Python"):
        Simulation(scene, faults=parse_faults(["paint"]))


def test_a_relay_sticks_at_its_first_switch_after_its_time():
    relay = Relay(at=1.0, state=False)
    assert relay(0.5, True) and not relay(0.6, False) and relay(0.7, True)  # before: follows
    assert relay(1.2, True)  # no switch yet: still follows
    assert not relay(1.3, False)  # the switch: sticks open
    assert not relay(1.4, True) and not relay(2.0, True)


def test_reel_backlash_loses_its_play_at_each_reversal(model):
    rig = FaultRig(model, Params(), parse_faults(["reel-backlash:angle_deg=4"]))
    play = math.radians(4)
    out = [rig.reels(np.full(4, a))[0] for a in (0.0, -0.5, -0.5, -0.2)]
    assert out[1] == pytest.approx(-0.5 + play / 2)  # winding in: behind by half the play
    assert out[2] == out[1]
    assert out[3] == pytest.approx(-0.2 - play / 2)  # reversed: the play taken up first


def test_a_broken_cable_takes_no_load_from_its_time(flat):
    sim = Simulation(flat, faults=parse_faults(["broken-cable:cable=2,at=0.6"]))
    tension = cable_tensions(sim.model)
    wound = np.full(4, -0.004 / flat.params.cables.reel_radius)  # every cable 4 mm in
    for t_end, loaded in ((0.55, True), (0.8, False)):
        while sim.data.time < t_end:
            sim.apply(wound, True, True)
            sim.advance(sim.control_every)
        assert bool(tension(sim.data)[1] > 0.5) == loaded
        assert tension(sim.data)[0] > 0.5  # the others still pull


def test_a_push_acts_in_its_window_only(model):
    rig = FaultRig(model, Params(), parse_faults(["push:force=3,at=1,duration=0.5,direction=-y"]))
    data = mujoco.MjData(model)
    for t, expected in ((0.9, 0.0), (1.2, -3.0), (1.6, 0.0)):
        data.time = t
        rig.act(data)
        assert data.xfrc_applied[rig.push_body, 1] == expected
        assert np.count_nonzero(data.xfrc_applied) == (expected != 0)


def test_imu_noise_has_the_stated_spread(model):
    rig = FaultRig(model, Params(), parse_faults(["imu-noise:angle_deg=2"]), seed=3)
    angles = []
    for _ in range(2000):
        noisy = rig.imu(np.eye(3))
        angles.append(math.degrees(math.atan2(noisy[1, 0], noisy[0, 0])))  # about z
    assert np.std(angles) == pytest.approx(2.0, rel=0.1)
    first, second = (
        FaultRig(model, Params(), parse_faults(["imu-noise:angle_deg=2"]), seed=3) for _ in range(2)
    )
    np.testing.assert_array_equal(first.imu(np.eye(3)), second.imu(np.eye(3)))  # by the seed


def test_no_fault_leaves_the_plant_as_it_was(flat, model):
    """The plant's commands with no faults are bit for bit those of a run without the rig."""
    plain = _settled(flat, model)
    rigged = Simulation(flat, model=model, faults=(parse_fault("friction:scale=1"),))
    rigged.settle()
    np.testing.assert_array_equal(plain.data.qpos, rigged.data.qpos)
