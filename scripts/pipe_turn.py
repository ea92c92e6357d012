"""Why the 45-degree turn on the pipe works: the turn with each of its ingredients undone, on
pipes of other radii, the plain crawl started along a helix, and the loads on the holding claw.

Runs the issue's rollout (`pipe:radius=0.31`, `turn:angle_deg=+-45`, 90 s) with the defaults,
then with one thing changed at a time: the landing claw seating three magnets instead of four
(`min_seated=3`), the spring contracted by half a stride (`contraction=0.017`), the short-reach
force law (g0 0.1 mm), the 5 mm cantilevers, no gravity; the same changes on the 0.25 m pipe,
the tightest the turn is asked for (90 s too), and its right turn with the 30 mm contraction
of the model before; then the turn on pipes of 0.25 to 1 m
radius, the forward crawl (20 s) started at headings of 0 to 45 degrees up the pipe
(`pipe:heading_deg=...`), and the wall's 90-degree turn. For each, replayed from the recorded
states while one claw holds alone: the worm's weight's moment about that claw's centre, split
into peel (in the surface's tangent plane) and twist (about its normal), the twist against the
claw's grip (the most twist friction at its magnets resists), and the weight's moment about the
claw's worst tipping edge against the magnets' hold about it; for the defaults' turn, a
timeline of them. Last, the article's Fig. 1d (the worm along a 300 mm cylinder) under the
defaults, the short-reach law and other cantilevers: how far its magnets stay off.
Usage: ``python scripts/pipe_turn.py [--out FILE.md]`` (about 6 minutes on 2 cores); the tables
it writes, and what they show, are in docs/pipe_turn.md.
"""

from __future__ import annotations

import argparse
import itertools
import math
from pathlib import Path
from typing import NamedTuple

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.control.gaits import build_gait
from springworm_sim.outputs import emit
from springworm_sim.params import Params, with_overrides
from springworm_sim.robot.claws import PAD_RADIUS
from springworm_sim.runner.batch import run_batch
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import build_scene
from springworm_sim.sim import metrics
from springworm_sim.sim.claw_rig import gaps_on_cylinder
from springworm_sim.sim.simulation import SEATED_GAP, Plant, Trajectory

PIPE, TURN_S, OTHER_S, CRAWL_S = "pipe:radius=0.31", 90.0, 60.0, 20.0
SHORT_REACH = ("claws.air_gap_scale=0.0001",)  # the law fitted before to a normal 16 N

