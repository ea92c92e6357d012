"""A sweep's spec (a TOML file) and the jobs it expands to.

```toml
scenario = "flat_forward"   # a bench scenario (or a list of them): scene, gait, payload, checks
duration = 10.0             # optional, overrides the scenario's
seeds = [0, 1]              # optional, default [0]
set = ["sim.timestep=0.001"]  # optional, fixed overrides for every job
[grid]                      # every combination of these values
"claws.magnet_force" = [10.0, 12.8]
"gait.stride" = [0.02, 0.03]
```

or, instead of ``[grid]``, a ``[sample]`` table: ``n = 20`` points, each key drawn uniformly
from ``[low, high]`` under the spec's ``seed`` (whole numbers for whole-numbered fields). Keys
are parameter names (``GROUP.FIELD``, as ``--set`` takes them) or ``gait.NAME`` for an option of
the scenario's gait. Every job is checked before any runs: a bad spec is one line naming the key.
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from springworm_sim.benchmarks.registry import REGISTRY, Scenario
from springworm_sim.control.gaits import GAITS, build_gait
from springworm_sim.params import GROUPS, ParamError, Params, parse_spec, with_overrides

Value = float | int | str | bool
GAIT_KEY = "gait."
TOP_KEYS = ("scenario", "duration", "seeds", "seed", "set", "grid", "sample")
MAX_JOBS = 1_000_000  # a spec that expands past this is a typo, not a study


@dataclass(frozen=True)
class SweepJob:
    """One rollout of a sweep: a scenario under a seed with the swept values applied."""

    scenario: str
    seed: int
    values: tuple[tuple[str, Value], ...]
    duration: float | None = None
    fixed: tuple[str, ...] = ()  # GROUP.FIELD=VALUE for every job of the sweep

    @property
    def id(self) -> str:
        """A name for the job that is the same whenever its inputs are (for ``--resume``)."""
        text = json.dumps([self.scenario, self.seed, self.values, self.duration, self.fixed])
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def inputs(self) -> dict[str, Value]:
        """The job's row of inputs: its id, scenario, seed and each swept value by its key."""
        return {"job": self.id, "scenario": self.scenario, "seed": self.seed, **dict(self.values)}

    def resolved(self, base: Params) -> tuple[Scenario, Params]:
        """The scenario to run (its gait with the swept options, its duration) and the
        parameters (``base`` with the fixed and the swept values)."""
        scenario = REGISTRY[self.scenario]
        gait = {k[len(GAIT_KEY) :]: v for k, v in self.values if k.startswith(GAIT_KEY)}
        sets = [f"{k}={v}" for k, v in self.values if not k.startswith(GAIT_KEY)]
        params = with_overrides(base, [*self.fixed, *sets])
        scenario = dataclasses.replace(
            scenario,
            gait=_with_options(scenario.gait, gait),
            duration=self.duration if self.duration is not None else scenario.duration,
            quick_duration=None,
        )
        return scenario, params


@dataclass(frozen=True)
class SweepSpec:
    """What a sweep runs: scenarios x points (a grid or a sample) x seeds."""

    scenarios: tuple[str, ...]
    seeds: tuple[int, ...] = (0,)
    duration: float | None = None
    fixed: tuple[str, ...] = ()
    grid: tuple[tuple[str, tuple[Value, ...]], ...] = ()
    sample: tuple[tuple[str, tuple[float, float]], ...] = ()
    n: int = 0
    seed: int = 0

    @property
    def keys(self) -> tuple[str, ...]:
        """The swept keys, in the spec's order."""
        return tuple(k for k, _ in self.grid or self.sample)

    def points(self) -> list[tuple[tuple[str, Value], ...]]:
        """Every point of the grid, or the sample's ``n`` points drawn under ``seed``."""
        if self.grid:
            keys = [k for k, _ in self.grid]
            return [
                tuple(zip(keys, p, strict=True))
                for p in itertools.product(*dict(self.grid).values())
            ]
        rng = np.random.default_rng(self.seed)
        return [
            tuple((k, _draw(rng, k, lo, hi, self.scenarios[0])) for k, (lo, hi) in self.sample)
            for _ in range(self.n)
        ]

    def jobs(self) -> list[SweepJob]:
        """Every job: each scenario, at each point, under each seed."""
        return [
            SweepJob(s, seed, point, self.duration, self.fixed)
            for s in self.scenarios
            for point in self.points()
            for seed in self.seeds
        ]


