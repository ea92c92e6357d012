"""The mission tests' vessels: a small nozzle array, and layouts with nozzles added to it."""

import dataclasses

import numpy as np

from springworm_sim.scenes.vessel import RpvGeometry, VesselLayout

SMALL = RpvGeometry(nozzle_rings=2, wall_radius=1.05, start_deg=23.0)  # 21 nozzles


def with_nozzles(layout: VesselLayout, extra: np.ndarray) -> VesselLayout:
    """The layout with more nozzles at (x, y) points ``extra``."""
    axes = np.vstack([layout.axes, extra])
    feet = np.column_stack([axes, layout.head_z(*axes.T)])
    labels = layout.labels + tuple(f"extra{k}" for k in range(len(extra)))
    return dataclasses.replace(
        layout, labels=labels, axes=axes, feet=feet, normals=feet / layout.head_radius
    )


def look_at(eye: np.ndarray, target: np.ndarray) -> np.ndarray:
    """A camera frame at ``eye`` looking at ``target`` (columns x right, y up, z backwards)."""
    z = eye - target
    z /= np.linalg.norm(z)
    x = np.cross([0.0, 0.0, 1.0], z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])
