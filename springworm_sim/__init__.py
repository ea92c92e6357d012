"""springworm-sim: a MuJoCo simulation of SpringWorm, a cable-driven spring worm robot."""

import os

# MuJoCo picks its OpenGL backend when it is first imported, so offscreen rendering (software
# EGL through Mesa on a headless machine) must be chosen before any module imports mujoco.
# A value the user set (osmesa, glfw) wins.
os.environ.setdefault("MUJOCO_GL", "egl")

# The one place the version is written (pyproject.toml reads it). 0.2.0 is in the making:
# CHANGELOG.md's Unreleased section; a release drops the ".dev0" and tags the commit.
__version__ = "0.2.0.dev0"
