"""MjSpec builders for each world; each attaches the worm."""

from springworm_sim.scenes.base import SCENES, Scene, build_scene

__all__ = ["SCENES", "Scene", "build_scene"]
