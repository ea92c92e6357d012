"""The whole inspection: every sortie of a survey (``mission.survey``) flown from the launch
plate outside the hole and back, and the head graded over all of them.

Each sortie is a rollout of its own from the scene's start: it ends back on the launch plate
(within ``MissionParams.return_tolerance``), where the operator lets the claws' coils cool and
sets the worm square on the plate for the next. Sorties share nothing, so they fly in parallel
processes, and the result does not depend on how many: each rollout is deterministic.

After the planned sorties the operator reviews the footage, as a real inspection does: the
ring points the head camera imaged, in every sortie's views, count as seen, and the survey plans
sorties to what is left (``revisits`` rounds at most, each by the ports as the first plan,
the odd rounds by the other port first: the first port's looks have just missed what is left).
A look the worm could not turn to from where it stood, or one that stood it too far off its
station, is so flown again on a tour of its own, arriving otherwise; where the survey has no
other look for a point it is the same look, which can miss it again the same way. A round
whose sorties have all been flown before is not flown: the flight is deterministic, so it
would image nothing new.

The graded whole joins the sorties one after another (``joined``): its coverage and cracks
are those of every pose of every sortie; its report and video show every sortie.
"""

from __future__ import annotations

import pickle
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from tqdm import tqdm

from springworm_sim.mission.coverage import ring_coverage
from springworm_sim.mission.run import (
    COVERAGE_SAMPLE_S,
    MissionParams,
    MissionRun,
    Views,
    fly,
    inspection,
    reactor_scene,
)
from springworm_sim.mission.survey import Survey, plan_survey
from springworm_sim.mission.tour import Tour, plan_tours
from springworm_sim.mission.viewpoint import way_in
from springworm_sim.params import ParamError, Params
from springworm_sim.params.io import parse_spec
from springworm_sim.runner import engine
from springworm_sim.scenes import build_scene
from springworm_sim.scenes.rpv import RpvScene
from springworm_sim.scenes.vessel import VesselLayout
from springworm_sim.sim.simulation import Trajectory

TIME_ALLOWANCE = 2.0  # times a sortie's estimated time before it is called off
REVISITS = 2  # rounds of sorties to what the footage so far has not imaged (assumed: an
# operator goes back for a gap, and a second time; each round costs a sortie or few)
SUMMED = (
    "collisions",
    "rim_contacts",
    "looks_skipped",
    "looks_shortened",
    "sim_time_s",
    "path_length_mm",
    "planned_path_length_mm",
)
ALL = ("completed", "reached_top", "returned", "entered", "exited")
TABLE = (
    *ALL,
    "fell",
    "collisions",
    "rim_contacts",
    "sim_time_s",
    "path_length_mm",
    "return_error_mm",
    "welds_covered",
)


@dataclass(frozen=True)
class Campaign:
    """A flown survey: each sortie's run, and all of them joined and graded as one."""

    runs: tuple[MissionRun, ...]
    joined: MissionRun


@dataclass(frozen=True)
class PortPlan:
    """The sorties by one port: its number, its scene spec (the fixture in that port), scene,
    survey and tours, and the round they fly in (0: the plan; 1 and on: revisits)."""

    port: int
    spec: str
    scene: RpvScene
    survey: Survey
    tours: tuple[Tour, ...]
    round: int = 0


@dataclass(frozen=True)
class Inspection:
    """The whole inspection of a head: the plan by each port used, the sorties flown."""

    plans: tuple[PortPlan, ...]
    campaign: Campaign

    @property
    def flights(self) -> list[tuple[str, Tour]]:
        """Every sortie: the scene spec it flies on and its tour, port by port."""
        return [(plan.spec, tour) for plan in self.plans for tour in plan.tours]


def first_port(spec: str) -> tuple[str, int]:
    """The ``rpv`` scene spec less its ``entry`` option, and the port the inspection enters by
    first: ``entry`` (1 or 2), port 1 if it has none."""
    name, options = parse_spec(spec, "scene")
    if name != "rpv":
        raise ParamError(f"--scene {spec}: the mission runs on the rpv scene")
    entry = options.pop("entry", "1")
    if entry not in ("1", "2"):
        raise ParamError(
            f"--scene {spec}: --scope full enters by port 1 or 2 first (entry=1 or 2), got "
            f"entry={entry}"
        )
    rest = ",".join(f"{key}={value}" for key, value in options.items())
    return f"{name}:{rest}" if rest else name, int(entry)


