"""The robustness table (``springworm bench --faults``): the main scenarios under each robot
fault, run under the fault supervisor, each row beside what physics says should happen.

What is expected comes from the model's own figures, not from a run:

- **Holding against tipping.** A claw on a climb comes off by tipping about its lower
  magnets, levered off by the weight's moment about it (docs/claw.md). The wall climb with
  0.5 kg holds with 5 magnets of 12.8 N (64 N) and falls with 5 of 11.8 N (59 N) under its
  moment W h (W its weight, h the centre of mass's height above the claw, read off the
  compiled scene): the calibration. A case whose moment is M needs 64 N x M / (W h) to hold
  as surely; its moment is the weight's along the surface times its centre of mass's height,
  plus a push's along the surface times the push's height and a push off the surface times
  its reach from the claw. The weaker claw's seated pull under the fault (each magnet's
  force, its gain, and the law at the surface's and the paint's air gap), plus the weight's
  share pressing it on and less a push pulling it off, is set against that.
- **Holding against sliding.** Friction must carry the load along the surface and a push:
  mu (P + W cos a - pull-off) against W sin a + the push along it.
- **What the supervisor does.** A stuck relay is noticed within a control period of its
  switch, before the other claw lets go: the worm stops held. A broken cable is noticed only
  once it reads slack with its reel wound in and winding in finds no load; until then the
  gait goes on with three cables, so on a climb the outcome is open, on level ground gravity
  holds the worm.

A case is clear when it is beyond the calibration's bracket by ``CLEAR_MARGIN`` either way;
the tests assert the clear cases, and the table says where physics leaves the outcome open.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.faults import Fault, parse_fault, push_force, pushed_body
from springworm_sim.params import GRAVITY, Params
from springworm_sim.runner.batch import RolloutJob, run_batch, run_job

CALIBRATION_PAYLOAD = 0.5  # kg: the wall climb that sets the magnet force (docs/claw.md)
HOLDS_AT = 12.8  # N a magnet: the wall climb with 0.5 kg holds ...
FALLS_AT = 11.8  # N a magnet: ... and falls (docs/claw.md)
CLEAR_MARGIN = 0.15  # beyond the bracket by this fraction: a clear case
SLIDE_MARGIN = 1.5  # friction carrying this many times the load: clearly no slide

TABLE_FAULTS = (
    "none",
    "dead-magnet:claw=head,index=2",
    "weak-magnet:claw=tail,index=0,fraction=0.5",
    "stuck-relay:claw=tail,state=off,at=10",
    "stuck-relay:claw=head,state=on,at=10",
    "slack-cable:cable=1,length=0.003",
    "broken-cable:cable=2,at=5",
    "reel-backlash:angle_deg=4",
    "imu-noise:angle_deg=2",
    "paint:gap=0.0003",
    "friction:scale=0.7",
    "push:force=2,at=8,direction=x",
)
"""The table's faults, each with the options the issue names (``none``: the robot as built)."""


@dataclass(frozen=True)
class Case:
    """A scenario of the table: a scene, a gait, a payload, the slope its claws hold on (deg
    from level; for the sortie, where it starts) and the surface's mean-gap curvature (1/m)."""

    name: str
    scene: str
    duration: float  # s of gait (a sortie runs to its end)
    payload: float = 0.0
    slope_deg: float = 0.0
    curvature: float = 0.0
    gait: str = "forward"
    mission: bool = False


CASES = (
    Case("flat crawl", "flat", 20.0),
    Case("wall 0.5 kg", "wall", 30.0, 0.5, 90.0),
    Case("pipe", "pipe", 30.0, 0.0, 90.0, 1 / (2 * 0.31)),
    Case("sphere 1 kg", "sphere", 30.0, 1.0, 30.0, 1 / 2.178),
    Case("mission sortie", "rpv", 600.0, 0.0, 29.0, 1 / 2.178, mission=True),
)
"""The main scenarios: flat crawl, wall with 0.5 kg, pipe, sphere with 1 kg, a mission sortie
(from 29 degrees on the head, up to its top and back)."""


