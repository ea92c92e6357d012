"""The command line: outputs appear whole, and bad input is one line, exit 2, no output."""

import json
import subprocess
import sys

import pytest

from springworm_sim.cli import build_parser, main, parameter_table
from springworm_sim.params import describe, load_params
from tests.cli.commands import COMMANDS


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "springworm_sim.cli", *args],
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["model", "--set", "backbone.segments=1"], "backbone.segments: must be in [2, 60]"),
        (["model", "--set", "backbone.bogus=1"], "unknown parameter backbone.bogus"),
        (["model", "--segments", "x"], "argument --segments: invalid int value"),
        (["model", "--params", "missing.toml"], "missing.toml: parameter file not found"),
        (["validate", "--set", "claws.magnet_force=-3"], "claws.magnet_force: must be in"),
        (["model", "--segments", "4", "NO_OUT"], "the following arguments are required: --out"),
        (["fly", "--out", "x"], "invalid choice: 'fly'"),
        (["render", "--out", "picture.jpg"], "expected a .png file"),
        (["rollout", "--metrics", "m.json", "--phases", "p.txt", "NO_OUT"], "expected a .csv"),
        (["model", "--payload", "-1"], "payload: must be a mass in [0, 20] kg"),
        (
            ["rollout", "--metrics", "m.json", "--commands", "c.txt", "--gait", "turn", "NO_OUT"],
            "argument --gait: not allowed with argument --commands",
        ),
        (
            ["params", "--set", "claws.pads_per_magnet=4", "NO_OUT"],
            "claws.pads_per_magnet: must be in [1, 3], got 4",
        ),
        (["model", "--payload", "1e9"], "payload: must be a mass in [0, 20] kg"),
        (
            ["rollout", "--metrics", "m.json", "--seed", "-1", "NO_OUT"],
            "--seed -1: must be an integer >= 0",
        ),
        (
            ["rollout", "--metrics", "m.json", "--duration", "inf", "NO_OUT"],
            "--duration inf: must be in [0.01, 100000] s",
        ),
        (["rollout", "--metrics", "", "NO_OUT"], "--metrics : expected a .json file"),
        (
            ["rollout", "--metrics", "/proc/m.json", "NO_OUT"],
            "--metrics /proc/m.json: cannot be written",
        ),
        (
            ["rollout", "--metrics", "m.json", "--video", "/proc/v.mp4", "NO_OUT"],
            "--video /proc/v.mp4: cannot be written",
        ),
        (
            ["rollout", "--metrics", "m.json", "--commands", "", "NO_OUT"],
            "--commands: needs a file name, or - for stdin",
        ),
        (
            ["rollout", "--metrics", "m.json", "--scene", "ditch:width=1e300", "NO_OUT"],
            "width must be > 0 and <= 100, got 1e300",
        ),
        (
            ["render", "--out", "x.png", "--width", "0", "NO_OUT"],
            "--width 0: must be in [16, 1280] pixels",
        ),
        (["render", "--out", "x.png", "--settle", "inf", "NO_OUT"], "--settle inf: must be in"),
        (["bench", "--json", "b.json", "--only", ",", "NO_OUT"], "names no scenario"),
        (
            ["rollout", "--metrics", "m.json", "--fault", "no-such-fault", "NO_OUT"],
            "--fault no-such-fault: unknown fault 'no-such-fault'; allowed: dead-magnet,",
        ),
        (
            ["rollout", "--metrics", "m.json", "--fault", "dead-magnet:index=5", "NO_OUT"],
            "--fault dead-magnet:index=5: index must be in [0, 4], got 5",
        ),
        (
            ["mission", "--metrics", "m.json", "--fault", "slack-cable:cable=x", "NO_OUT"],
            "--fault slack-cable:cable=x: cable must be a number, got 'x'",
        ),
        (
            ["bench", "--json", "b.json", "--faults", "--only", "flat_forward", "NO_OUT"],
            "--faults: runs the robustness table; --perf, --only and --seeds do not apply",
        ),
        (
            ["params", "--markdown", "--set", "backbone.segments=5", "NO_OUT"],
            "--markdown: the table of the defaults",
        ),
        (
            ["model", "--out", "/proc/springworm", "NO_OUT"],
            "--out /proc/springworm: cannot be written",
        ),
    ],
)
def test_bad_input_is_one_line_and_exit_2(tmp_path, args, fragment):
    out = tmp_path / "out"
    if "NO_OUT" in args:
        args = [a for a in args if a != "NO_OUT"]
    elif "--out" not in args:
        args = [*args, "--out", str(out)]
    result = run(*args)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], result.stderr
    assert "Traceback" not in result.stderr
    assert not out.exists()
    assert not any(tmp_path.iterdir())  # no half-finished output, no scratch folder


