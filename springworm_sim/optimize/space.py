"""What the optimiser searches: the gait's numeric options and, on request, named parameters,
each within its bounds, mapped to the unit cube that CMA-ES samples.

The gait options are those ``control.gaits`` declares (``Gait.options``): the numbers that say how
the gait moves, within their bounds; options that set a goal (how far to turn, which way) or take
whole numbers stay as the scenario gives them. Parameters take their range from their field's
metadata (``lo``/``hi``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

from springworm_sim.control.gaits import GAITS
from springworm_sim.params import GROUPS, ParamError, Params, from_dict, parse_spec


@dataclass(frozen=True)
class Dim:
    """One searched quantity: a gait option or a parameter (``GROUP.FIELD``) in [lo, hi]."""

    name: str
    lo: float
    hi: float
    start: float
    is_option: bool

    def value(self, unit: float) -> float:
        """The quantity at ``unit`` in [0, 1]."""
        return self.lo + min(max(unit, 0.0), 1.0) * (self.hi - self.lo)


@dataclass(frozen=True)
class Space:
    """The gait (with the options the scenario fixes) and the quantities searched."""

    gait: str
    fixed: tuple[tuple[str, str], ...]
    dims: tuple[Dim, ...]

    def start(self) -> list[float]:
        """The start point in the unit cube: today's gait and parameters."""
        return [(d.start - d.lo) / (d.hi - d.lo) for d in self.dims]

    def values(self, x: Sequence[float]) -> dict[str, float]:
        """Each quantity's value at the unit-cube point ``x``."""
        return {d.name: d.value(float(u)) for d, u in zip(self.dims, x, strict=True)}

    def gait_spec(self, x: Sequence[float]) -> str:
        """The gait at ``x``, as ``NAME:key=value,...``."""
        searched = [
            (d.name, f"{d.value(float(u)):.6g}")
            for d, u in zip(self.dims, x, strict=True)
            if d.is_option
        ]
        options = ",".join(f"{k}={v}" for k, v in [*self.fixed, *searched])
        return f"{self.gait}:{options}" if options else self.gait

    def params(self, x: Sequence[float], base: Params) -> Params:
        """``base`` with the searched parameters at ``x``."""
        tables: dict[str, dict[str, float]] = {}
        for d, u in zip(self.dims, x, strict=True):
            if not d.is_option:
                group, _, name = d.name.partition(".")
                tables.setdefault(group, {})[name] = d.value(float(u))
        return from_dict(tables, base)


def search_space(gait: str, design: Sequence[str], base: Params) -> Space:
    """The space for a scenario's ``gait`` spec, plus the ``design`` parameters about ``base``."""
    name, options = parse_spec(gait, "gait")
    declared = GAITS[name].options if name in GAITS else {}
    dims = [
        Dim(k, o.lo, o.hi, float(options.get(k, o.default)), True)
        for k, o in declared.items()
        if not (o.choices or o.whole or o.goal)
    ]
    dims += [_design_dim(d, base) for d in design]
    if not dims:
        raise ParamError(f"gait {name!r} has no option to optimise; name parameters with --design")
    fixed = tuple((k, v) for k, v in options.items() if k not in {d.name for d in dims})
    return Space(name, fixed, tuple(dims))


def _design_dim(dotted: str, base: Params) -> Dim:
    """A parameter to search, within its field's range; one that has none is refused."""
    group, _, name = dotted.partition(".")
    fields = {f.name: f for f in dataclasses.fields(GROUPS[group])} if group in GROUPS else {}
    if name not in fields:
        raise ParamError(
            f"--design {dotted}: unknown parameter (GROUP.FIELD; 'springworm params' lists them)"
        )
    f = fields[name]
    lo, hi = f.metadata.get("lo"), f.metadata.get("hi")
    if f.type not in ("float", float) or lo is None or hi is None:
        raise ParamError(f"--design {dotted}: not a number with a range (lo and hi) to search in")
    return Dim(dotted, float(lo), float(hi), float(getattr(getattr(base, group), name)), False)
