"""A parameter file's ``[gait]`` table: kept by ``load_params``, read by ``load_gait``."""

from __future__ import annotations

from pathlib import Path

import pytest

from springworm_sim.params import ParamError, Params
from springworm_sim.params.io import load_gait, load_params, params_toml


def test_a_gait_table_loads_with_the_parameters_and_reads_back_as_its_spec(
    tmp_path: Path,
) -> None:
    path = tmp_path / "best.toml"
    path.write_text(params_toml(Params(), "lateral:direction=left,stride=0.041"))
    assert load_params(path) == Params()
    assert load_gait(path) == "lateral:direction=left,stride=0.041"


def test_a_file_without_a_gait_table_names_no_gait(tmp_path: Path) -> None:
    path = tmp_path / "params.toml"
    path.write_text(params_toml(Params()))
    assert load_gait(path) is None


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[gait]\nstride = 0.03\n", r"\[gait\]: expected a table with a name"),
        ("[gait]\nname = 'forward'\nstride = [1, 2]\n", "stride: expected a number or a word"),
        ("[walk]\nname = 'forward'\n", "unknown parameter group 'walk'"),
    ],
)
def test_a_bad_gait_table_or_an_unknown_group_is_refused(
    tmp_path: Path, text: str, message: str
) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ParamError, match=message):
        load_params(path)