@dataclass(frozen=True)
class Expectation:
    """What physics says should happen: survives (True), falls (False) or open (None), and
    why, in figures."""

    survives: bool | None
    why: str


def claw_pull(params: Params, faults: Sequence[Fault], curvature: float) -> float:
    """The weaker claw's seated pull (N) under ``faults`` on a surface of ``curvature``."""
    claws = params.claws
    paint = sum(f.number("gap") for f in faults if f.kind == "paint")
    law = float(claws.pull_at(claws.face_gap(curvature) + paint))
    pulls = {}
    for claw in ("head", "tail"):
        gains = [1.0] * 5
        for f in faults:
            if f.kind in ("dead-magnet", "weak-magnet") and f["claw"] == claw:
                gains[f.index("index")] *= 0.0 if f.kind == "dead-magnet" else f.number("fraction")
        pulls[claw] = claws.magnet_force * law * sum(gains)
    supply = math.prod(f.number("scale") for f in faults if f.kind == "supply")
    return supply * min(pulls.values())


@dataclass(frozen=True)
class Geometry:
    """Where a case's worm stands at the start, from its compiled scene: the surface's normal
    (world), its mass, its centre of mass's height above the claws, and the push's point's
    height and reach (m) from the claw holding it."""

    normal: np.ndarray
    mass: float
    com_height: float
    push_height: float
    push_reach: float


@functools.cache
def geometry(scene: str, payload: float, params: Params) -> Geometry:
    """The case's ``Geometry``, read off its scene compiled at the start."""
    from springworm_sim.scenes import build_scene

    model = build_scene(scene, params, payload).spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    tail = model.body(names.TAIL).id
    root = model.body_rootid[tail]
    normal = data.xmat[tail].reshape(3, 3)[:, 1].copy()  # y0: the surface's normal
    magnets = [model.body(names.magnet(c, j)).id for c in ("tail",) for j in range(5)]
    claw = data.xpos[magnets].mean(axis=0)
    middle = data.xpos[model.body(pushed_body(params)).id]
    push = middle - claw
    height = float(push @ normal)
    return Geometry(
        normal,
        float(model.body_subtreemass[root]),
        float((data.subtree_com[root] - claw) @ normal),
        height,
        float(np.linalg.norm(push - height * normal)),
    )


def _push(faults: Sequence[Fault], normal: np.ndarray) -> tuple[float, float]:
    """The pushes' force off the surface and along it (N)."""
    force = sum((push_force(f) for f in faults if f.kind == "push"), np.zeros(3))
    off = float(force @ normal)
    return off, float(np.linalg.norm(force - off * normal))


def expect(case: Case, faults: Sequence[Fault], params: Params) -> Expectation:
    """What the model's figures say ``case`` does under ``faults`` (the module's docstring)."""
    kinds = {f.kind for f in faults}
    if "stuck-relay" in kinds:
        return Expectation(True, "stops held: the supervisor notices before the other claw lets go")
    geo, cal = (
        geometry(case.scene, case.payload, params),
        geometry("wall", CALIBRATION_PAYLOAD, params),
    )
    heavier = math.prod(f.number("scale") for f in faults if f.kind == "mass")
    weight = geo.mass * heavier * GRAVITY
    slope = math.radians(case.slope_deg)
    along, normal = weight * math.sin(slope), weight * math.cos(slope)
    off, sideways = _push(faults, geo.normal)
    pull = claw_pull(params, faults, case.curvature)
    mu = params.contact.friction * math.prod(
        f.number("scale") for f in faults if f.kind == "friction"
    )
    pressing = pull + normal - max(off, 0.0)
    slide = mu * pressing / (along + sideways) if along + sideways > 0 else math.inf
    moment = along * geo.com_height + sideways * geo.push_height + max(off, 0.0) * geo.push_reach
    needed = 5 * HOLDS_AT * moment / (cal.mass * GRAVITY * cal.com_height)
    figures = (
        f"weaker claw {pull:.1f} N, W {weight:.1f} N, mu {mu:.2f}, push {off:+.1f} N off and "
        f"{sideways:.1f} N along; to hold as the wall climb does: {needed:.1f} N; friction "
        f"{slide:.1f}x the load"
    )
    if "broken-cable" in kinds:
        level = along + sideways < 1e-9
        why = "until the supervisor notices, the gait goes on with three cables"
        return Expectation(
            True if level else None, f"{'level: gravity holds it' if level else 'open'}: {why}"
        )
    if moment < 1e-9:
        held = slide >= SLIDE_MARGIN
        return Expectation(True if held else None, f"level: gravity holds it ({figures})")
    ratio = pressing / needed
    if ratio <= FALLS_AT / HOLDS_AT * (1 - CLEAR_MARGIN) or slide < 1 / SLIDE_MARGIN:
        return Expectation(False, f"falls: {figures}")
    built = (claw_pull(params, (), case.curvature) + normal) / needed
    if ratio >= min(1 + CLEAR_MARGIN, built) and slide >= SLIDE_MARGIN:
        return Expectation(True, f"holds: {figures}")
    return Expectation(None, f"open: {figures}")


