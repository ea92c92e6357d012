"""The claws' magnets and pads: they hold the worm under a steel ceiling, and only steel."""

import mujoco
import numpy as np
import pytest

from springworm_sim import names
from springworm_sim.params import Params, with_overrides
from springworm_sim.robot import build_worm
from springworm_sim.robot.claws import standing_height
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
        model.actuator(names.scoped(names.magnet_actuator(c, j))).id
        for c in names.CLAWS
        for j in range(names.MAGNETS_PER_CLAW)
    ]
    tail = model.body(names.scoped(names.TAIL)).id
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
