"""Sweeps on Dask: a local cluster gives the jobs' results one by one, a cluster started here
(``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1) the same, a killed sweep
resumes recomputing nothing, and a diverging job is stored with its reason."""

import csv
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from springworm_sim.cli import main
from springworm_sim.params import Params, params_toml
from springworm_sim.sweep.run import Task, run_sweep, run_task
from springworm_sim.sweep.spec import load_spec, parse_spec_table

SPEC = """scenario = "flat_forward"
duration = 0.6
seeds = [0, 1]
[grid]
"claws.magnet_force" = [10.0, 12.8]
"""
KEY = ("seed", "claws.magnet_force")


def rows(folder: Path) -> list[dict[str, str]]:
    with (folder / "results.csv").open() as f:
        return list(csv.DictReader(f))


def by_job(folder: Path) -> dict[tuple[str, str], str]:
    return {tuple(r[k] for k in KEY): r["distance_mm"] for r in rows(folder)}


def sweep(*args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "springworm_sim.cli", "sweep", *args, "--quiet"],
        capture_output=True,
        text=True,
        timeout=timeout,
    )


@pytest.fixture()
def spec_file(tmp_path: Path) -> Path:
    path = tmp_path / "s.toml"
    path.write_text(SPEC)
    return path


def test_a_sweep_on_a_local_cluster_gives_its_jobs_results_one_by_one(tmp_path, params):
    import tomllib

    spec = parse_spec_table(tomllib.loads(SPEC))
    summary = run_sweep(spec, tmp_path, params, workers=2, progress=False)
    stored = rows(tmp_path)
    assert [r["job"] for r in stored] == [j.id for j in spec.jobs()]  # in the sweep's order
    for job, row in zip(spec.jobs(), stored, strict=True):
        alone = run_task(Task(job, params))
        assert row["distance_mm"] == str(alone["distance_mm"])
        assert row["max_slip_mm"] == str(alone["max_slip_mm"])
        assert row["claws.magnet_force"] == str(job.values[0][1]) and row["error"] == ""
    assert len({r["distance_mm"] for r in stored}) == 4  # the seeds and the force both tell
    assert summary["done"] == summary["jobs"] == 4 and summary["failed"] == 0
    assert [p["runs"] for p in summary["points"]] == [2, 2]
    assert (tmp_path / "summary.json").exists() and (tmp_path / "sweep.png").stat().st_size > 0


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _wait_for_workers(address: str, n: int) -> None:
    from distributed import Client

    with Client(address, timeout="30s") as client:
        client.wait_for_workers(n, timeout=60)