def test_a_command_stream_that_is_not_text_is_refused(tmp_path):
    stream = tmp_path / "c.txt"
    stream.write_bytes(b"forward 1\n\xff\xfe\n")
    result = run("rollout", "--commands", str(stream), "--metrics", str(tmp_path / "m.json"))
    assert result.returncode == 2
    assert (
        result.stderr.strip() == f"springworm: error: --commands {stream}: not a text file (UTF-8)"
    )
    assert sorted(tmp_path.iterdir()) == [stream]


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--scene", "flat"], "the mission runs on the rpv scene"),
        (["--camera", "side"], "expected overview or head"),
        (["--scope", "sortie", "--route", "missing.txt"], "--route missing.txt: file not found"),
        (["--route", "r.txt"], "--route: gives one sortie's route; use it with --scope sortie"),
        (["--scope", "all"], "--scope all"),
        (["--scene", "rpv:entry=0"], "--scope full enters by port 1 or 2 first"),
        (["--workers", "0"], "--workers 0: must be >= 1"),
        (["--speed", "0"], "--speed 0: must be in [0.1, 1000]"),
        (["--video", "m.avi"], "expected an .mp4 or .gif file"),
        (["--phases", "p.json"], "--phases p.json: expected a .csv file"),
    ],
)
def test_bad_mission_input_is_one_line_and_exit_2(tmp_path, args, fragment):
    import subprocess
    import sys

    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "springworm_sim.cli",
            "mission",
            "--metrics",
            str(tmp_path / "m.json"),
            *args,
        ],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], result.stderr
    assert not any(tmp_path.iterdir())


def test_diverging_physics_is_one_line_and_no_output(tmp_path):
    out = tmp_path / "m.json"
    result = run(
        "rollout",
        "--duration",
        "1",
        "--metrics",
        str(out),
        "--quiet",
        "--set",
        "sim.integrator=Euler",
        "--set",
        "sim.timestep=0.004",
    )
    assert result.returncode == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "the simulation diverged" in lines[0], result.stderr
    assert not out.exists() and not any(tmp_path.iterdir())


def test_rollout_writes_metrics_phases_and_video(tmp_path):
    """A short crawl: the issue's metrics keys, one CSV row per logged phase, and a 640x480
    video at the rollout's pace (25 frames per simulated second, settle included, from the
    first state to the last)."""
    import csv

    import imageio.v3 as iio

    out = tmp_path / "out"
    assert (
        main(
            [
                "rollout",
                "--duration",
                "1.5",
                "--quiet",
                "--metrics",
                str(out / "m.json"),
                "--phases",
                str(out / "p.csv"),
                "--video",
                str(out / "v.gif"),
            ]
        )
        == 0
    )
    m = json.loads((out / "m.json").read_text())
    for key in (
        "scene",
        "gait",
        "sim_time_s",
        "wall_time_s",
        "real_time_factor",
        "distance_mm",
        "mean_speed_mm_s",
        "stride_mm",
        "cycles",
        "heading_change_deg",
        "fell",
        "crossed",
        "max_slip_mm",
        "payload_kg",
        "mujoco_version",
        "params",
    ):
        assert key in m, key
    assert m["sim_time_s"] == pytest.approx(2.0, abs=0.01) and m["fell"] is False
    rows = list(csv.DictReader((out / "p.csv").open()))
    # Forward: both claws are pressed on, then the head holds while the tail comes up.
    assert [r["anchor"] for r in rows[:2]] == ["both", "head"]
    assert float(rows[1]["tail_advance_mm"]) > 5 and int(rows[1]["head_seated_start"]) >= 3
    assert float(rows[1]["slip_mm"]) < 1.0
    frames = iio.imread(out / "v.gif")
    assert frames.shape[1:3] == (480, 640) and len(frames) == 2.0 * 25 + 1
    assert sorted(p.name for p in out.iterdir()) == ["m.json", "p.csv", "v.gif"]


