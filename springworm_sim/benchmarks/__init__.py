"""The locomotion benchmark suite: scenarios with thresholds from the article, run in parallel.

A scenario binds a scene, a gait, a duration, a payload and the checks it must pass, each with
the article's figure it comes from. ``run_suite`` runs the scenarios on a process pool (the
Python controller holds the GIL, so processes, not threads, use the cores), and the suite passes
only when every check does. Two kinds of failure are named in the registry rather than hidden:
a check's ``known_limit`` is a figure that physics keeps from its threshold (documented where the
figure is produced); a scenario's ``known_failure`` is an open bug, with the issue that tracks it.
Both are shown as failing in every table and in the JSON; the command's exit status flags only
regressions: an unexpected failure, or a known failure that now passes (so the list cannot rot).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

from springworm_sim.params import ParamError, Params, SimulationError, to_dict
from springworm_sim.runner.batch import RolloutJob, run_batch, run_job
from springworm_sim.validate import Check, suite_checks


@dataclass(frozen=True)
class Threshold:
    """A bound on one metric of a rollout: ``lo <= value <= hi``, or ``value == equals``."""

    metric: str
    source: str
    lo: float | None = None
    hi: float | None = None
    equals: bool | None = None

    @property
    def text(self) -> str:
        if self.equals is not None:
            return f"== {str(self.equals).lower()}"
        if self.lo is not None and self.hi is not None:
            mid, tol = (self.lo + self.hi) / 2, (self.hi - self.lo) / 2
            return f"{mid:g} +- {tol:g}"
        return f">= {self.lo:g}" if self.lo is not None else f"<= {self.hi:g}"

    def check(self, metrics: dict) -> Check:
        value = metrics[self.metric]
        if self.equals is not None:
            passed = value is self.equals
        else:
            passed = (
                value is not None
                and (self.lo is None or value >= self.lo)
                and (self.hi is None or value <= self.hi)
            )
        return Check(self.metric, value, self.text, bool(passed), self.source)


def at_least(metric: str, value: float, source: str) -> Threshold:
    return Threshold(metric, source, lo=value)


def at_most(metric: str, value: float, source: str) -> Threshold:
    return Threshold(metric, source, hi=value)


def within(metric: str, centre: float, tol: float, source: str) -> Threshold:
    return Threshold(metric, source, lo=centre - tol, hi=centre + tol)


def equals(metric: str, value: bool, source: str) -> Threshold:
    return Threshold(metric, source, equals=value)


HOLDS = equals("fell", False, "the robot never fell in the article's trials")


@dataclass(frozen=True)
class Scenario:
    """One benchmark: a rollout (``scene``, ``gait``, ...) or the validation bench test."""

    name: str
    figure: str  # the headline metric, for tables and the plot
    checks: tuple[Threshold, ...] = ()
    scene: str = "flat"
    gait: str = "forward"
    duration: float = 45.0
    quick_duration: float | None = None  # shorter for --quick, still long enough to mean it
    payload: float = 0.0
    overrides: tuple[str, ...] = ()
    kind: str = "rollout"  # or "validation" (the [model] bench test) or "mission" (on rpv)
    known_failure: str = ""  # an open bug that makes this scenario fail, and where it is tracked

    def job(self, quick: bool, params: Params, seed: int = 0) -> RolloutJob:
        duration = self.quick_duration if quick and self.quick_duration else self.duration
        return RolloutJob(
            self.scene,
            self.gait,
            duration,
            self.payload,
            seed=seed,
            overrides=self.overrides,
            params=params,
        )


FIG8 = "article Fig. 8 / issue 3 table"
SCENARIOS: tuple[Scenario, ...] = (
    Scenario("validation", "pitch max head position error (mm)", kind="validation"),
    Scenario(
        "flat_forward",
        "mean_speed_mm_s",
        (
            within("mean_speed_mm_s", 8.9, 8.9 * 0.15, "article: maximum speed 8.9 mm/s, +-15 %"),
            within("stride_mm", 34.0, 4.0, "article Fig. 8a: stride 34 mm"),
            HOLDS,
        ),
        duration=45.0,
        quick_duration=25.0,
    ),
    Scenario(
        "flat_backward",
        "mean_speed_mm_s",
        (at_least("mean_speed_mm_s", 6.5, "article: backward crawling, " + FIG8), HOLDS),
        gait="backward",
        duration=45.0,
        quick_duration=25.0,
    ),
    Scenario(
        "flat_turn_90",
        "heading_change_deg",
        (within("heading_change_deg", 90.0, 10.0, "article: turning crawling"), HOLDS),
        gait="turn:angle_deg=90",
        duration=30.0,
    ),
    Scenario(
        "flat_spin",
        "heading_change_deg",
        (within("heading_change_deg", 360.0, 20.0, "article: 360-degree turning"), HOLDS),
        gait="spin",
        duration=90.0,
    ),
    Scenario(
        "step_20mm",
        "crossed",
        (equals("crossed", True, "article Fig. 8a: climbs a 2 cm step"), HOLDS),
        scene="step",
        gait="climb-step",
        duration=120.0,
    ),
    Scenario(
        "ditch_40mm",
        "crossed",
        (equals("crossed", True, "article Fig. 8a: crosses a 4 cm deep ditch"), HOLDS),
        scene="ditch",
        gait="cross-ditch",
        duration=60.0,
    ),
    Scenario(
        "wall_forward_0.5kg",
        "distance_mm",
        (at_least("distance_mm", 150.0, "article Fig. 8b: climbs the wall with a payload"), HOLDS),
        scene="wall",
        duration=60.0,
        payload=0.5,
    ),
    Scenario(
        "wall_magnets_off",
        "fell",
        (equals("fell", True, "negative control: no adhesion, no hold"),),
        scene="wall",
        gait="hold",
        duration=5.0,
        overrides=("claws.magnet_force=0",),
    ),
    Scenario(
        "wall_forward_3kg",
        "distance_mm",
        (at_most("distance_mm", 0.0, "negative control: 3 kg is 3x the article's 1 kg payload"),),
        scene="wall",
        duration=40.0,
        payload=3.0,
    ),
    Scenario(
        "wall_turn_90",
        "heading_change_deg",
        (
            within("heading_change_deg", 90.0, 15.0, "article Fig. 8b: 90-degree turn on the wall"),
            HOLDS,
        ),
        scene="wall",
        gait="turn:angle_deg=90",
        duration=30.0,
    ),
    Scenario(
        "wall_lateral",
        "distance_mm",
        (at_least("distance_mm", 60.0, "article Fig. 8b: lateral climbing"), HOLDS),
        scene="wall",
        gait="lateral:direction=left",
        duration=45.0,
    ),
    Scenario(
        "pipe_forward",
        "distance_mm",
        (at_least("distance_mm", 150.0, "article Fig. 8c: climbs a 31 cm pipe"), HOLDS),
        scene="pipe",
        duration=60.0,
    ),
    Scenario(
        "pipe_turn_45",
        "heading_change_deg",
        (within("heading_change_deg", 45.0, 10.0, "article Fig. 8c: turns on the pipe"), HOLDS),
        scene="pipe",
        gait="turn:angle_deg=45",
        duration=30.0,
    ),
    Scenario(
        "sphere_forward_1kg",
        "distance_mm",
        (at_least("distance_mm", 150.0, "article Fig. 9: 1 kg payload on the RPV sphere"), HOLDS),
        scene="sphere",
        duration=60.0,
        payload=1.0,
    ),
    Scenario(
        "sphere_spin",
        "heading_change_deg",
        (
            within(
                "heading_change_deg", 360.0, 20.0, "article Fig. 9: 360-degree turn on the sphere"
            ),
            HOLDS,
        ),
        scene="sphere",
        gait="spin",
        duration=90.0,
    ),
    Scenario(
        "sphere_lateral",
        "distance_mm",
        (at_least("distance_mm", 60.0, "article Fig. 9: lateral crawling on the sphere"), HOLDS),
        scene="sphere",
        gait="lateral:direction=left",
        duration=45.0,
    ),
    Scenario(
        "rpv_mission",
        "welds_inspected",
        (
            equals("completed", True, "article Fig. 10: the CRDM weld inspection on a 1:1 head"),
            equals("reached_top", True, "issue 5: climbs to the top of the head"),
            equals("returned", True, "issue 5: back within 50 mm of the start"),
            HOLDS,
            at_least("welds_inspected", 4, "issue 5: at least 4 welds inspected"),
            at_most("collisions", 0, "the worm passes between the nozzles without touching them"),
        ),
        scene="rpv",
        kind="mission",
        duration=600.0,
    ),
)
"""Every benchmark by name: the [locomotion] table, its negative controls and the validation."""

REGISTRY = {s.name: s for s in SCENARIOS}


def mission_metrics(scene_spec: str, params: Params, seed: int = 0) -> dict:
    """Plan the route on the scene, drive it and grade it (the ``springworm mission`` JSON)."""
    from springworm_sim.mission.route import plan_route
    from springworm_sim.mission.run import grade, reactor_scene, run_mission
    from springworm_sim.scenes import build_scene

    scene = reactor_scene(build_scene(scene_spec, params))
    route = plan_route(scene.vessel)
    traj, views = run_mission(scene, route, progress=False, seed=seed)
    return {**grade(scene, route, traj, views)[0], "commands": traj.info["commands"]}


def select(only: str | None) -> list[Scenario]:
    """The scenarios named in a comma-separated list (all when ``only`` is None)."""
    if only is None:
        return list(SCENARIOS)
    names = [n.strip() for n in only.split(",") if n.strip()]
    if not names:
        raise ParamError(f"--only {only!r}: names no scenario; allowed: {', '.join(REGISTRY)}")
    unknown = [n for n in names if n not in REGISTRY]
    if unknown:
        raise ParamError(f"--only: unknown scenario {unknown[0]!r}; allowed: {', '.join(REGISTRY)}")
    return [REGISTRY[n] for n in names]


@dataclass(frozen=True)
class _Task:
    """What a worker process needs to run one scenario."""

    scenario: Scenario
    quick: bool
    params: Params = field(default_factory=Params)
    seed: int = 0


def _run_task(task: _Task) -> dict:
    """Run one scenario and grade it (in a worker process); a diverging simulation fails the
    scenario (with the reason) rather than the suite."""
    start = time.perf_counter()
    s = task.scenario
    try:
        return _grade(task, start)
    except SimulationError as exc:
        failed = Check("simulation", None, "stable", False, str(exc))
        return {**_record(s, [failed], None, {}, start, task.seed), "error": str(exc)}


def _grade(task: _Task, start: float) -> dict:
    """Run the scenario and check every threshold."""
    s = task.scenario
    if s.kind == "validation":
        results = suite_checks(task.params)
        rtf, metrics = None, {}
    else:
        metrics = (
            run_job(s.job(task.quick, task.params, task.seed))
            if s.kind == "rollout"
            else mission_metrics(s.scene, task.params, task.seed)
        )
        results = [t.check(metrics) for t in s.checks]
        rtf = metrics["real_time_factor"]
    return _record(s, results, rtf, metrics, start, task.seed)


def _record(
    s: Scenario, results: list[Check], rtf: float | None, metrics: dict, start: float, seed: int
) -> dict:
    """A scenario's entry in the suite: passed unless a check failed that is not a known
    physical limit; a regression when that disagrees with the registry's known failure."""
    passed = all(c.passed or c.known_limit for c in results)
    figure = next((c for c in results if c.figure == s.figure), results[0])
    return {
        "name": s.name,
        "passed": passed,
        "regression": passed == bool(s.known_failure),
        "seed": seed,
        **({"known_failure": s.known_failure} if s.known_failure else {}),
        "real_time_factor": rtf,
        "wall_time_s": time.perf_counter() - start,
        "figure": s.figure,
        "value": figure.value,
        "checks": [
            {
                "metric": c.figure,
                "value": c.value,
                "threshold": c.threshold,
                "passed": c.passed,
                "source": c.source,
                **({"known_limit": c.known_limit} if c.known_limit else {}),
            }
            for c in results
        ],
        "metrics": {k: v for k, v in metrics.items() if k != "params"},
    }


