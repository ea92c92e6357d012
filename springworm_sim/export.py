"""The generated MJCF files, laid out as MuJoCo Menagerie lays out a robot: ``springworm.xml``
is the robot once, and each ``scene_NAME.xml`` includes it and adds only what the scene has of
its own (terrain, lights, options of the world, the pairs that give curved steel its force-gap
law, and the ``home`` keyframe)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from springworm_sim.params import Params
from springworm_sim.robot import build_worm
from springworm_sim.scenes import SCENES

ROBOT_FILE = "springworm.xml"


def scene_file(name: str) -> str:
    """The file a scene's MJCF is written to."""
    return f"scene_{name}.xml"


def model_files(params: Params, payload: float = 0.0) -> dict[str, str]:
    """File name -> MJCF text for the robot and each registered scene (default arguments)."""
    robot = build_worm(params, payload=payload).to_xml()
    files = {ROBOT_FILE: robot}
    for name, builder in SCENES.items():
        spec = builder(params, payload=payload).spec
        files[scene_file(name)] = including_robot(spec.to_xml(), robot, spec.compile().key_qpos)
    return files


def including_robot(scene: str, robot: str, key_qpos: np.ndarray) -> str:
    """A scene's MJCF with everything that the robot's file holds taken out and an
    ``<include>`` of that file in its place: the same model, the robot written once.

    The keys' ``key_qpos`` are written out in full: the scene's own file leaves out a key's
    qpos where it is the scene's default pose, which the robot's file does not share."""
    root, own = ET.fromstring(scene), ET.fromstring(robot)
    for keyframe, qpos in zip(root.iter("key"), key_qpos, strict=True):
        keyframe.set("qpos", " ".join(f"{q:.10g}" for q in qpos))
    for section in own:
        mine = root.find(section.tag)
        if mine is None:
            continue
        for attribute, value in section.attrib.items():
            if mine.get(attribute) == value:
                del mine.attrib[attribute]
        theirs = {_identity(child) for child in section}
        for child in list(mine):
            if _identity(child) in theirs:
                mine.remove(child)
        if not mine.attrib and not len(mine):
            root.remove(mine)
    root.insert(0, ET.Element("include", file=ROBOT_FILE))
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"


def _identity(element: ET.Element) -> tuple[str, str]:
    """What says that two elements are the same one: the tag and the name (or, for one
    without a name, its whole text)."""
    name = element.get("name")
    return element.tag, name if name is not None else ET.tostring(element, encoding="unicode")


def write_model_files(params: Params, out: Path, payload: float = 0.0) -> list[Path]:
    """Write every model file into ``out``; returns the paths written."""
    paths = []
    for name, xml in model_files(params, payload).items():
        path = out / name
        path.write_text(xml)
        paths.append(path)
    return paths