def test_the_same_sweep_on_a_dask_cluster_started_here_gives_the_same_results(
    tmp_path, spec_file, params
):
    dask = Path(sys.executable).with_name("dask")
    address = f"tcp://127.0.0.1:{_free_port()}"
    port = address.rpartition(":")[2]
    scheduler = subprocess.Popen(
        [dask, "scheduler", "--host", "127.0.0.1", "--port", port, "--no-dashboard"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    worker = None
    try:
        time.sleep(2)
        worker = subprocess.Popen(
            [dask, "worker", address, "--nworkers", "2", "--nthreads", "1", "--no-dashboard"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        _wait_for_workers(address, 2)
        remote = sweep(str(spec_file), "--out", str(tmp_path / "b"), "--scheduler", address)
        assert remote.returncode == 0, remote.stderr
    finally:
        for process in (worker, scheduler):
            if process:
                process.terminate()
                process.wait(30)
    spec = load_spec(spec_file, params)
    alone = {
        (str(j.seed), str(j.values[0][1])): str(run_task(Task(j, params))["distance_mm"])
        for j in spec.jobs()
    }
    assert len(alone) == 4 and by_job(tmp_path / "b") == alone


def test_a_killed_sweep_resumes_where_it_stopped_and_recomputes_nothing(tmp_path, spec_file):
    out = tmp_path / "a"
    cmd = [sys.executable, "-m", "springworm_sim.cli", "sweep", str(spec_file), "--out", str(out)]
    child = subprocess.Popen(
        [*cmd, "--workers", "1", "--quiet"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and not (
        (out / "results.csv").exists() and len(rows(out)) >= 1
    ):
        time.sleep(0.2)
    os.killpg(child.pid, signal.SIGKILL)  # the command and its cluster, mid-sweep
    child.wait()
    kept = rows(out)
    assert 1 <= len(kept) < 4, "the sweep should have been killed part way"
    assert not (out / "summary.json").exists()
    resumed = sweep(str(spec_file), "--out", str(out), "--resume")
    assert resumed.returncode == 0, resumed.stderr
    after = rows(out)
    assert len(after) == 4
    assert all(row in after for row in kept)  # each stored row exactly as it was, wall time too
    again = sweep(str(spec_file), "--out", str(out), "--resume")
    assert again.returncode == 0 and "4 of 4 jobs stored" in again.stdout
    assert rows(out) == after


def test_a_job_that_diverges_is_stored_with_its_reason_and_the_sweep_goes_on(tmp_path, params):
    spec = parse_spec_table(
        {
            "scenario": "flat_forward",
            "duration": 0.6,
            "set": ["sim.integrator=Euler"],
            "grid": {"sim.timestep": [0.001, 0.004]},
        }
    )
    summary = run_sweep(spec, tmp_path, params, workers=1, progress=False)
    ok, diverged = rows(tmp_path)
    assert ok["error"] == "" and float(ok["distance_mm"]) > 0
    assert "diverged" in diverged["error"] and diverged["passed"] == "False"
    assert summary["failed"] == 1 and summary["done"] == 2


def test_a_sample_is_drawn_under_the_spec_seed_in_range_and_whole_where_the_field_is():
    table = {
        "scenario": "flat_forward",
        "seed": 7,
        "sample": {"n": 20, "claws.magnet_force": [10.0, 14.0], "backbone.segments": [8, 12]},
    }
    spec = parse_spec_table(table)
    points = spec.points()
    assert points == parse_spec_table(table).points()  # the same draw every time
    assert points != parse_spec_table({**table, "seed": 8}).points()
    forces = [dict(p)["claws.magnet_force"] for p in points]
    segments = [dict(p)["backbone.segments"] for p in points]
    assert all(10.0 <= f <= 14.0 for f in forces) and len(set(forces)) == 20
    assert all(isinstance(s, int) and 8 <= s <= 12 for s in segments) and len(set(segments)) > 2


def test_gait_options_are_swept_into_the_scenario_gait(params):
    spec = parse_spec_table(
        {"scenario": "flat_forward", "grid": {"gait.stride": [0.02, 0.03], "sim.timestep": [0.001]}}
    )
    scenario, swept = spec.jobs()[1].resolved(params)
    assert scenario.gait == "forward:stride=0.03" and swept == params


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ('scenario = "nope"\n[grid]\n"claws.magnet_force" = [1]', "scenario 'nope': unknown"),
        ('scenario = "flat_forward"', "needs one [grid] or one [sample] table"),
        (
            'scenario = "flat_forward"\n[grid]\n"claws.magnet_forc" = [10.0]',
            "unknown parameter claws.magnet_forc",
        ),
        (
            'scenario = "flat_forward"\n[grid]\n"claws.magnet_force" = [-3.0]',
            "claws.magnet_force: must be in",
        ),
        (
            'scenario = "flat_forward"\n[grid]\n"gait.angle_deg" = [10.0]',
            "flat_forward runs forward, whose options are:",
        ),
        ('scenario = "flat_forward"\n[grid]\n"gait.stride" = [0.5]', "stride must be in"),
        (
            'scenario = "flat_forward"\n[sample]\nn = 0\n"claws.magnet_force" = [1, 2]',
            "n 0: must be a whole number >= 1",
        ),
        ('scenario = "flat_forward"\nseeds = [-1]\n[grid]\n"sim.timestep" = [0.001]', "seeds -1"),
        ("scenario = [", "not valid TOML"),
    ],
)
def test_a_bad_spec_is_one_line_exit_2_and_no_output(tmp_path, capsys, text, fragment):
    spec = tmp_path / "bad.toml"
    spec.write_text(text)
    assert main(["sweep", str(spec), "--out", str(tmp_path / "out"), "--quiet"]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], lines
    assert not (tmp_path / "out").exists()


def test_a_folder_that_holds_a_sweep_is_not_overwritten_and_a_bad_scheduler_is_refused(
    tmp_path, capsys, spec_file
):
    out = tmp_path / "a"
    out.mkdir()
    (out / "results.csv").write_text("job\n")
    assert main(["sweep", str(spec_file), "--out", str(out)]) == 2
    assert "add --resume" in capsys.readouterr().err
    (out / "spec.toml").write_text(spec_file.read_text())
    (out / "params.toml").write_text(params_toml(Params()))
    other = [
        "sweep",
        str(spec_file),
        "--out",
        str(out),
        "--resume",
        "--set",
        "claws.magnet_force=11",
    ]
    assert main(other) == 2
    assert "holds a sweep of another base parameters" in capsys.readouterr().err
    bad = ["sweep", str(spec_file), "--out", str(tmp_path / "c"), "--scheduler", "127.0.0.1"]
    assert main(bad) == 2
    assert "expected PROTOCOL://HOST:PORT" in capsys.readouterr().err