def load_spec(path: str | Path, base: Params) -> SweepSpec:
    """The spec in a TOML file, every job of it checked against ``base`` (one clear line on
    the first bad key or value)."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except OSError as exc:
        raise ParamError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ParamError(f"{path}: not valid TOML ({exc})") from None
    try:
        spec = parse_spec_table(data)
        check_jobs(spec, base)
    except ParamError as exc:
        raise ParamError(f"{path}: {exc}") from None
    return spec


def parse_spec_table(data: Mapping[str, Any]) -> SweepSpec:
    """A spec from its TOML table, each field checked for what it may be."""
    unknown = sorted(set(data) - set(TOP_KEYS))
    if unknown:
        raise ParamError(f"unknown key {unknown[0]!r}; allowed: {', '.join(TOP_KEYS)}")
    if ("grid" in data) == ("sample" in data):
        raise ParamError("needs one [grid] or one [sample] table")
    scenarios = _scenarios(data.get("scenario"))
    seeds = _whole_list(data.get("seeds", [0]), "seeds")
    seed = _whole_list([data.get("seed", 0)], "seed")[0]
    duration = data.get("duration")
    if duration is not None and (not _number(duration) or not 0 < duration <= 1e5):
        raise ParamError(f"duration {duration!r}: must be a number of seconds in (0, 100000]")
    fixed = data.get("set", [])
    if not isinstance(fixed, list) or not all(isinstance(x, str) for x in fixed):
        raise ParamError('set: expected a list of "GROUP.FIELD=VALUE" strings')
    spec = SweepSpec(scenarios, tuple(seeds), duration, tuple(fixed), seed=seed)
    if "grid" in data:
        return dataclasses.replace(spec, grid=_grid(data["grid"]))
    n, sample = _sample(data["sample"])
    return dataclasses.replace(spec, sample=sample, n=n)


def check_jobs(spec: SweepSpec, base: Params) -> None:
    """Every job's keys and values as the scenario's gait and the parameters allow."""
    for key in spec.keys:
        _check_key(key, spec.scenarios)
    count = len(spec.scenarios) * len(spec.seeds) * (spec.n or _grid_size(spec.grid))
    if count > MAX_JOBS:
        raise ParamError(f"{count} jobs: at most {MAX_JOBS} in one sweep")
    gaits: set[str] = set()
    for job in {dataclasses.replace(j, seed=0) for j in spec.jobs()}:
        scenario, params = job.resolved(base)
        if scenario.gait not in gaits and scenario.kind == "rollout":
            build_gait(scenario.gait, params)
            gaits.add(scenario.gait)


def _scenarios(value: Any) -> tuple[str, ...]:
    """The ``scenario`` key: one name or a list of them, each a rollout bench scenario."""
    names = [value] if isinstance(value, str) else value
    if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
        raise ParamError("scenario: expected a bench scenario's name or a list of them")
    for name in names:
        if name not in REGISTRY:
            raise ParamError(f"scenario {name!r}: unknown; allowed: {', '.join(REGISTRY)}")
        if REGISTRY[name].kind == "validation":
            raise ParamError(f"scenario {name!r}: the bench test has nothing to sweep")
    return tuple(names)


def _number(x: Any) -> bool:
    """A TOML integer or float, not a boolean."""
    return isinstance(x, int | float) and not isinstance(x, bool)


def _whole_list(value: Any, key: str) -> list[int]:
    """A non-empty list of whole numbers >= 0."""
    if not isinstance(value, list) or not value:
        raise ParamError(f"{key}: expected a list of whole numbers, e.g. [0, 1]")
    for x in value:
        if not isinstance(x, int) or isinstance(x, bool) or x < 0:
            raise ParamError(f"{key} {x!r}: must be a whole number >= 0")
    return value


def _grid(table: Any) -> tuple[tuple[str, tuple[Value, ...]], ...]:
    """The ``[grid]`` table: each key's list of values."""
    if not isinstance(table, dict) or not table:
        raise ParamError("[grid]: expected keys with lists of values")
    for key, values in table.items():
        if not isinstance(values, list) or not values:
            raise ParamError(f'[grid] "{key}": expected a list of values')
        if not all(_number(v) or isinstance(v, str | bool) for v in values):
            raise ParamError(f'[grid] "{key}": values must be numbers or words')
    return tuple((k, tuple(v)) for k, v in table.items())


