"""Every parser of user input, under inputs drawn by hypothesis: a result or one clear error
(``ParamError``, one line), never a traceback. The parsers: the ``--scene`` and ``--gait``
specs, ``--fault``, ``--set``, a params TOML's tables, a sweep spec's table and the remote
command stream."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from springworm_sim.control.gaits import GAITS, build_gait
from springworm_sim.control.remote import COMMANDS, parse_commands
from springworm_sim.faults import FAULTS, parse_fault
from springworm_sim.params import GROUPS, ParamError, Params, from_dict, with_overrides
from springworm_sim.scenes import SCENES, scene_options
from springworm_sim.sweep.spec import parse_spec_table

PARAMS = Params()
FAST = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])

# Text users type: words, numbers of every kind (signs, exponents, inf, nan) and separators.
NUMBER = st.one_of(
    st.floats(-2.0, 2.0).map(lambda x: f"{x:.3g}"),  # plausible: most fields' ranges
    st.integers(0, 40).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**12), 10**12).map(str),
    st.sampled_from(["", "-", "1e309", "-0", "0x10", "1_000", "nan", "inf", "1/2", " 3 "]),
)
WORD = st.text(st.characters(codec="utf-8", exclude_categories=["Cs"]), max_size=12)
VALUE = st.one_of(NUMBER, WORD)


def _one_clear_line(call: Callable[[], Any]) -> None:
    """``call`` returns, or raises ``ParamError`` with a one-line message."""
    try:
        call()
    except ParamError as err:
        message = str(err)
        assert message and "\n" not in message, message


def _spec(names: list[str], keys: Callable[[str], list[str]]) -> st.SearchStrategy[str]:
    """``NAME[:key=value,...]`` near the valid ones: known names and keys mixed with any."""

    @st.composite
    def build(draw: st.DrawFn) -> str:
        name = draw(st.sampled_from(names) if draw(st.booleans()) else WORD)
        known = keys(name) if name in names else []
        key = st.sampled_from(known) if known and draw(st.booleans()) else WORD
        items = draw(st.lists(st.tuples(key, VALUE), max_size=3))
        options = ",".join(f"{k}={v}" for k, v in items)
        raw = draw(st.sampled_from(["", "", "", ",", ":", "=", ",=1"]) | WORD)  # a stray tail
        return f"{name}:{options}{raw}" if options or raw else name

    return build()


@FAST
@given(_spec(list(GAITS), lambda name: list(GAITS[name].options)))
def test_any_gait_spec_builds_or_is_refused_in_one_line(spec: str) -> None:
    _one_clear_line(lambda: build_gait(spec, PARAMS))


@FAST
@given(_spec(list(FAULTS), lambda name: list(FAULTS[name].options)))
def test_any_fault_spec_parses_or_is_refused_in_one_line(spec: str) -> None:
    _one_clear_line(lambda: parse_fault(spec))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_spec([n for n in SCENES if n != "rpv"], lambda name: list(scene_options(name))))
def test_any_scene_spec_builds_or_is_refused_in_one_line(spec: str) -> None:
    """Building a scene's MjSpec (not compiling it) for every spec; the reactor head, which
    takes seconds to build, has its own option tests."""
    from springworm_sim.scenes import build_scene

    _one_clear_line(lambda: build_scene(spec, PARAMS))


FIELDS = [f"{g}.{f}" for g, cls in GROUPS.items() for f in cls.__dataclass_fields__]


@FAST
@given(
    st.lists(
        st.one_of(
            st.tuples(st.sampled_from(FIELDS), VALUE).map(lambda kv: f"{kv[0]}={kv[1]}"),
            WORD,
        ),
        max_size=3,
    )
)
def test_any_set_override_applies_or_is_refused_in_one_line(overrides: list[str]) -> None:
    _one_clear_line(lambda: with_overrides(PARAMS, overrides))


TOML_VALUE = st.recursive(
    st.one_of(st.booleans(), st.integers(-(10**20), 10**20), st.floats(), WORD, st.datetimes()),
    lambda inner: st.one_of(st.lists(inner, max_size=3), st.dictionaries(WORD, inner, max_size=3)),
    max_leaves=6,
)


@st.composite
def _tables(draw: st.DrawFn) -> dict[str, Any]:
    """A params file's tables as ``tomllib`` reads them: known groups and fields mixed with
    unknown ones, any TOML values."""
    data: dict[str, Any] = {}
    for _ in range(draw(st.integers(0, 3))):
        group = draw(st.one_of(st.sampled_from(list(GROUPS)), WORD))
        if group in GROUPS and draw(st.booleans()):
            fields = list(GROUPS[group].__dataclass_fields__)
            data[group] = draw(st.dictionaries(st.sampled_from(fields), TOML_VALUE, max_size=3))
        else:
            data[group] = draw(TOML_VALUE)
    return data


@FAST
@given(_tables())
def test_any_params_table_loads_or_is_refused_in_one_line(data: dict[str, Any]) -> None:
    _one_clear_line(lambda: from_dict(data, origin="p.toml"))


SWEEP_KEYS = ["scenario", "duration", "seeds", "set", "grid", "sample", "seed", "n"]


@FAST
@given(
    st.dictionaries(
        st.one_of(st.sampled_from(SWEEP_KEYS), WORD),
        st.one_of(
            TOML_VALUE,
            st.sampled_from(["flat_forward", ["flat_forward"], [0, 1]]),
            st.dictionaries(
                st.sampled_from(["claws.magnet_force", "gait.stride", "n", "x.y"]),
                st.one_of(TOML_VALUE, st.lists(st.floats(), min_size=1, max_size=3)),
                max_size=2,
            ),
        ),
        max_size=5,
    )
)
def test_any_sweep_spec_table_parses_or_is_refused_in_one_line(data: dict[str, Any]) -> None:
    _one_clear_line(lambda: parse_spec_table(data))


LINE = st.one_of(
    st.tuples(st.sampled_from(list(COMMANDS)), st.lists(VALUE, max_size=3)).map(
        lambda c: " ".join([c[0], *c[1]])
    ),
    WORD,
)


@FAST
@given(st.lists(LINE, max_size=6))
def test_any_command_stream_parses_or_is_refused_in_one_line(lines: list[str]) -> None:
    _one_clear_line(lambda: parse_commands(lines, PARAMS))
