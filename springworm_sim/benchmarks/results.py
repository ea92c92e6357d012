"""What a benchmark run gives back: a verdict per check, per scenario and for the suite; and
the speed figures of ``bench --perf``.

The registry grades metrics into ``CheckResult``s, the suite runner gathers them into a
``ScenarioResult`` per scenario and a ``SuiteResult``, and the report reads those. ``to_json``
gives each as the ``springworm bench --json`` file holds it, and ``from_json`` reads it back
(tables from a committed file, without a rerun). The speed figures are JSON as measured
(``perf.measure``), typed here as ``Perf``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, TypedDict

from springworm_sim.params import Params, from_dict, to_dict
from springworm_sim.runner.batch import Metrics
from springworm_sim.validate import Check

MetricValue = float | int | bool | None
"""A graded figure: a number, a yes/no, or None where the run produced none."""


@dataclass(frozen=True)
class CheckResult:
    """One metric of a run against its threshold, and the source the threshold comes from."""

    metric: str
    value: MetricValue
    threshold: str
    passed: bool
    source: str
    known_limit: str = ""  # why physics keeps this figure from its threshold (not a regression)

    @classmethod
    def of(cls, check: Check) -> CheckResult:
        """A validation figure's check, as the suite reports it."""
        return cls(
            check.figure,
            check.value,
            check.threshold,
            check.passed,
            check.source,
            check.known_limit,
        )

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> CheckResult:
        """A check read back from the suite's JSON."""
        return cls(
            data["metric"],
            data["value"],
            data["threshold"],
            data["passed"],
            data["source"],
            data.get("known_limit", ""),
        )

    def to_json(self) -> dict[str, object]:
        """The check as the suite's JSON holds it (``known_limit`` only where there is one)."""
        return {
            "metric": self.metric,
            "value": self.value,
            "threshold": self.threshold,
            "passed": self.passed,
            "source": self.source,
            **({"known_limit": self.known_limit} if self.known_limit else {}),
        }


@dataclass(frozen=True)
class SeedVerdict:
    """How a scenario did under one seed."""

    seed: int
    passed: bool
    value: MetricValue

    def to_json(self) -> dict[str, object]:
        """The verdict as the suite's JSON holds it."""
        return {"seed": self.seed, "passed": self.passed, "value": self.value}


@dataclass(frozen=True)
class ScenarioResult:
    """A scenario's entry in the suite: its checks, its headline figure and its metrics.

    ``passed`` unless a check failed that is not a known physical limit (under every seed, once
    the seeds are merged: ``seeds`` then holds each seed's verdict and the entry is the first
    failing seed's, else seed 0's).
    """

    name: str
    passed: bool
    seed: int
    real_time_factor: float | None
    wall_time_s: float
    figure: str  # the headline metric
    value: MetricValue  # the headline metric's value
    checks: tuple[CheckResult, ...]
    metrics: Metrics  # the run's metrics, without its params
    known_failure: str = ""  # the open bug the registry names for this scenario
    error: str | None = None  # why the simulation could not finish, when it diverged
    seeds: tuple[SeedVerdict, ...] = ()

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> ScenarioResult:
        """An entry read back from the suite's JSON (``regression`` follows from the rest)."""
        return cls(
            name=data["name"],
            passed=data["passed"],
            seed=data["seed"],
            real_time_factor=data["real_time_factor"],
            wall_time_s=data["wall_time_s"],
            figure=data["figure"],
            value=data["value"],
            checks=tuple(CheckResult.from_json(c) for c in data["checks"]),
            metrics=data["metrics"],
            known_failure=data.get("known_failure", ""),
            error=data.get("error"),
            seeds=tuple(SeedVerdict(**s) for s in data.get("seeds", [])),
        )

    @property
    def regression(self) -> bool:
        """The verdict disagrees with the registry: an unexpected failure, or a known failure
        that now passes."""
        return self.passed == bool(self.known_failure)

    def to_json(self) -> dict[str, object]:
        """The entry as the suite's JSON holds it (optional keys only where they apply)."""
        return {
            "name": self.name,
            "passed": self.passed,
            "regression": self.regression,
            "seed": self.seed,
            **({"known_failure": self.known_failure} if self.known_failure else {}),
            "real_time_factor": self.real_time_factor,
            "wall_time_s": self.wall_time_s,
            "figure": self.figure,
            "value": self.value,
            "checks": [c.to_json() for c in self.checks],
            "metrics": self.metrics,
            **({"error": self.error} if self.error is not None else {}),
            **({"seeds": [s.to_json() for s in self.seeds]} if self.seeds else {}),
        }


