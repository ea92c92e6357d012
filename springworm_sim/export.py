"""The generated MJCF files: the robot alone and every scene, as ``spec.to_xml()`` writes them."""

from __future__ import annotations

from pathlib import Path

from springworm_sim.params import Params
from springworm_sim.robot import build_worm
from springworm_sim.scenes import SCENES

ROBOT_FILE = "springworm.xml"


def scene_file(name: str) -> str:
    """The file a scene's MJCF is written to."""
    return f"scene_{name}.xml"


def model_files(params: Params, payload: float = 0.0) -> dict[str, str]:
    """File name -> MJCF text for the robot and each registered scene (default arguments)."""
    files = {ROBOT_FILE: build_worm(params, payload=payload).to_xml()}
    for name, builder in SCENES.items():
        files[scene_file(name)] = builder(params, payload=payload).spec.to_xml()
    return files


def write_model_files(params: Params, out: Path, payload: float = 0.0) -> list[Path]:
    """Write every model file into ``out``; returns the paths written."""
    paths = []
    for name, xml in model_files(params, payload).items():
        path = out / name
        path.write_text(xml)
        paths.append(path)
    return paths