def test_render_writes_a_picture_of_the_settled_worm(tmp_path):
    import imageio.v3 as iio

    out = tmp_path / "worm.png"
    assert main(["render", "--out", str(out), "--width", "64", "--height", "48"]) == 0
    assert iio.imread(out).shape == (48, 64, 3)
    assert list(tmp_path.iterdir()) == [out]


def test_bad_toml_file_is_named(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[backbone]\nsegments = 'many'\n")
    assert main(["model", "--params", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert not (tmp_path / "o").exists()


def test_model_writes_robot_scenes_and_params(tmp_path):
    out = tmp_path / "models"
    assert main(["model", "--out", str(out), "--segments", "6"]) == 0
    assert {p.name for p in out.iterdir()} >= {"springworm.xml", "scene_flat.xml", "params.toml"}
    assert load_params(out / "params.toml").backbone.segments == 6
    assert "seg6" in (out / "springworm.xml").read_text()
    assert "seg7" not in (out / "springworm.xml").read_text()


def test_validate_writes_the_report(tmp_path):
    out = tmp_path / "v"
    result = run("validate", "--out", str(out), "--quiet")
    assert result.returncode == 0, result.stderr
    names = {p.name for p in out.iterdir()}
    assert names >= {
        "validation.json",
        "validation_curves.csv",
        "validation_report.md",
        "bending_angle.png",
        "top_position.png",
        "driving_force.png",
        "params.toml",
    }
    summary = json.loads((out / "validation.json").read_text())
    assert set(summary) == {"yaw", "pitch", "axial", "precompression_mm"}
    assert "checks:" in result.stdout and "report:" in result.stdout


def test_payload_adds_its_mass(tmp_path):
    import mujoco

    out = tmp_path / "m"
    assert main(["model", "--out", str(out), "--payload", "0.5"]) == 0
    model = mujoco.MjModel.from_xml_path(str(out / "scene_flat.xml"))
    assert model.body("payload").mass[0] == 0.5
    assert model.body_subtreemass[model.body("tail").id] == pytest.approx(1.17)


def test_params_round_trip_and_table(tmp_path):
    path = tmp_path / "new" / "p.toml"  # a missing folder is made, as every command does
    assert main(["params", "--out", str(path), "--set", "contact.friction=0.8"]) == 0
    assert load_params(path).contact.friction == 0.8
    table = parameter_table()
    assert all(f"`{name}`" in table for name, *_ in describe())


def test_version_names_the_package_and_mujoco():
    import mujoco

    from springworm_sim import __version__

    result = run("--version")
    assert result.returncode == 0
    assert result.stdout.strip() == f"springworm-sim {__version__} (MuJoCo {mujoco.__version__})"


def test_each_subcommand_has_its_parser_in_order():
    """The subcommands, one module each, are listed as ``springworm --help`` lists them, each
    parser named ``springworm NAME`` (as its usage line and its errors show)."""
    import argparse

    (sub,) = (a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    assert tuple(sub.choices) == COMMANDS
    assert all(p.prog == f"springworm {name}" for name, p in sub.choices.items())


def test_a_params_files_gait_table_is_rollouts_default_gait(tmp_path):
    """`springworm optimize` writes its best gait into the parameter file; `rollout --params`
    with no --gait runs it (and --gait still wins)."""
    params_file = tmp_path / "best.toml"
    params_file.write_text('[gait]\nname = "backward"\nstride = 0.02\n')
    out = tmp_path / "m.json"
    common = ["rollout", "--duration", "0.5", "--quiet", "--params", str(params_file)]
    assert main([*common, "--metrics", str(out)]) == 0
    assert json.loads(out.read_text())["gait"] == "backward:stride=0.02"
    assert main([*common, "--gait", "forward", "--metrics", str(out)]) == 0
    assert json.loads(out.read_text())["gait"] == "forward"
