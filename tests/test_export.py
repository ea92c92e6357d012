"""The generated model files: the committed ones are current, and loading one gives the model
that was built."""

import mujoco
import numpy as np

from springworm_sim.export import model_files
from springworm_sim.params import params_toml
from springworm_sim.robot import build_worm
from springworm_sim.scenes import build_scene
from tests.repo import ROOT

MODELS = ROOT / "models" / "springworm"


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