# (label, scene, gait, seconds, parameter overrides, gravity on, factor on the twist stiffness)
Variant = tuple[str, str, str, float, tuple[str, ...], bool, float]
SMALL = "pipe:radius=0.25"
TURNS: tuple[Variant, ...] = tuple(
    (label, scene, gait, TURN_S, sets, gravity, 1.0)
    for label, scene, gait, sets, gravity in (
        ("defaults, left", PIPE, "turn:angle_deg=45", (), True),
        ("defaults, right", PIPE, "turn:angle_deg=-45", (), True),
        ("landing on 3 seated magnets", PIPE, "turn:angle_deg=45,min_seated=3", (), True),
        (
            "half a stride's contraction (17 mm)",
            PIPE,
            "turn:angle_deg=45,contraction=0.017",
            (),
            True,
        ),
        ("short-reach law, g0 0.1 mm", PIPE, "turn:angle_deg=45", SHORT_REACH, True),
        (
            "cantilevers 5 mm wide",
            PIPE,
            "turn:angle_deg=45",
            ("claws.cantilever_width=0.005",),
            True,
        ),
        ("gravity off", PIPE, "turn:angle_deg=45", (), False),
        ("0.25 m pipe, defaults", SMALL, "turn:angle_deg=45", (), True),
        (
            "0.25 m pipe, landing on 3 seated magnets",
            SMALL,
            "turn:angle_deg=45,min_seated=3",
            (),
            True,
        ),
        (
            "0.25 m pipe, half a stride's contraction",
            SMALL,
            "turn:angle_deg=45,contraction=0.017",
            (),
            True,
        ),
        (
            "0.25 m pipe, cantilevers 5 mm wide",
            SMALL,
            "turn:angle_deg=45",
            ("claws.cantilever_width=0.005",),
            True,
        ),
        ("0.25 m pipe, right", SMALL, "turn:angle_deg=-45", (), True),
        (
            "0.25 m pipe, right, 30 mm contraction",
            SMALL,
            "turn:angle_deg=-45,contraction=0.03",
            (),
            True,
        ),
    )
)
RADII: tuple[Variant, ...] = tuple(
    (f"radius {r} m, {side}", f"pipe:radius={r}", f"turn:angle_deg={angle}", OTHER_S, (), True, 1.0)
    for r in (0.25, 0.5, 1.0)
    for side, angle in (("left", 45), ("right", -45))
)
CRAWLS: tuple[Variant, ...] = tuple(
    (f"heading {heading} deg", f"{PIPE},heading_deg={heading}", "forward", CRAWL_S, (), True, 1.0)
    for heading in (0, 10, 20, 45)
)
WALL: tuple[Variant, ...] = (
    ("wall, turn 90 deg", "wall", "turn:angle_deg=90", 30.0, (), True, 1.0),
)
LAWS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("defaults: g0 0.5 mm, cantilevers 4.5 mm wide", ()),
    ("cantilevers 4.7 mm wide", ("claws.cantilever_width=0.0047",)),
    ("short-reach law, g0 0.1 mm", SHORT_REACH),
    ("cantilevers 5 mm wide", ("claws.cantilever_width=0.005",)),
    (
        "cantilevers 2 mm wide and 40 mm long (5x softer)",
        ("claws.cantilever_width=0.002", "claws.cantilever_length=0.04"),
    ),
)
SEATED_M = 2.5e-4  # a magnet within 0.25 mm of the cylinder counts as on it (the Fig. 1d test)
TIMELINE_S = (2.0, 9.0)  # s of the defaults' timeline shown: the swings after the first
HOLDING_MAGNETS = 3  # seated magnets of a claw that still holds (the gaits' seek target)
TIMELINE_EVERY = 30  # recorded samples (10 ms each) between timeline rows


Result = tuple[dict, list[dict], "list[Load]"]


def run(variant: Variant) -> Result:
    """One rollout under a variant: its metrics, phase table and the holding claw's loads
    (worked out in the worker, beside the rollout)."""
    _, scene_spec, gait, seconds, overrides, gravity, twist = variant
    scene = build_scene(scene_spec, with_overrides(Params(), list(overrides)))
    if not gravity:
        scene.spec.option.gravity = [0.0, 0.0, 0.0]
    for k in range(1, scene.params.backbone.segments + 2):  # every element's twist hinge
        joint = scene.spec.joint(names.backbone_joint(k, "twist"))
        joint.stiffness = joint.stiffness * twist
    controller = build_gait(gait, scene.params)
    traj = rollout(scene, controller, seconds, progress=False)
    return (
        metrics.summarise(traj, scene.surface, controller.direction),
        metrics.phases(traj, scene.surface, controller.direction),
        one_claw_loads(traj, variant),
    )


def worst_hold(phases: list[dict]) -> str:
    """The one-claw phase in which the holding claw slid furthest: which claw, on how many
    seated magnets it started, and how far it slid (a fall is a slide of 100 mm or more)."""
    holds = [r for r in phases if r["anchor"] in names.CLAWS]
    if not holds:
        return "-"
    row = max(holds, key=lambda r: r["slip_mm"])
    return f"{row['anchor']} on {row[row['anchor'] + '_seated_start']}, {row['slip_mm']:.1f} mm"


def hold_table(
    first: str, metric: str, heading: str, variants: tuple[Variant, ...], results: list[Result]
) -> list[str]:
    """Markdown rows: each variant's ``metric``, whether it fell, its worst one-claw phase and
    the one-claw moments when the twist most nears the grip and the tipping its hold."""
    lines = [
        f"| {first} | {heading} | fell | worst one-claw phase: claw, seated magnets, slide "
        "| on 3+ seated, twist nearest the grip: when, claw on seated, twist / grip N m "
        "| the same for tipping: edge moment / hold N m |",
        "|---|---|---|---|---|---|",
    ]
    for variant, (m, phases, loads) in zip(variants, results, strict=True):
        lines.append(
            f"| {variant[0]} | {m[metric]:.1f} | {m['fell']} | {worst_hold(phases)} | "
            f"{worst(loads, 'twist', 'grip')} | {worst(loads, 'tip', 'hold')} |"
        )
    return lines


