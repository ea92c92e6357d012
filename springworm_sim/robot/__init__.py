"""MjSpec builders for the robot alone: backbone, claws and the assembled worm."""

from springworm_sim.robot.worm import build_worm

__all__ = ["build_worm"]