def run_suite(
    scenarios: Sequence[Scenario],
    quick: bool = False,
    params: Params | None = None,
    workers: int | None = None,
    progress: bool = True,
    seeds: int = 1,
) -> dict:
    """Run the scenarios in parallel (longest first, so the pool ends together), each under
    ``seeds`` seeds (0, 1, ...; the validation bench has none): a scenario passes only if it
    passes under every seed, and its entry shows the first seed that fails (else seed 0)."""
    if seeds < 1:
        raise ParamError(f"--seeds {seeds}: must be >= 1")
    params = params or Params()
    start = time.perf_counter()
    order = sorted(
        scenarios, key=lambda s: -(s.quick_duration if quick and s.quick_duration else s.duration)
    )
    tasks = [
        _Task(s, quick, params, seed)
        for s in order
        for seed in range(1 if s.kind == "validation" else seeds)
    ]
    done = run_batch(tasks, workers, processes=True, progress=progress, fn=_run_task)
    results = [_merge_seeds(s, [r for r in done if r["name"] == s.name]) for s in scenarios]
    return {
        "passed": all(r["passed"] for r in results),
        "regressions": [r["name"] for r in results if r["regression"]],
        "wall_time_s": time.perf_counter() - start,
        "quick": quick,
        "seeds": seeds,
        "params": to_dict(params),
        "scenarios": results,
    }