def entry_scene(spec: str, params: Params, port: int = 1) -> tuple[str, RpvScene]:
    """The ``rpv`` scene spec (less any ``entry``) with the deployment fixture in ``port``,
    and its scene."""
    spec, _ = first_port(spec)
    spec = f"{spec}{',' if ':' in spec else ':'}entry={port}"
    return spec, reactor_scene(build_scene(spec, params))


def plan_ports(
    spec: str, params: Params, seen: np.ndarray | None = None, round: int = 0
) -> tuple[PortPlan, ...]:
    """The survey by the first port (``first_port``), and if its fixture hides part of a ring
    from every place the worm can reach from there (the welds either side of it), the survey
    by the other port of what is left (what the first's survey images wherever the worm
    stands counts as seen); one clear error naming the welds if even that leaves some of a
    ring unseen. A revisit (``round`` 1 and on) plans only what is not ``seen`` (k, m: what
    the sorties flown so far imaged), each port's plan only if it has a sortie to fly, and
    leaves out what neither port can image; an odd round goes in by the other port first, so
    that a point the first port's looks missed is looked at from elsewhere where it can be."""
    spec, port = first_port(spec)
    if seen is not None and round % 2:
        port = 3 - port
    first = _port_plan(spec, params, port, seen, require_all=False, round=round)
    sure = first.survey.predicted & ~first.survey.fragile
    if seen is not None:
        sure |= seen
    plans = [first]
    if not sure.all():
        plans.append(_port_plan(spec, params, 3 - port, sure, seen is None, round))
    return tuple(p for p in plans if p.tours or seen is None)


def _port_plan(
    spec: str,
    params: Params,
    port: int,
    covered: np.ndarray | None,
    require_all: bool,
    round: int = 0,
) -> PortPlan:
    """The survey and tours by one port, counting as imaged the ``covered`` ring points (the
    other port's survey's) and what the way in images."""
    spec, scene = entry_scene(spec, params, port)
    layout = scene.vessel
    heading = layout.surface.forward_at(layout.inside)
    survey = plan_survey(
        layout,
        layout.inside,
        heading,
        passing=way_in(layout),
        require_all=require_all,
        covered=covered,
    )
    return PortPlan(port, spec, scene, survey, plan_tours(survey, layout=layout), round)


def inspect_head(
    spec: str,
    params: Params,
    mission: MissionParams | None = None,
    progress: bool = True,
    seed: int = 0,
    workers: int = 1,
    revisits: int = REVISITS,
) -> Inspection:
    """Plan the survey of the head ``spec`` by its ports, fly every sortie, and up to
    ``revisits`` times plan and fly sorties to what the footage has not imaged: ``springworm
    mission --scope full`` and the ``rpv_full`` benchmark."""
    if not 0 <= revisits <= 10:
        raise ParamError(f"--revisits {revisits}: must be in [0, 10]")
    start = time.perf_counter()
    plans = list(plan_ports(spec, params))
    scene = plans[0].scene
    flight = _Flight(spec, scene, params, mission, seed, workers, progress)
    flight.fly(plans)
    for round in range(1, revisits + 1):
        if flight.seen.all():
            break
        more = plan_ports(spec, params, flight.seen, round)
        if not more or _flown_before(more, plans):
            break
        plans += more
        flight.fly(more)
    flight.bar.close()
    joined = join(scene, flight.runs, time.perf_counter() - start, flight.layouts)
    joined.metrics["revisit_sorties"] = sum(len(p.tours) for p in plans if p.round)
    flown_by = [(p.port, p.round) for p in plans for _ in p.tours]
    for row, (port, round) in zip(joined.metrics["sortie_table"], flown_by, strict=True):
        row.update(port=port, round=round)
    return Inspection(tuple(plans), Campaign(tuple(flight.runs), joined))


