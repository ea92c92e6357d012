"""springworm-sim: a MuJoCo simulation of SpringWorm, a cable-driven spring worm robot."""

import os

# MuJoCo picks its OpenGL backend when it is first imported, so offscreen rendering (software
# EGL through Mesa on a headless machine) must be chosen before any module imports mujoco.
# A value the user set (osmesa, glfw) wins.
os.environ.setdefault("MUJOCO_GL", "egl")

# The one place the version is written (pyproject.toml reads it). 0.2.0 is in the making:
# CHANGELOG.md's Unreleased section; a release drops the ".dev0" and tags the commit.
__version__ = "0.2.0.dev0"

# The Gymnasium environments, by versioned id: their constructor's arguments
# (runner.gym_env.SpringWormGymEnv, whose docstring is their manual). Registered by entry
# point, so that importing the package stays cheap (no MuJoCo until one is made); each also has
# a vector entry point, N worlds batched on MuJoCo Warp (runner.gym_vector, the warp extra).
GYM_ENVS: dict[str, dict[str, object]] = {
    "SpringWorm/Flat-v0": {"scene": "flat"},
    "SpringWorm/Wall-v0": {"scene": "wall", "payload": 0.5},
    "SpringWorm/Pipe-v0": {"scene": "pipe"},
    "SpringWorm/Sphere-v0": {"scene": "sphere"},
    "SpringWorm/Step-v0": {"scene": "step"},
    "SpringWorm/Ditch-v0": {"scene": "ditch"},
}


def _register_gym_envs() -> None:
    """Register ``GYM_ENVS`` with Gymnasium (imported here, so that the module keeps no name)."""
    from gymnasium.envs.registration import register

    for env_id, kwargs in GYM_ENVS.items():
        register(
            env_id,
            "springworm_sim.runner.gym_env:SpringWormGymEnv",
            vector_entry_point="springworm_sim.runner.gym_vector:SpringWormVectorEnv",
            kwargs=kwargs,
        )


_register_gym_envs()
