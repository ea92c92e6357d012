"""The generated model: structure, size and mass, cables, claws and magnets, scenes, files."""

from pathlib import Path

import mujoco
import numpy as np
import pytest

from springworm_sim import kinematics, names
from springworm_sim.export import model_files
from springworm_sim.params import Params, params_toml, with_overrides
from springworm_sim.robot import build_worm
from springworm_sim.robot.cables import cable_runs, cable_tensions
from springworm_sim.robot.claws import standing_height
from springworm_sim.scenes import SCENES, build_scene
from springworm_sim.scenes.base import add_surface, attach_worm, new_world
from springworm_sim.sim.claw_rig import gaps_on_cylinder, pull_off_force

MODELS = Path(__file__).resolve().parents[1] / "models" / "springworm"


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


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_every_scene_compiles_and_steps_without_warnings(params, scene):
    model = build_scene(scene, params).spec.compile()
    data = mujoco.MjData(model)
    data.ctrl[:] = 0.0
    magnets = [
        model.actuator(names.scoped(names.magnet_actuator(c, j))).id
        for c in names.CLAWS
        for j in range(names.MAGNETS_PER_CLAW)
    ]
    data.ctrl[magnets] = 1.0
    for _ in range(int(3.0 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning), [w.number for w in data.warning]
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))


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


def test_claw_bends_onto_a_300_mm_cylinder(params):
    """The sheet is compliant enough for the article's Fig. 1d: with every magnet pulling its
    seated force, every magnet reaches a 300 mm steel cylinder ..."""
    assert np.all(gaps_on_cylinder(params) < 2.5e-4)  # every magnet within 0.25 mm


def test_a_stiff_claw_does_not_conform(params):
    """... because the cantilevers bend: a 3 mm sheet leaves the side magnets off the surface."""
    stiff = with_overrides(params, ["claws.sheet_thickness=0.003"])
    assert np.max(gaps_on_cylinder(stiff)) > 6e-4


def test_claw_seats_every_magnet_on_a_300_mm_cylinder_under_the_force_law(params):
    """Article Fig. 1d with the magnets the rollouts simulate: both claws laid on a 300 mm
    steel cylinder pull all ten magnets within 0.25 mm, the furthest drawn in across about
    1 mm against its cantilever (docs/claw.md)."""
    assert np.all(gaps_on_cylinder(params, force_law=True) < 2.5e-4)


def test_a_short_reach_law_leaves_magnets_off_the_cylinder(params):
    """... because the law reaches: with the pull falling to a quarter within 0.1 mm instead of
    0.5 mm a magnet 1 mm off pulls 1 % of its seated force, and some stay off."""
    short = with_overrides(params, ["claws.air_gap_scale=0.0001"])
    assert np.max(gaps_on_cylinder(short, force_law=True)) > 5e-4


def test_the_claw_holds_the_articles_16_n_on_its_500_mm_sphere(params):
    """The adsorption test (500 mm sphere, 3 mm wall): the claw pulled along the surface at its
    end plate comes off at the article's 16 N (within 10 %), tipping about its lower magnets
    well before it would slide; straight off, the five magnets hold far more."""
    drag = pull_off_force(params)
    assert drag == pytest.approx(16.0, rel=0.1)
    assert pull_off_force(params, load="normal") > 2 * drag


def test_adsorption_falls_with_the_curvature_and_vanishes_with_the_magnets_off(params):
    """Flat steel holds more than the RPV head, which holds more than the 500 mm sphere."""
    forces = [pull_off_force(params, radius) for radius in (None, 2.178, 0.25)]
    assert forces[0] > forces[1] > forces[2]
    off = with_overrides(params, ["claws.magnet_force=0"])
    assert pull_off_force(off, None, load="normal") < 0.5  # the worm's inertia over 1 mm


def test_committed_models_are_current(params):
    """models/springworm/ is what `springworm model` writes with the defaults."""
    files = {**model_files(params), "params.toml": params_toml(params)}
    for name, text in files.items():
        path = MODELS / name
        assert path.exists(), f"{path} missing: run springworm model --out models/springworm"
        assert path.read_text() == text, f"{path} is stale: run springworm model --out {MODELS}"


def test_written_models_are_the_built_ones(params):
    """Loading a written file gives the model that was built: masses, inertias, joints."""
    built = {
        "springworm.xml": build_worm(params).compile(),
        "scene_flat.xml": build_scene("flat", params).spec.compile(),
    }
    for name, model in built.items():
        loaded = mujoco.MjModel.from_xml_path(str(MODELS / name))
        for field in (
            "body_mass",
            "body_inertia",
            "body_ipos",
            "jnt_stiffness",
            "dof_damping",
            "qpos_spring",
            "actuator_gainprm",
            "actuator_biasprm",
            "geom_gap",
        ):
            np.testing.assert_allclose(
                getattr(loaded, field),
                getattr(model, field),
                rtol=1e-5,
                atol=1e-12,
                err_msg=f"{name}: {field}",
            )
