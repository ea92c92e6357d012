"""The cable drive: reels that pull but never push, the servo's compliance and force limit, and
cables that follow the constant-curvature formula."""

import mujoco
import numpy as np
import pytest

from springworm_sim import kinematics, names
from springworm_sim.params import Params, with_overrides
from springworm_sim.robot import build_worm
from springworm_sim.robot.cables import cable_runs, cable_tensions


def test_reels_pull_but_never_push(params, robot_model):
    m, r = robot_model, params.cables.reel_radius
    for i in range(1, 5):
        a = m.actuator(names.reel(i))
        assert a.trnid[0] == m.joint(names.reel_joint(i)).id  # the servo drives the reel alone
        assert a.gear[0] == pytest.approx(-1 / r)  # actuator length: -wound in / r (rad)
        assert a.forcerange[0] == pytest.approx(-params.cables.force_limit * r)
        cable = m.tendon(names.cable(i))  # taut at its fixed length: the limit
        assert m.tendon_limited[cable.id] and m.tendon_range[cable.id, 0] == 0.0


def test_reel_angle_pays_out_cable(params):
    """Commanding a reel angle changes the cable's run by r x angle (servo stretch aside),
    and a slack cable pushes nothing."""
    model = build_worm(params, bench=True, head_load=False).compile()
    model.opt.gravity[:] = 0
    data = mujoco.MjData(model)
    r = params.cables.reel_radius
    pull = -0.010 / r  # wind in 10 mm of every cable
    data.ctrl[:4] = pull
    for _ in range(3000):
        mujoco.mj_step(model, data)
    tension = -data.actuator_force[:4] / r
    assert np.all(tension > 1.0)  # the spring resists: the cables are taut
    limit = data.efc_type == mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON
    np.testing.assert_allclose(data.efc_force[limit], tension, rtol=1e-3)  # servo = cable
    np.testing.assert_allclose(cable_tensions(model)(data), tension, rtol=1e-3)  # the gauge
    stretch = tension / params.cables.stiffness  # the servo's series compliance
    expected = params.backbone.rest_length - 0.010 + stretch
    # The taut cable's own constraint row adds at most an eighth of the servo's stretch.
    np.testing.assert_allclose(cable_runs(model)(data), expected, atol=stretch.max() / 8)
    # Cables are pull-only: paying out beyond slack gives zero force, not a push.
    data.ctrl[:4] = 0.05 / r
    for _ in range(2000):
        mujoco.mj_step(model, data)
    assert not np.any(data.efc_type == mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON)
    np.testing.assert_allclose(data.actuator_force[:4], 0.0, atol=1e-6)
    np.testing.assert_array_equal(cable_tensions(model)(data), 0.0)


@pytest.mark.parametrize("damping, rings", [(0.0, True), (100.0, False)])
def test_a_reel_driven_into_its_force_limit_settles_with_the_motors_damping(params, damping, rings):
    """At a 2 ms step a reel paying out 50 mm at once hits its servo's force limit, where the
    clamped servo is explicit: on its own it jumps over the servo's +-2 mm linear range every
    step and rings between the limits for ever; the motor's damping on the reel, outside the
    clamp, settles it (docs/speed.md)."""
    p = with_overrides(params, ["sim.timestep=0.002", f"cables.reel_damping={damping}"])
    model = build_worm(p, bench=True, head_load=False).compile()
    model.opt.gravity[:] = 0
    data = mujoco.MjData(model)
    data.ctrl[:4] = 0.05 / p.cables.reel_radius
    for _ in range(1000):  # 2 s
        mujoco.mj_step(model, data)
    limit = model.actuator_forcerange[:4, 1]
    assert np.all(np.abs(data.actuator_force[:4]) == limit) == rings
    assert rings or np.allclose(data.actuator_force[:4], 0.0, atol=1e-6)


def _set_arc_pose(
    model: mujoco.MjModel, data: mujoco.MjData, params: Params, l: float, theta: float, phi: float
) -> None:
    """Put the chain on a constant-curvature arc: equal bend and length on every element."""
    n_el = params.backbone.segments + 1
    bend = np.zeros(4)
    axis = np.array([-np.sin(phi), np.cos(phi), 0.0])  # bending towards phi tilts z this way
    mujoco.mju_axisAngle2Quat(bend, axis, theta / n_el)
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, bend)
    rx, ry, rz = _xyz_euler(mat.reshape(3, 3))
    h0 = params.backbone.rest_length / n_el
    for k in range(1, n_el + 1):
        for dof, value in (("pitch", rx), ("yaw", ry), ("twist", rz), ("axial", l / n_el - h0)):
            data.qpos[model.joint(names.backbone_joint(k, dof)).qposadr[0]] = value
    mujoco.mj_forward(model, data)


def _xyz_euler(R: np.ndarray) -> tuple[float, float, float]:
    """Angles (a, b, c) with R = Rx(a) Ry(b) Rz(c): the order of the chain's hinges."""
    b = np.arcsin(np.clip(R[0, 2], -1, 1))
    a = np.arctan2(-R[1, 2], R[2, 2])
    c = np.arctan2(-R[0, 1], R[0, 0])
    return a, b, c


@pytest.mark.parametrize(
    ("theta_deg", "phi_deg"), [(0, 0), (30, 180), (45, 90), (60, 33), (90, 250)]
)
def test_simulated_cables_follow_the_constant_curvature_formula(params, theta_deg, phi_deg):
    bb = params.backbone
    model = build_worm(params, bench=True).compile()
    data = mujoco.MjData(model)
    l, theta, phi = 0.95 * bb.rest_length, np.radians(theta_deg), np.radians(phi_deg)
    _set_arc_pose(model, data, params, l, theta, phi)
    # The chain's pivots lie on the arc of the elements' mean length ...
    n_el = bb.segments + 1
    cb = params.cables
    theory = kinematics.arc_to_cable_deltas(
        l, theta, phi, a=cb.hole_x, b=cb.hole_y, l0=bb.rest_length
    )
    measured = cable_runs(model)(data) - bb.rest_length
    # ... and the cables run straight between sites, an element of bend a shortening each by
    # h (1 - cos a/2) + d (a - 2 sin a/2) ~ h a^2/8 + d a^3/24 more than the arc does.
    d_max = np.hypot(cb.hole_x, cb.hole_y)
    chord = l * theta**2 / (8 * n_el**2) + d_max * theta**3 / (24 * n_el**2) + 2e-5
    np.testing.assert_allclose(measured, theory, atol=chord)
    assert np.allclose(measured[0] + measured[2], measured[1] + measured[3], atol=chord)
    # The head plate sits where the forward kinematics puts it.
    head = data.sensor(names.HEAD_POS_SENSOR).data
    pose = kinematics.arc_to_head_pose(l, theta, phi)
    np.testing.assert_allclose(head, pose[:3, 3], atol=0.6e-3)
