"""Remote-control mode: the command stream's parser, and a short stream driving the worm."""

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
