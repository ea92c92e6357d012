"""The benchmark registry: every scenario by name, with the thresholds it must meet and where
each threshold comes from (the article's figures, or the issue that set it).

A scenario binds a scene, a gait, a duration, a payload and the checks it must pass. Two kinds of
failure are named here rather than hidden: a check's ``known_limit`` is a figure that physics keeps
from its threshold (documented where the figure is produced); a scenario's ``known_failure`` is an
open bug, with the issue that tracks it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

from springworm_sim.benchmarks.results import CheckResult, MetricValue
from springworm_sim.params import ParamError, Params, parse_spec
from springworm_sim.runner.batch import RolloutJob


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
        """The bound as the tables show it: ``== true``, ``90 +- 10``, ``>= 150``, ``<= 0``."""
        if self.equals is not None:
            return f"== {str(self.equals).lower()}"
        if self.lo is not None and self.hi is not None:
            mid, tol = (self.lo + self.hi) / 2, (self.hi - self.lo) / 2
            return f"{mid:g} +- {tol:g}"
        return f">= {self.lo:g}" if self.lo is not None else f"<= {self.hi:g}"

    def check(self, metrics: Mapping[str, MetricValue]) -> CheckResult:
        """Grade the metric in a run's metrics (no value is no pass)."""
        value = metrics[self.metric]
        if self.equals is not None:
            passed = value is self.equals
        else:
            passed = (
                value is not None
                and (self.lo is None or value >= self.lo)
                and (self.hi is None or value <= self.hi)
            )
        return CheckResult(self.metric, value, self.text, bool(passed), self.source)


def at_least(metric: str, value: float, source: str) -> Threshold:
    """The metric's value >= ``value``."""
    return Threshold(metric, source, lo=value)


def at_most(metric: str, value: float, source: str) -> Threshold:
    """The metric's value <= ``value``."""
    return Threshold(metric, source, hi=value)


def within(metric: str, centre: float, tol: float, source: str) -> Threshold:
    """The metric's ``centre - tol <= value <= centre + tol``."""
    return Threshold(metric, source, lo=centre - tol, hi=centre + tol)


def equals(metric: str, value: bool, source: str) -> Threshold:
    """The metric's value == ``value`` (a yes/no metric)."""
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
    kind: str = "rollout"  # or "validation" (the [model] bench test), "mission" (one sortie
    # on rpv) or "inspection" (the whole inspection of the head, every sortie)
    known_failure: str = ""  # an open bug that makes this scenario fail, and where it is tracked
    on_request: bool = False  # runs only when named (``--only``): too long for the suite

    def job(self, quick: bool, params: Params, seed: int = 0) -> RolloutJob:
        """The rollout this scenario runs (its quick duration under ``quick``, where it has one)."""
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


def _whole_inspection(name: str, scene: str, how: str) -> Scenario:
    """The whole inspection of the head on ``scene`` (which port it enters by first): every
    weld all round, in and out on every sortie; hours of simulated time, so only when named."""
    return Scenario(
        name,
        "weld_coverage_min",
        (
            equals("completed", True, f"issue 20: the whole inspection, {how}"),
            equals("entered", True, "article Fig. 10: in through the 100 mm hole"),
            equals("exited", True, "issue 20: out through the hole at the end of every sortie"),
            HOLDS,
            at_least("weld_coverage_min", 1.0, "issue 20: every weld imaged all round"),
            at_most("collisions", 0, "the worm passes between the nozzles without touching them"),
        ),
        scene=scene,
        kind="inspection",
        duration=36000.0,
        on_request=True,
    )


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
    Scenario(
        "rpv_entry",
        "exited",
        (
            equals("completed", True, "issue 20: a sortie in through the hole, up and out"),
            equals("entered", True, "article Fig. 10: in through the 100 mm hole"),
            equals("exited", True, "issue 20: out through the hole the way it came"),
            HOLDS,
            at_most("collisions", 0, "the worm passes between the nozzles without touching them"),
        ),
        scene="rpv:entry=1",
        kind="mission",
        duration=600.0,
    ),
    _whole_inspection("rpv_full", "rpv", "every sortie in and out"),
    _whole_inspection("rpv_full_port2", "rpv:entry=2", "in by port 2 first, as by port 1"),
)
"""Every benchmark by name: the [locomotion] table, its negative controls and the validation."""

REGISTRY = {s.name: s for s in SCENARIOS}
"""The scenarios by name."""


def select(only: str | None) -> list[Scenario]:
    """The scenarios named in a comma-separated list (all when ``only`` is None)."""
    if only is None:
        return [s for s in SCENARIOS if not s.on_request]
    names = [n.strip() for n in only.split(",") if n.strip()]
    if not names:
        raise ParamError(f"--only {only!r}: names no scenario; allowed: {', '.join(REGISTRY)}")
    unknown = [n for n in names if n not in REGISTRY]
    if unknown:
        raise ParamError(f"--only: unknown scenario {unknown[0]!r}; allowed: {', '.join(REGISTRY)}")
    return [REGISTRY[n] for n in names]


def under_gait(scenarios: list[Scenario], gait: str) -> list[Scenario]:
    """The scenarios with ``gait`` (``NAME:key=value,...``, for example what ``springworm
    optimize`` found) in place of their own where they run a gait of that name: its options over
    theirs, so a scenario keeps the options it sets that the found gait does not."""
    name, found = parse_spec(gait, "gait")
    swapped = []
    for s in scenarios:
        own_name, own = parse_spec(s.gait, "gait")
        if s.kind == "rollout" and own_name == name:
            options = ",".join(f"{k}={v}" for k, v in {**own, **found}.items())
            s = replace(s, gait=f"{name}:{options}" if options else name)
        swapped.append(s)
    return swapped