class Load(NamedTuple):
    """The holding claw's loads at one recorded sample (moments in N m)."""

    t: float
    claw: str
    seated: int
    peel: float  # the weight's moment about the claw's centre, in the tangent plane
    twist: float  # ... and about the surface normal
    grip: float  # the most twist friction at the magnets resists
    tip: float  # the weight's moment about the claw's worst tipping edge
    hold: float  # what the magnets' pulls resist about that edge


def tipping(
    pads: np.ndarray,
    faces: np.ndarray,
    pulls: np.ndarray,
    normal: np.ndarray,
    com: np.ndarray,
    weight: np.ndarray,
) -> tuple[float, float]:
    """(moment, hold) about the edge the claw is nearest to tipping over: a line through two
    of the seated magnets' pad contacts (``pads``) with none beyond it (that one would be
    pressed into the steel), the claw lifting the side that holds the rest. The moment is the
    weight's about that edge; the hold, the magnets' pulls' (each along the normal, at its face
    centre)."""
    worst = (math.nan, math.nan)  # under two pads there is no edge: the claw pivots
    for i, j in itertools.combinations(range(len(pads)), 2):
        edge = pads[j] - pads[i]
        edge -= edge @ normal * normal
        length = np.linalg.norm(edge)
        if length < 1e-4:  # the pads of one magnet face: no lever
            continue
        u = edge / length
        v = np.cross(normal, u)
        beyond = (pads - pads[i]) @ v  # signed distances from the edge in the tangent plane
        side = (faces - pads[i]) @ v
        for sense in (1.0, -1.0):
            if np.any(beyond * sense < -1e-4):
                continue
            moment = float(np.cross(com - pads[i], weight) @ (sense * u))
            hold = float(pulls @ (side * sense))
            if not moment - hold <= worst[0] - worst[1]:  # the first, or a worse one
                worst = (moment, hold)
    return worst


def one_claw_loads(traj: Trajectory, variant: Variant) -> list[Load]:
    """The holding claw's loads at every recorded sample in which one claw holds alone, from
    the recorded states (kinematics and collision only), quasi-static: the worm's weight at its
    centre of mass against the claw's magnets. The weight's moment about the claw's centre
    splits into the peel (in the surface's tangent plane) and the twist (about its normal); the
    grip is the most twist friction can resist (friction times each magnet's pull times its
    distance from the centre); ``tipping`` gives the worst edge's moment and hold."""
    _, scene_spec, _, _, overrides, gravity, _ = variant
    params = with_overrides(Params(), list(overrides))
    scene = build_scene(scene_spec, params)
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    plant = Plant(model, params)
    tail = model.body(names.TAIL).id
    weight = model.body_subtreemass[tail] * model.opt.gravity * gravity
    rows = []
    for k, t in enumerate(traj.time):
        on = [c for c in names.CLAWS if traj.magnets_on[c][k]]
        if len(on) != 1:
            continue
        claw = on[0]
        index = names.CLAWS.index(claw)
        data.qpos[:] = traj.qpos[k]
        mujoco.mj_forward(model, data)
        plant.sense(data)
        seated = plant.gap[index] <= SEATED_GAP  # as the plant counts them
        magnets = data.xpos[plant.magnet_bodies[claw]]
        centre = magnets.mean(axis=0)
        normal = scene.surface.normal(centre)
        faces = magnets - normal * params.claws.magnet_height / 2
        com = data.subtree_com[tail]
        moment = np.cross(com - centre, weight)
        twist = abs(moment @ normal)
        peel = np.linalg.norm(moment - moment @ normal * normal)
        arms = magnets - centre
        arms -= np.outer(arms @ normal, normal)
        pulls = plant.pull[index] * params.claws.magnet_force
        grip = params.contact.friction * float(pulls @ np.linalg.norm(arms, axis=1))
        seated_pads = np.isin(
            plant.pad_slot, index * names.MAGNETS_PER_CLAW + np.flatnonzero(seated)
        )
        pads = data.geom_xpos[seated_pads] - normal * PAD_RADIUS
        tip, hold = tipping(pads, faces, pulls, normal, com, weight)
        rows.append(
            Load(float(t), claw, int(seated.sum()), float(peel), float(twist), grip, tip, hold)
        )
    return rows


