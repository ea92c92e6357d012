"""The generated model files: the committed ones are current, and loading one gives the model
that was built."""

import mujoco
import numpy as np
import pytest

from springworm_sim import names
from springworm_sim.export import ROBOT_FILE, model_files, scene_file
from springworm_sim.params import Params, params_toml
from springworm_sim.robot import build_worm
from springworm_sim.robot.claws import standing_height
from springworm_sim.scenes import SCENES, build_scene
from tests.repo import ROOT

MODELS = ROOT / "models" / "springworm"


def test_committed_models_are_current(params):
    """models/springworm/ is what `springworm model` writes with the defaults."""
    files = {**model_files(params), "params.toml": params_toml(params)}
    for name, text in files.items():
        path = MODELS / name
        assert path.exists(), f"{path} missing: run springworm model --out models/springworm"
        assert path.read_text() == text, f"{path} is stale: run springworm model --out {MODELS}"


SCENE_FIELDS = (
    "body_mass",
    "body_inertia",
    "body_ipos",
    "jnt_stiffness",
    "dof_damping",
    "actuator_gainprm",
    "actuator_biasprm",
    "geom_gap",
    "pair_gap",
    "key_qpos",
    "key_ctrl",
    "key_act",
)


def test_written_models_are_the_built_ones(params):
    """Loading a written file gives the model that was built: masses, inertias, joints, the
    gaps and pairs of the force law, the home keyframe. (The files hold 6 significant digits.)"""
    built = {"springworm.xml": build_worm(params).compile()}
    built |= {scene_file(name): build_scene(name, params).spec.compile() for name in SCENES}
    for name, model in built.items():
        loaded = mujoco.MjModel.from_xml_path(str(MODELS / name))
        assert (loaded.nbody, loaded.ngeom, loaded.nu, loaded.npair, loaded.nkey) == (
            model.nbody,
            model.ngeom,
            model.nu,
            model.npair,
            model.nkey,
        ), name
        for field in SCENE_FIELDS:
            np.testing.assert_allclose(
                getattr(loaded, field),
                getattr(model, field),
                rtol=1e-5,
                atol=1e-9,
                err_msg=f"{name}: {field}",
            )


def test_each_scene_includes_the_robot_once():
    """Menagerie's layout: springworm.xml is the robot; a scene file includes it and holds
    none of it (no robot body, actuator or tendon of its own) but its home keyframe."""
    robot = (MODELS / ROBOT_FILE).read_text()
    assert '<joint name="root" type="free"' in robot
    for name in SCENES:
        text = (MODELS / scene_file(name)).read_text()
        assert f'<include file="{ROBOT_FILE}" />' in text, name
        assert '<body name="tail"' not in text and "<actuator" not in text, name
        assert '<key name="home"' in text, name
    assert all(
        "/" not in n
        for n in mujoco.MjModel.from_xml_path(str(MODELS / "scene_rpv.xml"))
        .names.decode()
        .split("\x00")
    )


@pytest.mark.parametrize("scene", ["wall", "pipe", "sphere"])
def test_plain_mujoco_holds_the_worm_from_home(scene):
    """No code of ours: plain mujoco stepping the scene file from its home keyframe (magnets on)
    keeps the worm on the wall, the pipe and the sphere for 5 s."""
    model = mujoco.MjModel.from_xml_path(str(MODELS / scene_file(scene)))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(names.HOME_KEY).id)
    mujoco.mj_forward(model, data)
    start = data.xpos.copy()
    mujoco.mj_step(model, data, nstep=round(5.0 / model.opt.timestep))
    drift = np.linalg.norm(data.xpos - start, axis=1).max()
    assert drift < 0.003, f"{scene}: the worm moved {drift * 1000:.1f} mm in 5 s"


def test_the_worm_attaches_into_a_pymjcf_arena():
    """dm_control's PyMJCF loads every file, and the worm goes into a user's own arena as
    models/springworm/README.md shows: its free joint off, attached on a free frame, it steps
    and comes to rest on the arena's steel floor."""
    from dm_control import mjcf

    for path in sorted(MODELS.glob("*.xml")):
        mjcf.Physics.from_mjcf_model(mjcf.from_path(str(path)))
    arena = mjcf.RootElement(model="arena")
    arena.worldbody.add("geom", type="plane", size=[1, 1, 0.1], conaffinity=15)
    worm = mjcf.from_path(str(MODELS / ROBOT_FILE))
    worm.find("joint", "root").remove()
    arena.attach(worm).add("freejoint")
    physics = mjcf.Physics.from_mjcf_model(arena)
    standing = standing_height(Params())
    physics.data.qpos[2] = standing  # the frame's free joint: the tail frame O0 at its height
    for _ in range(500):
        physics.step()
    tail = physics.named.data.xpos["springworm/tail"]
    assert abs(tail[2] - standing) < 0.002, tail