def _merge_seeds(s: Scenario, runs: list[dict]) -> dict:
    """One entry for a scenario run under several seeds: the first failing seed's (else seed
    0's), passed only if every seed passed, with each seed's verdict and figure."""
    runs = sorted(runs, key=lambda r: r["seed"])
    shown = next((r for r in runs if not r["passed"]), runs[0])
    passed = all(r["passed"] for r in runs)
    return {
        **shown,
        "passed": passed,
        "regression": passed == bool(s.known_failure),
        "seeds": [{"seed": r["seed"], "passed": r["passed"], "value": r["value"]} for r in runs],
    }


def table(suite: dict) -> str:
    """The suite as a plain-text table: scenario, figure, value, threshold, pass, RTF."""
    rows = [("scenario", "figure", "value", "threshold", "pass", "RTF")]
    for r in suite["scenarios"]:
        for c in r["checks"]:
            verdict = _verdict(r, c, "pass", "FAIL")
            rtf = r["real_time_factor"]
            rows.append(
                (
                    _label(r),
                    c["metric"],
                    _fmt(c["value"]),
                    c["threshold"],
                    verdict,
                    "-" if rtf is None else f"{rtf:.2f}",
                )
            )
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    return "\n".join(
        "  ".join(v.ljust(w) for v, w in zip(row, widths, strict=True)).rstrip() for row in rows
    )