def _sample(table: Any) -> tuple[int, tuple[tuple[str, tuple[float, float]], ...]]:
    """The ``[sample]`` table: ``n`` and each key's ``[low, high]``."""
    if not isinstance(table, dict):
        raise ParamError("[sample]: expected n and keys with [low, high]")
    n = table.get("n")
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise ParamError(f"[sample] n {n!r}: must be a whole number >= 1")
    ranges = {k: v for k, v in table.items() if k != "n"}
    if not ranges:
        raise ParamError("[sample]: needs at least one key with [low, high]")
    for key, bounds in ranges.items():
        if not (isinstance(bounds, list) and len(bounds) == 2 and all(map(_number, bounds))):
            raise ParamError(f'[sample] "{key}": expected [low, high]')
        if bounds[0] > bounds[1]:
            raise ParamError(f'[sample] "{key}": low {bounds[0]} is above high {bounds[1]}')
    return n, tuple((k, (float(lo), float(hi))) for k, (lo, hi) in ranges.items())


def _grid_size(grid: tuple[tuple[str, tuple[Value, ...]], ...]) -> int:
    """How many points a grid has."""
    return int(np.prod([len(v) for _, v in grid])) if grid else 0


def _check_key(key: str, scenarios: tuple[str, ...]) -> None:
    """A swept key names a gait option of every scenario's gait, or a parameter."""
    if key.startswith(GAIT_KEY):
        option = key[len(GAIT_KEY) :]
        for name in scenarios:
            gait = parse_spec(REGISTRY[name].gait, "gait")[0]
            if REGISTRY[name].kind != "rollout" or option not in GAITS[gait].options:
                allowed = ", ".join(GAITS[gait].options) or "none"
                raise ParamError(f'"{key}": {name} runs {gait}, whose options are: {allowed}')
        return
    group, dot, field = key.partition(".")
    if not dot or group not in GROUPS:
        raise ParamError(
            f'"{key}": expected GROUP.FIELD or gait.OPTION; groups: {", ".join(GROUPS)}'
        )
    if field not in {f.name for f in dataclasses.fields(GROUPS[group])}:
        raise ParamError(f'"{key}": unknown parameter {group}.{field}')


def _whole(key: str, scenario: str) -> bool:
    """Whether a swept key takes whole numbers (an int field, or a whole gait option)."""
    if key.startswith(GAIT_KEY):
        gait = parse_spec(REGISTRY[scenario].gait, "gait")[0]
        return GAITS[gait].options[key[len(GAIT_KEY) :]].whole
    group, _, field = key.partition(".")
    kinds = {f.name: f.type for f in dataclasses.fields(GROUPS[group])}
    return kinds[field] in ("int", int)


def _draw(rng: np.random.Generator, key: str, lo: float, hi: float, scenario: str) -> Value:
    """One uniform draw from ``[lo, hi]`` (a whole number for a whole-numbered key)."""
    if _whole(key, scenario):
        return int(rng.integers(round(lo), round(hi) + 1))
    return float(rng.uniform(lo, hi))


def _with_options(spec: str, options: Mapping[str, Value]) -> str:
    """A gait spec with ``options`` set over its own."""
    if not options:
        return spec
    name, own = parse_spec(spec, "gait")
    merged = {**own, **{k: str(v) for k, v in options.items()}}
    return f"{name}:" + ",".join(f"{k}={v}" for k, v in merged.items())