@dataclass
class _Flight:
    """The sorties flown so far (of the inspection ``spec``), on their ports' layouts, and the
    ring points (k, m) their head camera imaged, with a progress bar of sorties, welds covered
    and simulated time."""

    spec: str
    scene: RpvScene
    params: Params
    mission: MissionParams | None
    seed: int
    workers: int
    progress: bool
    runs: list[MissionRun] = field(default_factory=list)
    layouts: list[VesselLayout] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.seen = np.zeros((len(self.scene.vessel.labels), 1), bool)
        self.bar = tqdm(total=0, unit="sortie", desc="mission", disable=not self.progress)

    def fly(self, plans: Sequence[PortPlan]) -> None:
        """Fly every sortie of ``plans`` (``workers`` at a time)."""
        sorties = [(plan.spec, tour) for plan in plans for tour in plan.tours]
        layouts = [plan.scene.vessel for plan in plans for _ in plan.tours]
        self.bar.total += len(sorties)
        self._news()
        flown = _flown(self.params, sorties, self.mission, self.seed, self.workers)
        for run, layout in zip(flown, layouts, strict=True):
            self.seen = self.seen | _rings(layout, run)
            self.runs.append(run)
            self.layouts.append(layout)
            self.bar.update(1)
            self._news()

    def _news(self) -> None:
        """The sorties flown, the welds covered and the time simulated so far: on this bar, and
        on the bar of whoever waits on this inspection in a worker (a benchmark's)."""
        covered = f"{int(self.seen.all(axis=1).sum())}/{len(self.seen)}"
        simulated = f"{sum(r.metrics['sim_time_s'] for r in self.runs):.0f}"
        self.bar.set_postfix(welds_covered=covered, sim_s=simulated)
        engine.tell(
            f"{self.spec} seed {self.seed}: {len(self.runs)}/{self.bar.total} sorties, "
            f"{covered} welds covered, {simulated} s simulated"
        )


def _flown_before(plans: Sequence[PortPlan], before: Sequence[PortPlan]) -> bool:
    """Whether every sortie of ``plans`` is one of ``before``'s: the same tour by the same
    port, whose flight (deterministic) would image nothing new."""
    flown = {(p.spec, pickle.dumps(tour)) for p in before for tour in p.tours}
    return all((p.spec, pickle.dumps(tour)) in flown for p in plans for tour in p.tours)


def _flown(
    params: Params,
    sorties: Sequence[tuple[str, Tour]],
    mission: MissionParams | None,
    seed: int,
    workers: int,
) -> Iterator[MissionRun]:
    """Each sortie's run, in order (on the package's cluster when more than one flies)."""
    jobs = [_Sortie(spec, params, tour, mission, seed) for spec, tour in sorties]
    if workers <= 1 or len(jobs) <= 1:
        yield from map(_fly, jobs)
        return
    yield from engine.in_order(jobs, _fly, workers, progress=False, unit="sortie")


@dataclass(frozen=True)
class _Sortie:
    """What a worker needs to fly one sortie."""

    spec: str
    params: Params
    tour: Tour
    mission: MissionParams | None
    seed: int


def _fly(job: _Sortie) -> MissionRun:
    """``fly_sortie`` of one job."""
    return fly_sortie(job.spec, job.params, job.tour, job.mission, job.seed)


def fly_sortie(
    spec: str,
    params: Params,
    tour: Tour,
    mission: MissionParams | None = None,
    seed: int = 0,
    progress: bool = False,
) -> MissionRun:
    """One sortie on the scene ``spec``, built where it runs (in a process of its own when
    sorties fly in parallel), called off at ``TIME_ALLOWANCE`` times its estimated time (or
    the mission's limit, if longer)."""
    scene = reactor_scene(build_scene(spec, params))
    mission = mission or MissionParams()
    limit = max(mission.max_duration, TIME_ALLOWANCE * tour.estimated_s)
    return fly(scene, tour, replace(mission, max_duration=limit), progress=progress, seed=seed)


