"""The command line explains itself: each command described with an example, every option with
help and its default, the scenes and gaits listed, and one error format."""

import argparse
import re

import pytest

from springworm_sim.cli import build_parser, main
from tests.cli.commands import COMMANDS


def subparsers() -> dict[str, argparse.ArgumentParser]:
    (sub,) = (a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return dict(sub.choices)


def test_the_top_help_lists_each_command_with_a_one_line_description():
    text = build_parser().format_help()
    for name in COMMANDS:
        assert re.search(rf"^ {{4}}{name}\s+\S", text, re.M), name


@pytest.mark.parametrize("name", COMMANDS)
def test_each_command_has_a_description_an_example_and_help_for_every_option(name):
    parser = subparsers()[name]
    assert parser.description and "\n" not in parser.description
    assert f"springworm {name}" in parser.epilog.split("example", 1)[1]
    for action in parser._actions:
        assert action.help, f"{name} {action.option_strings}: no help"


def test_rollout_help_shows_the_defaults_but_not_for_flags_or_required_options():
    text = " ".join(subparsers()["rollout"].format_help().split())
    assert "[gait] table (springworm optimize writes one), else forward" in text
    assert "(default: 45.0)" in text
    assert "(default: flat)" in text and "(default: 0)" in text
    assert "(default: None)" not in text and "(default: False)" not in text
    assert "(default: [])" not in text


def test_render_help_names_each_scenes_own_view():
    text = " ".join(subparsers()["render"].format_help().split())
    assert "camera azimuth, degrees (default: 140; rpv: 0)" in text


def test_scenes_lists_every_scene_with_its_options_and_defaults(capsys):
    from springworm_sim.scenes import SCENES, scene_options

    assert main(["scenes"]) == 0
    listing = capsys.readouterr().out
    for name in SCENES:
        assert re.search(rf"^{name}\s", listing, re.M), name
        for key, default in scene_options(name).items():
            assert f"{key}={default:g}" in listing, (name, key)


def test_gaits_lists_every_gait_its_options_and_the_remote_commands(capsys):
    from springworm_sim.control.gaits import GAITS
    from springworm_sim.control.remote import COMMANDS as REMOTE

    assert main(["gaits"]) == 0
    gaits, remote = capsys.readouterr().out.split("remote control", 1)
    lines = {line.split()[0]: line for line in gaits.splitlines() if line.strip()}
    for name, gait in GAITS.items():
        assert all(
            f"{key}={option.describe()}" in lines[name] for key, option in gait.options.items()
        ), name
    assert (
        "stride=0.034 [0.002, 0.05]" in lines["forward"] and "min_seated=4 [1, 5]" in lines["turn"]
    )
    assert (
        "angle_deg=90 [-720, 720]" in lines["turn"]
        and "lift_deg=15 [0, 60]" in lines["cross-ditch"]
    )
    assert all(re.search(rf"(^|\s{{2,}}){word}\b", remote, re.M) for word in REMOTE)


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["rollout", "--metrics", "m.json", "--bogus"], "unrecognized arguments: --bogus"),
        (["rollout"], "the following arguments are required: --metrics"),
        (["render", "--out", "x.png", "--width", "wide"], "argument --width: invalid int"),
        (["bench", "--perf", "--quick"], "required: --json"),
        ([], "the following arguments are required: COMMAND"),
        (["fly"], "invalid choice: 'fly'"),
    ],
)
def test_argparse_errors_have_the_one_error_format_and_exit_2(capsys, args, fragment):
    with pytest.raises(SystemExit) as exit_:
        main(args)
    assert exit_.value.code == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith("springworm: error: ") and fragment in line, line


def test_a_parameter_error_has_the_same_format(capsys):
    assert main(["params", "--set", "backbone.segments=1"]) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith("springworm: error: backbone.segments: must be in")
