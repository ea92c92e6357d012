"""MjSpec builders for each world; each attaches the worm. ``SCENES`` is the registry."""

from __future__ import annotations

import inspect

from springworm_sim.params import ParamError, Params, parse_spec
from springworm_sim.scenes.base import Scene, SceneBuilder, flat
from springworm_sim.scenes.rpv import rpv
from springworm_sim.scenes.surfaces import Surface
from springworm_sim.scenes.terrains import ditch, pipe, sphere, step, wall

SCENES: dict[str, SceneBuilder] = {
    "flat": flat,
    "step": step,
    "ditch": ditch,
    "wall": wall,
    "pipe": pipe,
    "sphere": sphere,
    "rpv": rpv,
}
"""Every scene by name; its keyword arguments (metres, or degrees if named so) are its
parameters, which must be positive unless ``SIGNED_OPTIONS`` gives their range."""

MAX_LENGTH = 100.0  # m: a scene's lengths (heights, depths, radii) are finite and at most this

SIGNED_OPTIONS: dict[str, tuple[float, float]] = {
    "heading_deg": (-90.0, 90.0),
    "cracks": (0.0, 1000.0),
    "crack_seed": (0.0, 2.0**31 - 1),
    "hole_deg": (-180.0, 180.0),
    "hole2_deg": (-180.0, 180.0),
    "shelf_length": (0.0, MAX_LENGTH),
    "sill_depth": (0.0, MAX_LENGTH),
    "entry": (0.0, 2.0),
}
"""Options that may be zero or negative, with their allowed ranges: a start heading (up the
wall or pipe at 0, to the left if positive, no further round than horizontal), and the rpv
head's synthetic cracks, how many and the seed that places them, and its access port: the
hole's azimuth, the deck's reach and depth (zero allowed) and whether the worm enters by it."""

UPPER_BOUNDS: dict[str, float] = {"start_deg": 90.0}
"""Positive options with a ceiling of their own (a start on the sphere no further from its top
than the equator); the others are lengths of at most ``MAX_LENGTH``."""


def scene_options(name: str) -> dict[str, float]:
    """A scene's parameters and their defaults."""
    sig = inspect.signature(SCENES[name])
    return {k: v.default for k, v in sig.parameters.items() if k not in ("params", "payload")}


def build_scene(spec: str, params: Params, payload: float = 0.0) -> Scene:
    """Build a scene from ``NAME[:key=value,...]``, e.g. ``wall:start_height=0.3``."""
    name, options = parse_spec(spec, "scene")
    if name not in SCENES:
        raise ParamError(f"--scene {spec}: unknown scene {name!r}; allowed: {', '.join(SCENES)}")
    allowed = scene_options(name)
    values = {}
    for key, text in options.items():
        if key not in allowed:
            names = ", ".join(allowed) or "none"
            raise ParamError(f"--scene {spec}: unknown option {key!r}; allowed: {names}")
        try:
            values[key] = float(text)
        except ValueError:
            raise ParamError(f"--scene {spec}: {key} must be a number, got {text!r}") from None
        if key in SIGNED_OPTIONS:
            lo, hi = SIGNED_OPTIONS[key]
            if not lo <= values[key] <= hi:
                raise ParamError(f"--scene {spec}: {key} must be in [{lo:g}, {hi:g}], got {text}")
            continue
        ceiling = UPPER_BOUNDS.get(key, MAX_LENGTH)
        if not 0 < values[key] <= ceiling:
            raise ParamError(f"--scene {spec}: {key} must be > 0 and <= {ceiling:g}, got {text}")
    return SCENES[name](params, payload=payload, **values)


__all__ = [
    "SCENES",
    "SIGNED_OPTIONS",
    "UPPER_BOUNDS",
    "Scene",
    "Surface",
    "build_scene",
    "scene_options",
]