def _verdict(scenario: dict, check: dict, yes: str, no: str) -> str:
    """How a check reads in a table: pass, fail, or a failure the registry names."""
    if check["passed"]:
        return yes
    if "known_limit" in check:
        return "no (physical limit)" if yes == "yes" else "limit"
    if "known_failure" in scenario:
        return "no (known bug)" if yes == "yes" else "known"
    return no


def _label(scenario: dict) -> str:
    """A scenario's name, with the seed shown and how many seeds passed when it ran several."""
    seeds = scenario.get("seeds", [])
    if len(seeds) < 2:
        return scenario["name"]
    ok = sum(x["passed"] for x in seeds)
    return f"{scenario['name']} (seed {scenario['seed']}; {ok}/{len(seeds)} seeds pass)"


def _fmt(value: object) -> str:
    if isinstance(value, bool) or value is None:
        return str(value).lower()
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def report(suite: dict, plot_name: str | None = None) -> str:
    """The suite as Markdown: the verdict, the table of checks, and the plot when there is one."""
    verdict = "passed" if suite["passed"] else "FAILED"
    lines = [
        f"# Benchmark suite: {verdict}",
        "",
        f"{len(suite['scenarios'])} scenarios{' (quick)' if suite['quick'] else ''}, "
        f"{suite['wall_time_s']:.0f} s wall.",
        "",
    ]
    if plot_name:
        lines += [f"![headline figures]({plot_name})", ""]
    lines += [
        "| scenario | figure | value | threshold | pass | real-time factor | source |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in suite["scenarios"]:
        rtf = "-" if r["real_time_factor"] is None else f"{r['real_time_factor']:.2f}"
        for c in r["checks"]:
            verdict = _verdict(r, c, "yes", "**no**")
            lines.append(
                f"| {_label(r)} | {c['metric']} | {_fmt(c['value'])} | "
                f"{c['threshold']} | {verdict} | {rtf} | {c['source']} |"
            )
    limits = [(r["name"], c) for r in suite["scenarios"] for c in r["checks"] if "known_limit" in c]
    if limits:
        lines += ["", "Physical limits (failing, shown, not a regression):", ""]
        lines += [f"- {name}, {c['metric']}: {c['known_limit']}" for name, c in limits]
    known = [r for r in suite["scenarios"] if "known_failure" in r]
    if known:
        lines += ["", "Known failures (open bugs; a pass here is flagged too):", ""]
        lines += [
            f"- {r['name']} ({'now passes' if r['passed'] else 'fails'}): {r['known_failure']}"
            for r in known
        ]
    return "\n".join(lines) + "\n"
