"""``springworm soak``: random valid inputs across the scenes end ok, refused, diverged (with
the reason) or crashed (a bug, with where); reruns match; memory stays flat over resets."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from springworm_sim.cli import main
from springworm_sim.params import GROUPS
from springworm_sim.sweep.soak import drawable_fields, reset_memory, soak_jobs, soak_run
from springworm_sim.sweep.spec import SweepJob


def test_soak_draws_every_value_within_its_field_and_the_same_for_a_seed() -> None:
    fields = dict(drawable_fields())
    jobs = soak_jobs(200, 3, 0.5)
    assert jobs == soak_jobs(200, 3, 0.5) and jobs != soak_jobs(200, 4, 0.5)
    assert len({j.scenario for j in jobs}) >= 10  # across the scenes
    for job in jobs:
        for key, text in job.values:
            meta, kind = fields[key]
            if meta.get("choices"):
                assert text in meta["choices"]
            else:
                value = int(text) if kind in ("int", int) else float(text)
                assert meta["lo"] <= value <= meta["hi"], (key, text)
    assert {k.split(".")[0] for k in fields} <= set(GROUPS)


def test_soak_tells_a_divergence_a_refusal_and_a_crash_apart() -> None:
    diverged = soak_run(
        SweepJob("flat_forward", 0, (("sim.integrator", "Euler"), ("sim.timestep", "0.004")), 0.3)
    )
    assert diverged["outcome"] == "diverged" and "diverged" in diverged["reason"]
    refused = soak_run(SweepJob("flat_forward", 0, (("masses.magnet", "0.09"),), 0.3))
    assert refused["outcome"] == "refused" and "masses" in refused["reason"]
    crashed = soak_run(SweepJob("no_such_scenario", 0, (), 0.3))
    assert crashed["outcome"] == "crash" and "KeyError" in crashed["reason"]


def test_soak_command_runs_without_a_crash_and_reruns_alike(tmp_path: Path) -> None:
    """Ten random runs on a local cluster of two workers: none crashes, the reruns give the
    same metrics bit for bit, and the JSON has every figure the issue names."""
    out = tmp_path / "soak.json"
    argv = ["soak", "--runs", "10", "--resets", "20", "--duration", "0.2", "--workers", "2"]
    assert main([*argv, "--quiet", "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    soak = result
    assert soak["runs"] == 10 and soak["crashes"] == 0 and soak["reruns_identical"]
    assert soak["ok"] + soak["refused"] + soak["diverged"] == 10 and soak["ok"] >= 5
    assert {"diverged", "memory_growth_mb_per_1000", "resets"} <= set(soak)
    assert all(r["reason"] for r in result["rows"] if r["outcome"] != "ok")


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--runs", "0"], "--runs 0: must be an integer >= 1"),
        (["--resets", "-1"], "--resets -1: must be an integer >= 0"),
        (["--duration", "0"], "--duration 0.0: must be > 0 and <= 60 s"),
        (["--seed", "-2"], "--seed -2: must be an integer >= 0"),
        (["--scheduler", "127.0.0.1"], "--scheduler"),
    ],
)
def test_soak_refuses_bad_options(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["soak", *argv, "--json", str(tmp_path / "s.json")]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], lines
    assert not (tmp_path / "s.json").exists()


@pytest.mark.benchmark
def test_memory_stays_flat_over_a_thousand_environment_resets() -> None:
    """1000 resets of the flat environment grow the process by less than 5 MB (a reset that
    kept its old MjData alive, its buffer and the used part of its arena, would grow it by
    hundreds of MB)."""
    memory = reset_memory(1000)
    assert memory["memory_growth_mb_per_1000"] < 5.0