@dataclass(frozen=True)
class FaultJob:
    """One row: a case under one fault (``none``: as built), always under the supervisor."""

    case: Case
    fault: str
    params: Params
    seed: int = 0


def _faults(spec: str) -> tuple[Fault, ...]:
    return () if spec == "none" else (parse_fault(spec),)


def run_row(job: FaultJob) -> dict[str, Any]:
    """Fly one row and set it beside what is expected."""
    from springworm_sim.benchmarks.suite import mission_metrics
    from springworm_sim.mission.run import MissionParams

    case, faults = job.case, _faults(job.fault)
    if case.mission:
        mission = MissionParams(faults=faults, supervise=True)
        m = mission_metrics(case.scene, job.params, job.seed, mission)
        distance = m["path_length_mm"]
    else:
        rollout = RolloutJob(
            case.scene,
            case.gait,
            case.duration,
            case.payload,
            job.seed,
            params=job.params,
            faults=faults,
            supervise=True,
        )
        m = run_job(rollout)
        distance = m["distance_mm"]
    expected = expect(case, faults, job.params)
    survived = not m["fell"]
    return {
        "scenario": case.name,
        "fault": job.fault,
        "survived": survived,
        "distance_mm": round(float(distance), 1),
        "max_slip_mm": round(float(m["max_slip_mm"]), 2),
        "expected": expected.why,
        "expected_survived": expected.survives,
        "agrees": None if expected.survives is None else expected.survives == survived,
        "faults_detected": m["faults_detected"],
        "sim_time_s": round(float(m["sim_time_s"]), 1),
    }


def run_table(
    params: Params,
    workers: int | None = None,
    progress: bool = True,
    scheduler: str | None = None,
    cases: Sequence[Case] = CASES,
    faults: Sequence[str] = TABLE_FAULTS,
) -> list[dict[str, Any]]:
    """Every case under every fault, on the engine; rows in the order of cases, then faults."""
    jobs = [FaultJob(case, fault, params) for case in cases for fault in faults]
    run: Callable[[FaultJob], dict[str, Any]] = run_row
    return run_batch(jobs, workers, True, progress, fn=run, scheduler=scheduler)


def table_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """The rows as a Markdown table, with the expectation and whether it agrees."""
    head = (
        "| scenario | fault | survived | distance mm | max slip mm | detected | expected | agrees |"
    )
    lines = [head, "|" + "---|" * 8]
    for r in rows:
        found = ", ".join(sorted({d["kind"] for d in r["faults_detected"] or []})) or "-"
        agrees = {None: "open", True: "yes", False: "NO"}[r["agrees"]]
        lines.append(
            f"| {r['scenario']} | {r['fault']} | {r['survived']} | {r['distance_mm']:.1f} | "
            f"{r['max_slip_mm']:.2f} | {found} | {r['expected']} | {agrees} |"
        )
    return "\n".join(lines)