def _n(x: float) -> str:
    """A moment for a table, '-' where there is none (under two seated magnets)."""
    return f"{x:.3f}" if math.isfinite(x) else "-"


def worst(loads: list[Load], load: str, limit: str) -> str:
    """The sample, of those in which one claw holds alone on 3 or more seated magnets (it has
    not yet come off), whose ``load`` most exceeds (or least falls short of) its ``limit``."""
    holding = [r for r in loads if r.seated >= HOLDING_MAGNETS]
    if not holding:
        return "-"
    r = max(holding, key=lambda r: getattr(r, load) - getattr(r, limit))
    return f"{r.t:.2f} s, {r.claw} on {r.seated}: {getattr(r, load):.2f} / {getattr(r, limit):.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    results = run_batch([*TURNS, *RADII, *CRAWLS, *WALL], processes=True, fn=run)
    tables = []
    for variants in (TURNS, RADII, CRAWLS, WALL):
        tables.append(results[: len(variants)])
        results = results[len(variants) :]
    turns, radii, crawls, wall = tables
    lines = [f"The turn (`turn:angle_deg=+-45`, {TURN_S:.0f} s; `{PIPE}` unless the row says):", ""]
    lines += hold_table("variant", "heading_change_deg", "heading change deg", TURNS, turns)
    lines += ["", f"The turn on other pipes ({OTHER_S:.0f} s):", ""]
    lines += hold_table("pipe", "heading_change_deg", "heading change deg", RADII, radii)
    lines += [
        "",
        f"The forward crawl, {CRAWL_S:.0f} s, started along a helix (`pipe:heading_deg=...`):",
        "",
    ]
    lines += hold_table("start", "distance_mm", "distance mm", CRAWLS, crawls)
    lines += ["", "The same twist on the flat wall:", ""]
    lines += hold_table("turn", "heading_change_deg", "heading change deg", WALL, wall)
    lines += [
        "",
        f"The defaults' left turn from {TIMELINE_S[0]:g} to {TIMELINE_S[1]:g} s, one "
        f"claw holding, every {TIMELINE_EVERY}th such sample (10 ms each):",
        "",
        "| t s | holding claw | seated magnets | peel N m | twist N m | grip N m "
        "| tip N m | hold N m |",
        "|---|---|---|---|---|---|---|---|",
    ]
    lines += [
        f"| {r.t:.2f} | {r.claw} | {r.seated} | {r.peel:.3f} | {r.twist:.3f} | "
        f"{r.grip:.3f} | {_n(r.tip)} | {_n(r.hold)} |"
        for r in turns[0][2][::TIMELINE_EVERY]
        if TIMELINE_S[0] <= r.t <= TIMELINE_S[1]
    ]
    lines += [
        "",
        "Fig. 1d, the worm along a 300 mm cylinder for 1 s, magnets on, under the "
        "force law and cantilevers of each row:",
        "",
        "| force law | magnet force N | magnets on (of 10) | furthest off mm |",
        "|---|---|---|---|",
    ]
    for label, overrides in LAWS:
        params = with_overrides(Params(), list(overrides))
        gaps = gaps_on_cylinder(params, force_law=True)
        lines.append(
            f"| {label} | {params.claws.magnet_force:.2f} | "
            f"{int((gaps <= SEATED_M).sum())} | {gaps.max() * 1e3:.2f} |"
        )
    text = "\n".join(lines) + "\n"
    emit(text, args.out)


if __name__ == "__main__":
    main()