def _rings(layout: VesselLayout, run: MissionRun) -> np.ndarray:
    """Which ring points (k, m) the run's head camera imaged, on its ``layout``."""
    t = run.traj.time
    every = max(1, round(COVERAGE_SAMPLE_S / (t[1] - t[0])))
    views = run.views
    rings: np.ndarray = ring_coverage(views.positions[::every], views.frames[::every], layout)
    return rings


def join(
    scene: RpvScene,
    runs: Sequence[MissionRun],
    wall_time_s: float,
    layouts: Sequence[VesselLayout] = (),
) -> MissionRun:
    """The sorties one after another as one run: trajectories and views end to end, the
    inspection graded over all of them (each on its ``layouts`` entry, by default the
    scene's), the travel summed or required of every sortie."""
    traj = _joined_trajectory([r.traj for r in runs])
    views = Views(
        *(np.concatenate([getattr(r.views, f) for r in runs]) for f in Views.__dataclass_fields__)
    )
    starts = traj.info["sortie_starts"]
    spans = list(zip(starts, layouts, strict=True)) if layouts else []
    seen, welds = inspection(scene, traj.time, views, spans)
    grades = [r.metrics for r in runs]
    result: dict[str, Any] = {
        **{key: all(g[key] for g in grades) for key in ALL},
        "fell": any(g["fell"] for g in grades),
        **seen,
        **{key: sum(g[key] for g in grades) for key in SUMMED},
        "sorties": len(runs),
        "wall_time_s": wall_time_s,
        "real_time_factor": sum(g["sim_time_s"] for g in grades) / wall_time_s,
        "max_slip_mm": max(g["max_slip_mm"] for g in grades),
        "sortie_table": [
            {"sortie": n, **{key: g[key] for key in TABLE}} for n, g in enumerate(grades)
        ],
    }
    result["completed"] = result["completed"] and seen["welds_covered"] == seen["welds_total"]
    return MissionRun(traj, views, result, welds)


def _joined_trajectory(trajs: Sequence[Trajectory]) -> Trajectory:
    """Trajectories end to end, each one's clock starting a sample after the last one's end;
    ``info["sortie_starts"]``: the sample each one starts at."""
    dt = trajs[0].time[1] - trajs[0].time[0]
    offsets = np.cumsum([0.0, *(t.time[-1] + dt for t in trajs[:-1])])

    def cat(field: str) -> np.ndarray:
        return np.concatenate([getattr(t, field) for t in trajs])

    first = trajs[0]
    return replace(
        first,
        time=np.concatenate([t.time + o for t, o in zip(trajs, offsets, strict=True)]),
        qpos=cat("qpos"),
        tail=cat("tail"),
        head=cat("head"),
        claws={c: np.concatenate([t.claws[c] for t in trajs]) for c in first.claws},
        magnets_on={c: np.concatenate([t.magnets_on[c] for t in trajs]) for c in first.magnets_on},
        seated={c: np.concatenate([t.seated[c] for t in trajs]) for c in first.seated},
        phase_log=[
            (when + o, index, anchor, gait)
            for t, o in zip(trajs, offsets, strict=True)
            for when, index, anchor, gait in t.phase_log
        ],
        cycle_log=[when + o for t, o in zip(trajs, offsets, strict=True) for when in t.cycle_log],
        cycles=sum(t.cycles for t in trajs),
        wall_time_s=sum(t.wall_time_s for t in trajs),
        qpos_final=trajs[-1].qpos_final,
        controls=cat("controls"),
        info={
            "commands": [c for t in trajs for c in t.info.get("commands", [])],
            "sortie_starts": np.cumsum([0, *(len(t.time) for t in trajs[:-1])]).tolist(),
            "faults": trajs[0].info.get("faults", []),
            "faults_detected": _detected(trajs),
        },
    )


def _detected(trajs: Sequence[Trajectory]) -> list[dict[str, object]] | None:
    """What the fault supervisor noticed in each sortie, numbered from 1 (None unwatched)."""
    if all(t.info.get("faults_detected") is None for t in trajs):
        return None
    return [
        {"sortie": k, **found}
        for k, t in enumerate(trajs, start=1)
        for found in t.info.get("faults_detected") or []
    ]
