"""Why the 45-degree turn on the 0.31 m pipe falls: the same turn under changed physics, and the
holding claw's load over the first re-grip.

Runs the benchmark's rollout (`pipe`, `turn:angle_deg=45`, 30 s) with the defaults, without
gravity, with a spring 10x softer or stiffer in torsion and with stronger magnets, then replays
the defaults' recorded states to show, while the tail holds alone, how many of its magnets are
seated and the moment that the worm's weight exerts about the tail claw's centre in the
surface's tangent plane (the moment that peels it).
Usage: ``python scripts/pipe_turn.py [--out FILE.md]`` (about 2 minutes on 2 cores).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.control.gaits import build_gait
from springworm_sim.outputs import emit
from springworm_sim.params import Params, with_overrides
from springworm_sim.scenes import build_scene
from springworm_sim.sim import metrics
from springworm_sim.sim.batch import run_batch
from springworm_sim.sim.rollout import Plant, Trajectory, rollout

GAIT, DURATION = "turn:angle_deg=45", 30.0
# (label, parameter overrides, gravity on, factor on the spring's twist-hinge stiffness)
VARIANTS: tuple[tuple[str, tuple[str, ...], bool, float], ...] = (
    ("defaults", (), True, 1.0),
    ("gravity off", (), False, 1.0),
    ("spring twist stiffness x0.1", (), True, 0.1),
    ("spring twist stiffness x10", (), True, 10.0),
    ("magnet_force x1.5 (19.2 N)", ("claws.magnet_force=19.2",), True, 1.0),
    ("magnet_force x2 (25.6 N)", ("claws.magnet_force=25.6",), True, 1.0),
)
TIMELINE_S = (1.5, 3.6)  # s of the defaults' timeline shown: the first swing and re-grip
TIMELINE_EVERY = 10  # recorded samples (10 ms each) between timeline rows


def run(variant: tuple[str, tuple[str, ...], bool, float]) -> tuple[dict, Trajectory]:
    """The benchmark's turn under one variant: its metrics and trajectory."""
    _, overrides, gravity, twist = variant
    scene = build_scene("pipe", with_overrides(Params(), list(overrides)))
    if not gravity:
        scene.spec.option.gravity = [0.0, 0.0, 0.0]
    for k in range(1, scene.params.backbone.segments + 2):  # every element's twist hinge
        joint = scene.spec.joint(names.scoped(names.backbone_joint(k, "twist")))
        joint.stiffness = joint.stiffness * twist
    traj = rollout(scene, build_gait(GAIT, scene.params), DURATION, progress=False)
    return metrics.summarise(traj, scene.surface), traj


def timeline(traj: Trajectory) -> list[tuple[float, bool, bool, int, float]]:
    """(time, tail on, head on, tail magnets seated, peel moment N m) while the shown window
    runs, from the recorded states (collision and kinematics only)."""
    scene = build_scene("pipe", Params())
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    plant = Plant(model, scene.params)
    tail = model.body(names.scoped(names.TAIL)).id
    weight = model.body_subtreemass[tail] * model.opt.gravity
    rows = []
    for k in range(0, len(traj.time), TIMELINE_EVERY):
        t = traj.time[k]
        if not TIMELINE_S[0] <= t <= TIMELINE_S[1]:
            continue
        data.qpos[:] = traj.qpos[k]
        mujoco.mj_forward(model, data)
        seated = plant.sense(data).magnets_seated["tail"]
        centre = data.xpos[plant.magnet_bodies["tail"]].mean(axis=0)
        normal = scene.surface.normal(centre)
        moment = np.cross(data.subtree_com[tail] - centre, weight)
        peel = np.linalg.norm(moment - moment @ normal * normal)
        rows.append((float(t), bool(traj.magnets_on["tail"][k]), bool(traj.magnets_on["head"][k]),
                     int(seated), float(peel)))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    results = run_batch(list(VARIANTS), processes=True, fn=run)
    lines = ["| variant | heading change deg | fell |", "|---|---|---|"]
    for (label, *_), (m, _) in zip(VARIANTS, results, strict=True):
        lines.append(f"| {label} | {m['heading_change_deg']:.1f} | {m['fell']} |")
    lines += ["", "The defaults, while the first swing and re-grip run:", "",
              "| t s | tail on | head on | tail magnets seated | peel moment N m |",
              "|---|---|---|---|---|"]
    lines += [f"| {t:.2f} | {tail} | {head} | {seated} | {peel:.3f} |"
              for t, tail, head, seated, peel in timeline(results[0][1])]
    text = "\n".join(lines) + "\n"
    emit(text, args.out)


if __name__ == "__main__":
    main()
