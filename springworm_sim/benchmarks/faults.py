"""The robustness table (``springworm bench --faults``): the main scenarios under each robot
fault, run under the fault supervisor, each row beside what physics says should happen.

What is expected comes from the model's own figures, not from a run:

- **Holding against tipping.** A claw on a climb comes off by tipping about its lower
  magnets (docs/claw.md). The wall climb with 0.5 kg (weight W = 11.5 N) holds with 5 magnets
  of 12.8 N (64 N, 5.58 W) and falls with 5 of 11.8 N (59 N, 5.14 W): the calibration. On a
  slope of angle a, a claw pulling P carries the tipping load W sin a with P + W cos a
  pressing it on, so the ratio (P + W cos a) / (W sin a) is set against that bracket, P being
  the weaker claw's seated pull under the fault (each magnet's force, its gain, and the law at
  the surface's and the paint's air gap).
- **Holding against sliding.** Friction must carry the load along the surface and a push:
  mu (P + W cos a) against W sin a + F.
  A fault that leaves the claws' pull as built holds where the robot as built holds (every
  case of the table does: the benchmark suite), if friction still clearly carries the load.
- **What the supervisor does.** A stuck relay or a broken cable stops the worm with both
  claws told on: it survives, as one claw carries the worm in every stride.

A case is clear when it is beyond the bracket by ``CLEAR_MARGIN`` either way; the tests
assert the clear cases, and the table says where physics leaves the outcome open.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from springworm_sim.faults import Fault, parse_fault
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


def expect(case: Case, faults: Sequence[Fault], params: Params) -> Expectation:
    """What the model's figures say ``case`` does under ``faults`` (the module's docstring)."""
    kinds = {f.kind for f in faults}
    if kinds & {"stuck-relay", "broken-cable"}:
        return Expectation(True, "stops safely: the supervisor holds with both claws told on")
    heavier = math.prod(f.number("scale") for f in faults if f.kind == "mass")
    weight = (params.masses.total * heavier + case.payload) * GRAVITY
    slope = math.radians(case.slope_deg)
    along, normal = weight * math.sin(slope), weight * math.cos(slope)
    pull = claw_pull(params, faults, case.curvature)
    mu = params.contact.friction * math.prod(
        f.number("scale") for f in faults if f.kind == "friction"
    )
    push = sum(f.number("force") for f in faults if f.kind == "push")
    slide = mu * (pull + normal) / (along + push) if along + push > 0 else math.inf
    figures = f"weaker claw {pull:.1f} N, W {weight:.1f} N, mu {mu:.2f}"
    if along < 1e-9:
        held = slide >= SLIDE_MARGIN
        return Expectation(True if held else None, f"level: gravity holds it ({figures})")
    ratio = (pull + normal) / along
    w_cal = (params.masses.total + CALIBRATION_PAYLOAD) * GRAVITY
    hold, fall = 5 * HOLDS_AT / w_cal, 5 * FALLS_AT / w_cal
    shown = (
        f"{figures}; (P + W cos a) / W sin a = {ratio:.2f}, the wall climb holds at "
        f"{hold:.2f}, falls at {fall:.2f}; friction {slide:.1f}x the load"
    )
    if ratio <= fall * (1 - CLEAR_MARGIN) or slide < 1 / SLIDE_MARGIN:
        return Expectation(False, f"falls: {shown}")
    built = (claw_pull(params, (), case.curvature) + normal) / along
    if ratio >= min(hold * (1 + CLEAR_MARGIN), built) and slide >= SLIDE_MARGIN:
        return Expectation(True, f"holds: {shown}")
    return Expectation(None, f"open: {shown}")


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
