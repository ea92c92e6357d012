"""Parameters in and out: nested dicts, TOML files, ``--set`` overrides, the table of every
default for the docs, and the ``NAME[:key=value,...]`` specs of scenes and gaits."""

from __future__ import annotations

import dataclasses
import tomllib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import tomli_w

from springworm_sim.params.core import GROUPS, Params
from springworm_sim.params.fields import ParamError


def to_dict(params: Params) -> dict[str, dict[str, Any]]:
    """Plain nested dict of every parameter (JSON and TOML friendly)."""
    return dataclasses.asdict(params)


def from_dict(data: dict[str, Any], base: Params | None = None, origin: str = "") -> Params:
    """Build parameters from a nested dict, keeping ``base`` values for keys not given."""
    base = base or Params()
    where = f"{origin}: " if origin else ""
    groups = {}
    for group, values in data.items():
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


def load_params(path: str | Path) -> Params:
    """Read a TOML parameter file; keys it leaves out keep their defaults."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ParamError(f"{path}: parameter file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ParamError(f"{path}: cannot read parameter file ({exc})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ParamError(f"{path}: not valid TOML ({exc})") from None
    return from_dict(data, origin=str(path))


def params_toml(params: Params) -> str:
    """Every parameter as TOML text, which ``load_params`` reads back identically."""
    return tomli_w.dumps(to_dict(params))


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
