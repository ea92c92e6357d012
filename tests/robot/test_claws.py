"""The claws' magnets and pads: they hold the worm under a steel ceiling, and only steel."""

import mujoco
import numpy as np
import pytest

from springworm_sim import names
from springworm_sim.params import Params, with_overrides
from springworm_sim.robot import build_worm
from springworm_sim.robot.claws import standing_height
from springworm_sim.scenes import build_scene
from springworm_sim.scenes.base import add_surface, attach_worm, new_world


def _ceiling_world(params: Params, ferromagnetic: bool) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """The worm upside down under a ceiling, magnets touching it."""
    world = new_world("ceiling", params)
    add_surface(
        world.worldbody,
        params,
        ferromagnetic,
        name="ceiling",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=[0.1, 0, 0.3],
        size=[0.5, 0.5, 0.005],
    )
    # Upside down: body y0 (up) points to world -z, z0 forward along +x.
    attach_worm(
        world,
        params,
        0.0,
        np.array([0.0, 0.0, 0.295 - standing_height(params)]),
        quat=(0.5, -0.5, 0.5, -0.5),
    )
    model = world.compile()
    return model, mujoco.MjData(model)


def _hang(params: Params, ferromagnetic: bool, on: float, seconds: float = 1.5) -> float:
    """How far (m) the worm dropped after hanging from the ceiling for ``seconds``."""
    model, data = _ceiling_world(params, ferromagnetic)
    magnets = [
        model.actuator(names.magnet_actuator(c, j)).id
        for c in names.CLAWS
        for j in range(names.MAGNETS_PER_CLAW)
    ]
    tail = model.body(names.TAIL).id
    mujoco.mj_forward(model, data)
    z0 = data.xpos[tail, 2]
    for _ in range(int(seconds / model.opt.timestep)):
        data.ctrl[magnets] = on
        mujoco.mj_step(model, data)
    return z0 - data.xpos[tail, 2]


def test_magnets_hold_the_worm_under_a_steel_ceiling(params):
    assert _hang(params, ferromagnetic=True, on=1.0) < 0.003


def test_magnets_off_the_worm_falls(params):
    assert _hang(params, ferromagnetic=True, on=0.0) > 0.05


def test_magnets_do_not_pull_on_non_magnetic_surfaces(params):
    assert _hang(params, ferromagnetic=False, on=1.0) > 0.05


def test_one_pad_per_magnet_sits_at_its_face_centre_and_holds(params):
    """The cheaper contact option: one pad a magnet, on the magnet's axis; it still holds."""
    one = with_overrides(params, ["claws.pads_per_magnet=1"])
    m = build_worm(one).compile()
    for c in names.CLAWS:
        for j in range(names.MAGNETS_PER_CLAW):
            body = m.body(names.magnet(c, j)).id
            pads = [g for g in range(m.ngeom) if m.geom_bodyid[g] == body and m.geom_contype[g]]
            assert len(pads) == 1
            assert m.geom_pos[pads[0]][[0, 2]] == pytest.approx([0.0, 0.0], abs=1e-12)
    assert _hang(one, ferromagnetic=True, on=1.0) < 0.003


def test_weak_magnets_cannot_hold(params):
    """Ten magnets must carry 6.6 N: at 0.3 N each they let go."""
    weak = with_overrides(params, ["claws.magnet_force=0.3"])
    assert _hang(weak, ferromagnetic=True, on=1.0) > 0.05


BANDED = with_overrides(Params(), ["claws.gap_levels=8"])


def test_gap_bands_step_within_a_factor_of_the_force_law():
    """The nested gaps pull the law in steps: the seated force at contact, and within the
    bands' factor (1.34 at 8) of the law at 0.1, 0.5, 1 and 2 mm; one band pulls the seated
    force across the whole contact gap."""
    claws = BANDED.claws
    gaps = np.array([1e-4, 5e-4, 1e-3, 2e-3])
    ratio = claws.stepped_pull_at(gaps) / claws.pull_at(gaps)
    assert claws.stepped_pull_at(0.0) == pytest.approx(1.0)
    assert np.all((ratio > 1 / 1.35) & (ratio < 1.35)), ratio
    assert claws.stepped_pull_at(claws.contact_gap * 1.01) == 0.0
    assert np.all(Params().claws.stepped_pull_at(gaps) == 1.0)


@pytest.mark.parametrize("gap", [5e-5, 3e-4, 7e-4, 1.5e-3, 3e-3])
def test_the_model_pulls_the_stepped_law_by_itself(gap):
    """With the bands in the model, a magnet lifted ``gap`` off flat steel pulls, through the
    actuators that find steel within their gap, the stepped law's force: no Python in it."""
    model = build_scene("flat", BANDED).spec.compile()
    data = mujoco.MjData(model)
    data.qpos[2] += gap  # the free root: the whole worm lifted, every pad ``gap`` off
    mujoco.mj_forward(model, data)
    for j in range(names.MAGNETS_PER_CLAW):
        actuators = [names.magnet_actuator("tail", j)] + [
            names.magnet_band("tail", j, k, p)
            for k in range(BANDED.claws.gap_levels - 1)
            for p in range(BANDED.claws.pads_per_magnet)
        ]
        pulling = sum(
            model.actuator(a).gainprm[0]
            for a in actuators
            if data.moment_rownnz[model.actuator(a).id] > 0  # it found steel within its gap
        )
        expected = BANDED.claws.magnet_force * BANDED.claws.stepped_pull_at(gap)
        assert pulling == pytest.approx(expected), (j, pulling, expected)
