"""``springworm optimize``: a short search writes a loadable best.toml; bad input is one line."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from springworm_sim.benchmarks.registry import REGISTRY
from springworm_sim.cli.common import Parser
from springworm_sim.cli.optimize import add_optimize_command
from springworm_sim.control.gaits import build_gait
from springworm_sim.optimize.search import scenario_goal
from springworm_sim.optimize.space import search_space
from springworm_sim.params import ParamError, Params
from springworm_sim.params.io import load_gait, load_params


def _args(*argv: str) -> argparse.Namespace:
    """The ``optimize`` options as the command line parses them."""
    parser = Parser(prog="springworm")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    add_optimize_command(sub)
    return parser.parse_args(["optimize", *argv])


def test_a_short_search_writes_a_best_toml_that_loads_and_whose_gait_builds(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    best = tmp_path / "best.toml"
    args = _args(
        *("--scenario", "flat_forward", "--budget", "4", "--duration", "1"),
        *("--seeds", "1", "--workers", "2", "--quiet", "--out", str(best)),
    )
    args.func(args)
    params = load_params(best)
    spec = load_gait(best)
    assert spec is not None and spec.startswith("forward:stride=")
    build_gait(spec, params)
    history = json.loads((tmp_path / "best.history.json").read_text())
    assert [len(g["candidates"]) for g in history["generations"]] == [4]
    assert history["best"]["gait"] == spec
    assert (tmp_path / "best.png").read_bytes()[:4] == b"\x89PNG"
    assert "flat_forward: mean_speed_mm_s" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (("--scenario", "nowhere"), "--scenario nowhere: unknown"),
        (("--scenario", "flat_forward", "--budget", "1"), "--budget 1: must be >= 2"),
        (
            ("--scenario", "flat_forward", "--design", "claws.nothing"),
            "--design claws.nothing: unknown parameter",
        ),
        (("--scenario", "validation"), "not a rollout"),
        (("--scenario", "wall_magnets_off"), "no option to optimise"),
    ],
)
def test_bad_input_is_one_line_before_any_work(
    tmp_path: Path, argv: tuple[str, ...], message: str
) -> None:
    args = _args(*argv, "--out", str(tmp_path / "best.toml"))
    with pytest.raises(ParamError, match=message) as err:
        args.func(args)
    assert "\n" not in str(err.value)
    assert not list(tmp_path.iterdir())


def test_design_parameters_are_searched_within_their_field_ranges() -> None:
    space = search_space("forward", ["claws.cantilever_width"], Params())
    width = space.dims[1]
    assert (width.lo, width.hi, width.start) == (0.001, 0.03, 0.0045)
    assert space.params([1.0, 0.0], Params()).claws.cantilever_width == 0.001
    assert space.gait_spec([1.0, 0.0]) == "forward:stride=0.05"


def test_options_that_set_the_goal_stay_as_the_scenario_gives_them() -> None:
    space = search_space("lateral:direction=left", [], Params())
    assert [d.name for d in space.dims] == ["stride"]
    assert space.gait_spec([0.0]) == "lateral:direction=left,stride=0.002"


def test_the_goal_follows_the_threshold_on_the_scenario_figure() -> None:
    assert scenario_goal(REGISTRY["wall_forward_0.5kg"]).sense == "max"
    assert scenario_goal(REGISTRY["wall_forward_3kg"]).sense == "min"
    turn = scenario_goal(REGISTRY["flat_turn_90"])
    assert (turn.sense, turn.target) == ("target", 90.0)
    assert scenario_goal(REGISTRY["step_20mm"]).sense == "max"  # crossed == true
    assert scenario_goal(REGISTRY["flat_forward"], "max").cost(9.0) < 0
