"""The assembled worm: its size and mass are the article's, and its parts are all there and wired
(cables through every segment, reels, magnets pulling through their pads, camera and lamp)."""

import mujoco
import numpy as np
import pytest

from springworm_sim import names


def robot_extent(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """Size (m) of the box around every visible geom, in the world frame."""
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    for g in range(model.ngeom):
        if model.geom_group[g] == names.GROUP_COLLISION:
            continue
        centre, half = model.geom_aabb[g][:3], model.geom_aabb[g][3:]
        pts = data.geom_xpos[g] + (centre + corners * half) @ data.geom_xmat[g].reshape(3, 3).T
        lo, hi = np.minimum(lo, pts.min(0)), np.maximum(hi, pts.max(0))
    return hi - lo


def test_size_and_mass_are_the_articles(params, robot_model):
    data = mujoco.MjData(robot_model)
    mujoco.mj_forward(robot_model, data)
    length, width, height = robot_extent(robot_model, data) * 1e3
    assert length == pytest.approx(206, abs=2)
    assert width == pytest.approx(65, abs=2)
    assert height == pytest.approx(75, abs=2)
    assert robot_model.body_subtreemass[robot_model.body(names.TAIL).id] == pytest.approx(0.670)
    head = robot_model.body(names.HEAD).id
    # Everything from the head plate on: 283 g of claw and motors plus half an element of wire.
    wire_share = params.backbone.mass / (params.backbone.segments + 1) / 2
    assert robot_model.body_subtreemass[head] == pytest.approx(0.283 + wire_share)


def test_structure(params, robot_model):
    m, n = robot_model, params.backbone.segments
    assert all(m.body(names.segment(k)).id > 0 for k in range(1, n + 1))
    assert m.ntendon == 4 and m.nu == 4 + 10
    for i in range(1, 5):
        # Each cable runs through a site on the tail, every segment and the head, to its reel.
        assert m.tendon_num[m.tendon(names.cable(i)).id] == n + 3
    adhesion = [a for a in range(m.nu) if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_BODY]
    assert len(adhesion) == 10
    for a in adhesion:
        body = m.actuator_trnid[a, 0]
        geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] == body]
        pads = [g for g in geoms if m.geom_contype[g] or m.geom_conaffinity[g]]
        # The magnet pulls through its pads, and they touch only ferromagnetic surfaces.
        assert len(pads) == params.claws.pads_per_magnet
        assert all(m.geom_contype[g] == names.FERRO_BIT for g in pads)
        assert all(m.geom_conaffinity[g] == 0 for g in pads)
        assert all(m.geom_gap[g] == params.claws.contact_gap for g in pads)
        assert m.actuator_gainprm[a, 0] == pytest.approx(params.claws.magnet_force)
        # The relay: 95 % of a switch within the relay delay.
        assert m.actuator_dynprm[a, 0] == pytest.approx(params.claws.relay_delay / 3)
    # Visual spring geoms never collide.
    spring = [g for g in range(m.ngeom) if m.geom_group[g] == names.GROUP_SPRING]
    assert len(spring) > 4 * params.backbone.active_coils
    assert all(m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0 for g in spring)
    assert m.camera(names.HEAD_CAMERA).id >= 0 and m.light(names.HEAD_LAMP).id >= 0
