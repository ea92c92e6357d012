"""Remote-control mode: the command stream's parser, and a short stream driving the worm."""

import math

import numpy as np
import pytest

from springworm_sim.control.remote import parse_commands
from springworm_sim.params import ParamError
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import build_scene
from springworm_sim.sim import metrics


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("forward 3\njump 2\n", r"line 2: unknown command 'jump'"),
        ("# comment\n\nforward x\n", r"line 3: forward: expected a whole number"),
        ("forward 0\n", r"line 1: forward: cycles must be in \[1, 1000\]"),
        ("turn\n", r"line 1: turn: expected 1 argument"),
        ("turn 900\n", r"line 1: turn: angle must be in \[-720, 720\]"),
        ("lateral up 2\n", r"line 1: lateral: expected left or right"),
        ("magnet belly off\n", r"line 1: magnet: expected head\|tail on\|off"),
        ("magnet head off\nforward 1\n", r"line 2: forward: switch both claws' magnets on"),
        ("wait -1\n", r"line 1: wait: expected seconds"),
        ("pitch nan\n", r"line 1: pitch: angle must be in"),
        ("\n# nothing\n", r"no commands"),
    ],
)
def test_bad_lines_are_refused_with_their_number(params, text, message):
    with pytest.raises(ParamError, match=message):
        parse_commands(text.splitlines(), params)


def test_good_stream_parses(params):
    program = parse_commands(
        [
            "forward 2  # go",
            "turn -20",
            "lateral left 1",
            "pitch 10",
            "pitch 0",
            "magnet tail off",
            "magnet tail on",
            "wait 0.5",
            "spin",
        ],
        params,
    )
    assert [s.name for s in program.steps] == [
        "forward",
        "turn",
        "turn",
        "forward",
        "turn",
        "pitch",
        "pitch",
        "magnet",
        "magnet",
        "wait",
        "spin",
    ]


def test_magnet_and_wait_hold_with_the_claws_whose_magnets_are_on(params):
    """A magnet switch or a wait keeps the backbone as it is; it anchors with the claws whose
    magnets are on (none once both are off), and a wait dwells for its seconds."""
    program = parse_commands(
        ["magnet tail off", "wait 2", "magnet head off", "magnet tail on", "magnet head on"],
        params,
    )
    phases = [step.phases[0] for step in program.steps]
    assert [p.anchor for p in phases] == ["head", "head", "none", "tail", "both"]
    assert [p.dwell for p in phases] == [0.0, 2.0, 0.0, 0.0, 0.0]
    assert all(p.keep_arc for p in phases)


def test_lateral_turns_a_quarter_crawls_and_turns_back(params):
    steps = parse_commands(["lateral right 2"], params).steps
    assert [s.config.turn_to for s in steps] == [-math.pi / 2, None, math.pi / 2]
    assert len(steps[1].phases) == 4 and steps[1].config.hold_heading  # two cycles


def test_stream_drives_the_worm(params):
    scene = build_scene("flat", params)
    program = parse_commands(["forward 1", "turn 20"], params)
    traj = rollout(scene, program, 12.0, progress=False)
    m = metrics.summarise(traj, scene.surface)
    assert program.finished
    # One 34 mm stride, less what the turn gives back: it turns with the spring contracted by
    # 35 mm, and ends 17 mm ahead.
    assert m["distance_mm"] > 12
    assert m["heading_change_deg"] == pytest.approx(20, abs=4)
    assert np.all(traj.magnets_on["head"][-10:]) and np.all(traj.magnets_on["tail"][-10:])
