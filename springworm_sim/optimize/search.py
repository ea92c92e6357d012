"""CMA-ES over a search space, scored by a benchmark scenario's headline figure.

Each candidate runs the scenario under a few seeds (the rollouts are noisy: one seed a candidate
and CMA-ES chases the noise) on the batch runner's process pool; its score is the mean of the
figure over the seeds. A candidate that falls or diverges under any seed scores worst. The start
point (today's gait and parameters) runs beside the first generation, so the best found is never
worse than it on the same seeds.
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field

import cma  # type: ignore[import-untyped]
from tqdm import tqdm

from springworm_sim.benchmarks.registry import Scenario
from springworm_sim.optimize.space import Space
from springworm_sim.params import ParamError, Params, SimulationError
from springworm_sim.runner.batch import Metrics, RolloutJob, run_batch, run_job

SIGMA0 = 0.25  # CMA-ES's first step, in the unit cube: a quarter of every range
WORST = 1e9  # the cost of a candidate that fell or diverged (CMA-ES ranks costs only)
GOALS = ("max", "min", "target")


@dataclass(frozen=True)
class Goal:
    """What the score asks of the figure: as large, as small, or as near ``target`` as can be."""

    metric: str
    sense: str
    target: float | None = None

    def cost(self, score: float) -> float:
        """The cost CMA-ES minimises for a candidate's ``score``."""
        if self.sense == "max":
            return -score
        if self.sense == "min":
            return score
        return abs(score - (self.target or 0.0))


def scenario_goal(scenario: Scenario, sense: str | None = None) -> Goal:
    """The scenario's figure and what its threshold asks of it (``sense`` overrides): at least
    -> max, at most -> min, within -> its centre, equals -> max for true, min for false."""
    bound = next((t for t in scenario.checks if t.metric == scenario.figure), None)
    if scenario.kind != "rollout" or bound is None:
        raise ParamError(f"--scenario {scenario.name}: not a rollout with a graded figure")
    target = (bound.lo + bound.hi) / 2 if bound.lo is not None and bound.hi is not None else None
    if sense is None:
        if bound.equals is not None:
            sense = "max" if bound.equals else "min"
        else:
            sense = "target" if target is not None else ("max" if bound.lo is not None else "min")
    if sense == "target" and target is None:
        raise ParamError(f"--goal target: {scenario.name}'s {scenario.figure} has no centre")
    return Goal(scenario.figure, sense, target)


@dataclass(frozen=True)
class Candidate:
    """One evaluated point: its values, gait, per-seed figures and score (None: fell or
    diverged under some seed)."""

    x: tuple[float, ...]
    values: dict[str, float]
    gait: str
    figures: tuple[float | None, ...]
    score: float | None
    cost: float


@dataclass
class Search:
    """A search's start, its generations of candidates, and the best of them."""

    goal: Goal
    start: Candidate
    generations: list[list[Candidate]] = field(default_factory=list)

    @property
    def best(self) -> Candidate:
        """The lowest-cost candidate, the start included."""
        every = [self.start, *(c for gen in self.generations for c in gen)]
        return min(every, key=lambda c: c.cost)


def safe_job(job: RolloutJob) -> Metrics | None:
    """``run_job``, with ``None`` for a rollout that diverged (a process pool's job)."""
    try:
        return run_job(job)
    except SimulationError:
        return None


def _figure(metrics: Metrics | None, metric: str) -> float | None:
    """A rollout's figure as a number, or None where it fell, diverged or has no value."""
    if metrics is None or metrics.get("fell") or metrics.get(metric) is None:
        return None
    return float(metrics[metric])


@dataclass(frozen=True)
class Evaluator:
    """Runs candidates: the scenario under ``seeds`` (from ``seed``) for ``duration`` s."""

    scenario: Scenario
    space: Space
    goal: Goal
    base: Params
    duration: float
    seeds: int = 2
    seed: int = 0
    workers: int | None = None
    scheduler: str | None = None  # a Dask cluster's, instead of the local one

    def jobs(self, x: Sequence[float]) -> list[RolloutJob]:
        """The rollouts that score ``x``, one a seed."""
        params = self.space.params(x, self.base)
        job = dataclasses.replace(
            self.scenario.job(False, params), gait=self.space.gait_spec(x), duration=self.duration
        )
        return [dataclasses.replace(job, seed=self.seed + s) for s in range(self.seeds)]

    def __call__(self, xs: Sequence[Sequence[float]]) -> list[Candidate]:
        """Every point of ``xs`` scored, all their rollouts at once on the process pool."""
        jobs = [job for x in xs for job in self.jobs(x)]
        results = run_batch(jobs, self.workers, True, False, fn=safe_job, scheduler=self.scheduler)
        out = []
        for i, x in enumerate(xs):
            figs = tuple(
                _figure(m, self.goal.metric) for m in results[i * self.seeds :][: self.seeds]
            )
            ok = [f for f in figs if f is not None]
            score = sum(ok) / len(ok) if len(ok) == len(figs) else None
            cost = WORST if score is None else self.goal.cost(score)
            values = self.space.values(x)
            out.append(
                Candidate(tuple(map(float, x)), values, self.space.gait_spec(x), figs, score, cost)
            )
        return out


def optimize(evaluate: Evaluator, budget: int, progress: bool = True) -> Search:
    """CMA-ES with at most ``budget`` candidates (whole generations), the start beside them."""
    space = evaluate.space
    dims = len(space.dims)
    popsize = min(4 + int(3 * math.log(dims)), budget)
    # cma's seed 0 means "from the clock": one past ours keeps every run repeatable. The bounds
    # keep samples in the cube; cma's maximum step derived from them fails in 1-D (pycma
    # issues 86 and 302), where the flat crawl's one option (stride) puts it, so it is lifted.
    opts = {"bounds": [0.0, 1.0], "popsize": popsize, "seed": evaluate.seed + 1, "verbose": -9}
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Optimization in 1-D")
        es = cma.CMAEvolutionStrategy(space.start(), SIGMA0, {**opts, "maxstd": math.inf})
    search: Search | None = None
    with tqdm(total=budget // popsize * popsize, unit="candidate", disable=not progress) as bar:
        for _ in range(budget // popsize):
            xs = es.ask()
            points = [*xs, space.start()] if search is None else xs
            scored = evaluate(points)
            if search is None:
                search = Search(evaluate.goal, scored.pop())
            es.tell(xs, [c.cost for c in scored])
            search.generations.append(scored)
            bar.update(len(xs))
            bar.set_postfix_str(f"best {shown(search.best.score)}")
    assert search is not None  # budget >= 2 makes one generation at least
    return search


def shown(score: float | None) -> str:
    """A score as the progress bar and the command show it."""
    return "fell" if score is None else f"{score:.4g}"