@dataclass(frozen=True)
class SuiteResult:
    """The suite: every scenario's entry, how it was run and how long it took."""

    scenarios: tuple[ScenarioResult, ...]
    wall_time_s: float
    quick: bool
    seeds: int
    params: Params

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> SuiteResult:
        """A suite read back from its JSON (a committed ``springworm bench --json`` file), for
        tables without a rerun; ``passed`` and ``regressions`` follow from the entries."""
        return cls(
            scenarios=tuple(ScenarioResult.from_json(r) for r in data["scenarios"]),
            wall_time_s=data["wall_time_s"],
            quick=data["quick"],
            seeds=data["seeds"],
            params=from_dict(data["params"], origin="the suite's JSON"),
        )

    @property
    def passed(self) -> bool:
        """Every scenario passed."""
        return all(r.passed for r in self.scenarios)

    @property
    def regressions(self) -> list[str]:
        """The scenarios whose verdict disagrees with the registry."""
        return [r.name for r in self.scenarios if r.regression]

    def to_json(self) -> dict[str, object]:
        """The ``springworm bench --json`` file's content."""
        return {
            "passed": self.passed,
            "regressions": self.regressions,
            "wall_time_s": self.wall_time_s,
            "quick": self.quick,
            "seeds": self.seeds,
            "params": to_dict(self.params),
            "scenarios": [r.to_json() for r in self.scenarios],
        }


class Profile(TypedDict):
    """Where a step's time goes (us a step, by MuJoCo stage) and what a step solves, on average."""

    stages_us: dict[str, float]
    contacts: float
    constraint_rows: float
    solver_iterations: float


class FlatForward(TypedDict):
    """The flat crawl's speed: the pipeline, its bare step loop, a fresh process, the profile."""

    sim_time_s: float
    real_time_factor: float
    whole_process_real_time_factor: float
    whole_process_s: float
    bare_step_real_time_factor: float
    overhead_ratio: float
    overhead_ratio_passes: list[float]
    bare_replay_identical: bool
    us_per_step: float
    mean_speed_mm_s: float
    profile: Profile


class BatchSpeed(TypedDict):
    """Batched open-loop rollouts on 1 and 2 threads (``steps_per_s`` keyed "1" and "2")."""

    rollouts: int
    steps_each: int
    steps_per_s: dict[str, float]
    scaling: float
    scaling_passes: list[float]


class Yardstick(TypedDict):
    """dm_control's suite humanoid, stepped bare in the same run."""

    humanoid_real_time_factor: float
    humanoid_us_per_step: float
    humanoid_timestep: float
    humanoid_nv: int
    humanoid_contacts_at_end: int


class ModelSize(TypedDict):
    """What was measured: the model's size and the solver options."""

    nv: int
    ngeom: int
    timestep: float
    integrator: str
    solver: str
    cone: str
    segments: int


class Perf(TypedDict):
    """Every figure of ``springworm bench --perf`` (its JSON holds them under "perf")."""

    flat_forward: FlatForward
    batch: BatchSpeed
    yardstick: Yardstick
    compile_ms: float
    render_fps: float
    render_size: list[int]
    model: ModelSize
