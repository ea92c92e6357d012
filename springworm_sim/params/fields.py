"""What a parameter is: a dataclass field with its unit, allowed range or choices, source and
reason, checked when its group is made; and the two errors the package raises on bad input and
on a diverged simulation."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import field
from typing import Any

GRAVITY = 9.81  # m/s^2, standard gravity used for every weight below


class ParamError(ValueError):
    """A parameter, override or parameter file is invalid; the message is one line: the
    user's text that it quotes has its line breaks and other control characters escaped
    (``\\n``), so that a spec pasted with a newline still gets one clear line."""

    def __init__(self, message: str) -> None:
        super().__init__(_one_line(message))


def _one_line(text: str) -> str:
    """``text`` with each unprintable character (a line break, a tab, NUL) as its escape."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


class SimulationError(RuntimeError):
    """The physics diverged (MuJoCo reset the state); the message is one line."""


def param(
    default: Any,
    unit: str,
    source: str,
    why: str,
    lo: float | None = None,
    hi: float | None = None,
    choices: tuple[str, ...] | None = None,
) -> Any:
    """A dataclass field with its unit, allowed range or choices, source and reason."""
    if source not in ("article", "derived", "assumed", "calibrated"):
        raise AssertionError(f"unknown source {source!r}")
    meta = {"unit": unit, "source": source, "why": why, "lo": lo, "hi": hi, "choices": choices}
    return field(default=default, metadata=meta)


def check_ranges(obj: Any, group: str, limits: dict[str, tuple[float, float]]) -> None:
    """Check fields of a settings dataclass against ``limits`` (name -> (lo, hi)), one clear
    error for the first out of range: for the groups whose ranges are not in field metadata."""
    for name, (lo, hi) in limits.items():
        value = getattr(obj, name)
        if not lo <= value <= hi:
            raise ParamError(f"{group}.{name}: must be in [{lo:g}, {hi:g}], got {value!r}")


def check_fields(obj: Any, group: str) -> None:
    """Check every field of a parameter group against its type and range metadata."""
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        name = f"{group}.{f.name}"
        meta = f.metadata
        if f.type in ("int", int):
            if isinstance(value, bool) or not isinstance(value, int):
                raise ParamError(f"{name}: expected an integer, got {value!r}")
        elif f.type in ("float", float):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ParamError(f"{name}: expected a number, got {value!r}")
            if not math.isfinite(value):
                raise ParamError(f"{name}: expected a finite number, got {value!r}")
            object.__setattr__(obj, f.name, float(value))
        elif f.type in ("str", str) and not isinstance(value, str):
            raise ParamError(f"{name}: expected a string, got {value!r}")
        choices = meta.get("choices")
        if choices is not None and value not in choices:
            raise ParamError(f"{name}: must be one of {', '.join(choices)}, got {value!r}")
        lo, hi = meta.get("lo"), meta.get("hi")
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            unit = "" if meta["unit"] == "1" else f" {meta['unit']}"  # "1": a pure number
            span = f"[{_bound(lo, '-inf')}, {_bound(hi, 'inf')}]"
            raise ParamError(f"{name}: must be in {span}{unit}, got {value!r}")


def _bound(x: float | None, unbounded: str) -> str:
    """A range's end as the error message writes it (``unbounded`` where there is none)."""
    return unbounded if x is None else f"{x:g}"
