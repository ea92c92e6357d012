"""Parameters in and out: nested dicts, TOML files, ``--set`` overrides, the table of every
default for the docs, and the ``NAME[:key=value,...]`` specs of scenes and gaits.

A parameter file may also hold a ``[gait]`` table (the gait's ``name`` and its options, as
``springworm optimize`` writes it): it is not a parameter group, so ``load_params`` checks it and
leaves it to ``load_gait``, which reads it back as a gait spec.
"""

from __future__ import annotations

import dataclasses
import tomllib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import tomli_w

from springworm_sim.params.core import GROUPS, Params
from springworm_sim.params.fields import ParamError

GAIT_TABLE = "gait"
"""The table of a parameter file that names a gait and its options (not a parameter group)."""


def to_dict(params: Params) -> dict[str, dict[str, Any]]:
    """Plain nested dict of every parameter (JSON and TOML friendly)."""
    return dataclasses.asdict(params)


def from_dict(data: dict[str, Any], base: Params | None = None, origin: str = "") -> Params:
    """Build parameters from a nested dict, keeping ``base`` values for keys not given."""
    base = base or Params()
    where = f"{origin}: " if origin else ""
    groups = {}
    for group, values in data.items():
        if group == GAIT_TABLE:
            continue  # read by ``load_gait``
        if group not in GROUPS:
            raise ParamError(
                f"{where}unknown parameter group {group!r}; allowed: {', '.join(GROUPS)}"
            )
        if not isinstance(values, dict):
            raise ParamError(f"{where}{group}: expected a table of values")
        allowed = {f.name for f in dataclasses.fields(GROUPS[group])}
        for key in values:
            if key not in allowed:
                raise ParamError(
                    f"{where}unknown parameter {group}.{key}; allowed: {', '.join(sorted(allowed))}"
                )
        try:
            groups[group] = dataclasses.replace(getattr(base, group), **values)
        except ParamError as exc:  # a value's own check: say which file it came from
            raise ParamError(f"{where}{exc}") from None
    return dataclasses.replace(base, **groups)


def _read_toml(path: Path) -> dict[str, Any]:
    """A parameter file's TOML as a dict, or one clear error."""
    try:
        return tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ParamError(f"{path}: parameter file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ParamError(f"{path}: cannot read parameter file ({exc})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ParamError(f"{path}: not valid TOML ({exc})") from None


def load_params(path: str | Path) -> Params:
    """Read a TOML parameter file; keys it leaves out keep their defaults (its ``[gait]``
    table, where it has one, is checked here and read by ``load_gait``)."""
    path = Path(path)
    data = _read_toml(path)
    if GAIT_TABLE in data:
        gait_spec(data[GAIT_TABLE], str(path))
    return from_dict(data, origin=str(path))


def load_gait(path: str | Path) -> str | None:
    """The gait a parameter file names in its ``[gait]`` table, as ``NAME:key=value,...``
    (``None`` when it has no such table)."""
    path = Path(path)
    table = _read_toml(path).get(GAIT_TABLE)
    return None if table is None else gait_spec(table, str(path))


def gait_spec(table: Any, origin: str = "") -> str:
    """A ``[gait]`` table (``name`` and options) as the spec ``NAME[:key=value,...]``."""
    where = f"{origin}: " if origin else ""
    if not isinstance(table, dict) or not isinstance(table.get("name"), str):
        raise ParamError(
            f"{where}[{GAIT_TABLE}]: expected a table with a name, e.g. name = 'forward'"
        )
    options = []
    for key, value in table.items():
        if key == "name":
            continue
        if isinstance(value, bool) or not isinstance(value, (str, int, float)):
            raise ParamError(f"{where}[{GAIT_TABLE}] {key}: expected a number or a word")
        options.append(f"{key}={value}")
    return ":".join([table["name"], ",".join(options)]) if options else table["name"]


def gait_table(spec: str) -> dict[str, str | float]:
    """A gait spec as a ``[gait]`` table: its name, and its options (numbers as numbers)."""
    name, options = parse_spec(spec, "gait")
    table: dict[str, str | float] = {"name": name}
    for key, text in options.items():
        try:
            table[key] = float(text)
        except ValueError:
            table[key] = text
    return table


def params_toml(params: Params, gait: str | None = None) -> str:
    """Every parameter as TOML text, which ``load_params`` reads back identically (with a
    ``[gait]`` table for ``gait``, a spec, which ``load_gait`` reads back)."""
    data: dict[str, Any] = dict(to_dict(params))
    if gait is not None:
        data[GAIT_TABLE] = gait_table(gait)
    return tomli_w.dumps(data)


def save_params(params: Params, path: str | Path) -> None:
    """Write ``params_toml`` to a file (its folder made if missing)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(params_toml(params))


def _parse_value(text: str, kind: Any) -> Any:
    """Parse an override's text as the field's type (bad text is left for validation)."""
    if kind in ("int", int):
        try:
            return int(text)
        except ValueError:
            return text
    if kind in ("float", float):
        try:
            return float(text)
        except ValueError:
            return text
    return text


def with_overrides(params: Params, overrides: list[str]) -> Params:
    """Apply ``group.field=value`` overrides, one value at a time."""
    for item in overrides:
        key, sep, text = item.partition("=")
        group, dot, name = key.strip().partition(".")
        if not sep or not dot:
            raise ParamError(
                f"--set {item!r}: expected GROUP.FIELD=VALUE, e.g. backbone.segments=8"
            )
        if group not in GROUPS:
            raise ParamError(
                f"--set {item!r}: unknown parameter group {group!r}; allowed: {', '.join(GROUPS)}"
            )
        kinds = {f.name: f.type for f in dataclasses.fields(GROUPS[group])}
        if name not in kinds:
            raise ParamError(
                f"--set {item!r}: unknown parameter {group}.{name}; "
                f"allowed: {', '.join(sorted(kinds))}"
            )
        params = from_dict({group: {name: _parse_value(text.strip(), kinds[name])}}, params)
    return params


def describe() -> Iterator[tuple[str, Any, str, str, str]]:
    """Every default parameter as (dotted name, value, unit, source, why), for the docs."""
    defaults = Params()
    for group in GROUPS:
        obj = getattr(defaults, group)
        for f in dataclasses.fields(obj):
            m = f.metadata
            yield f"{group}.{f.name}", getattr(obj, f.name), m["unit"], m["source"], m["why"]


def parse_spec(spec: str, what: str) -> tuple[str, dict[str, str]]:
    """``NAME[:key=value,...]`` as (name, options)."""
    name, _, rest = spec.partition(":")
    options: dict[str, str] = {}
    for item in filter(None, rest.split(",")):
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ParamError(f"--{what} {spec}: expected key=value, got {item!r}")
        options[key.strip()] = value.strip()
    return name.strip(), options
