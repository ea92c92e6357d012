"""The benchmark suite and the speed measurements (short runs only)."""

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest

from springworm_sim import benchmarks
from springworm_sim.benchmarks import REGISTRY, Scenario, at_least, equals, perf, within
from springworm_sim.params import Params, to_dict
from springworm_sim.runner.batch import RolloutJob, run_job
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import build_scene

# Every row of the [locomotion] issue's table: (scene, gait, payload, overrides).
ISSUE_ROWS = [
    ("flat", "forward", 0.0, ()),
    ("flat", "backward", 0.0, ()),
    ("flat", "turn:angle_deg=90", 0.0, ()),
    ("flat", "spin", 0.0, ()),
    ("step", "climb-step", 0.0, ()),
    ("ditch", "cross-ditch", 0.0, ()),
    ("wall", "forward", 0.5, ()),
    ("wall", "hold", 0.0, ("claws.magnet_force=0",)),
    ("wall", "forward", 3.0, ()),
    ("wall", "turn:angle_deg=90", 0.0, ()),
    ("wall", "lateral:direction=left", 0.0, ()),
    ("pipe", "forward", 0.0, ()),
    ("pipe", "turn:angle_deg=45", 0.0, ()),
    ("sphere", "forward", 1.0, ()),
    ("sphere", "spin", 0.0, ()),
    ("sphere", "lateral:direction=left", 0.0, ()),
]


def test_registry_holds_every_row_of_the_locomotion_table_and_the_validation():
    rows = {
        (s.scene, s.gait, s.payload, s.overrides) for s in REGISTRY.values() if s.kind == "rollout"
    }
    assert rows == set(ISSUE_ROWS)
    assert REGISTRY["validation"].kind == "validation"
    for s in REGISTRY.values():
        assert s.kind == "validation" or s.checks, s.name
        assert all(t.source for t in s.checks), s.name
        assert s.kind == "validation" or s.figure in {t.metric for t in s.checks}, s.name


def test_thresholds_grade_values():
    assert within("x", 90, 10, "a").check({"x": 99.0}).passed
    assert not within("x", 90, 10, "a").check({"x": 101.0}).passed
    assert at_least("x", 6.5, "a").check({"x": 6.5}).passed
    assert not at_least("x", 6.5, "a").check({"x": None}).passed  # no value is no pass
    assert equals("fell", False, "a").check({"fell": False}).passed
    assert not equals("fell", False, "a").check({"fell": True}).passed
    assert within("x", 90, 10, "a").text == "90 +- 10"


def test_suite_fails_on_a_missed_threshold_and_reports_it():
    hold = Scenario(
        "hold_goes_nowhere",
        "distance_mm",
        (at_least("distance_mm", 50.0, "a scenario that must fail"),),
        gait="hold",
        duration=0.5,
    )
    known_bug = dataclasses.replace(hold, name="known_bug", known_failure="issue #0: a test")
    fixed_bug = dataclasses.replace(
        REGISTRY["wall_magnets_off"], name="fixed_bug", known_failure="issue #0: fixed since"
    )
    result = benchmarks.run_suite(
        [REGISTRY["wall_magnets_off"], hold, known_bug, fixed_bug], workers=2, progress=False
    )
    suite = result.to_json()  # the JSON file's content, which reads back whole
    assert benchmarks.SuiteResult.from_json(json.loads(json.dumps(suite))).to_json() == suite
    assert suite["params"] == to_dict(Params())  # every parameter the suite ran with
    assert not suite["passed"]
    # A failure the registry names is not a regression; a named failure that passes is.
    assert suite["regressions"] == ["hold_goes_nowhere", "fixed_bug"]
    assert suite["scenarios"][2]["known_failure"] == "issue #0: a test"
    first, second = suite["scenarios"][:2]
    assert first["name"] == "wall_magnets_off" and first["passed"]
    assert first["checks"][0] == {
        **first["checks"][0],
        "metric": "fell",
        "value": True,
        "passed": True,
    }
    assert not second["passed"] and not second["checks"][0]["passed"]
    assert second["real_time_factor"] > 0
    assert "FAIL" in benchmarks.table(result.scenarios)
    assert "**no**" in benchmarks.report(result)


def test_a_scenario_passes_only_if_it_passes_under_every_seed(params):
    """``seeds``: a threshold that seed 0 meets and seed 1 misses passes with one seed and
    fails with two, the entry showing the failing seed and each seed's verdict."""
    d0, d1 = (
        run_job(RolloutJob("flat", "forward", 1.5, seed=s, params=params))["distance_mm"]
        for s in (0, 1)
    )
    bound = at_least if d0 > d1 else benchmarks.at_most
    split = Scenario(
        "split_by_seed",
        "distance_mm",
        (bound("distance_mm", (d0 + d1) / 2, "between the two seeds"),),
        duration=1.5,
    )
    one = benchmarks.run_suite([split], params=params, workers=2, progress=False).to_json()
    result = benchmarks.run_suite([split], params=params, workers=2, progress=False, seeds=2)
    two = result.to_json()
    assert one["passed"] and one["scenarios"][0]["seeds"] == [
        {"seed": 0, "passed": True, "value": d0}
    ]
    entry = two["scenarios"][0]
    assert not two["passed"] and two["regressions"] == ["split_by_seed"]
    assert entry["seed"] == 1 and entry["value"] == d1
    assert [x["passed"] for x in entry["seeds"]] == [True, False]
    assert "(seed 1; 1/2 seeds pass)" in benchmarks.table(result.scenarios)


def test_a_diverging_scenario_fails_with_the_reason_and_the_suite_goes_on(params):
    diverging = Scenario(
        "diverging",
        "distance_mm",
        (at_least("distance_mm", 1.0, "a"),),
        duration=1.0,
        overrides=("sim.integrator=Euler", "sim.timestep=0.004"),
    )
    result = benchmarks.run_scenario(diverging, False, params)
    record = result.to_json()
    assert not record["passed"] and record["regression"]
    assert "diverged" in record["error"] and not record["checks"][0]["passed"]
    assert "FAIL" in benchmarks.table([result])


def test_known_limits_are_shown_but_do_not_fail_the_suite():
    from springworm_sim.validate import LOADED_PITCH_LIMIT, checks

    summary = {
        "yaw": {
            "angle_vs_displacement_r2": 1.0,
            "max_displacement_mm": 30.0,
            "max_angle_error_pct": 0.0,
            "max_top_position_error_mm": 0.1,
        },
        "axial": {"force_vs_displacement_r2": 1.0, "stiffness_n_per_m": 887.0},
        "precompression_mm": 17.3,
    }
    summary["pitch"] = {**summary["yaw"], "max_top_position_error_mm": 7.9}
    graded = {c.figure: c for c in checks(summary)}
    pitch = graded["pitch max head position error (mm)"]
    assert not pitch.passed and pitch.known_limit == LOADED_PITCH_LIMIT
    assert not any(c.known_limit for name, c in graded.items() if name != pitch.figure)


def test_bare_replay_of_the_recorded_controls_ends_in_the_same_state(params):
    scene = build_scene("flat", params)
    from springworm_sim.control.gaits import build_gait

    traj = rollout(scene, build_gait("forward", params), 1.0, progress=False)
    wall, qpos = perf.bare_replay(scene.spec.compile(), traj)
    assert wall > 0 and np.array_equal(qpos, traj.qpos_final)
    # The profile: the worm stands on its pads, and the stages add up to the step.
    profile = perf.profile_replay(scene.spec.compile(), traj)
    stages = profile["stages_us"]
    parts = sum(stages[k] for k in ("position", "velocity", "actuation", "constraint_solve"))
    assert 0.8 * stages["step"] < parts <= stages["step"]
    assert profile["contacts"] >= 10 and profile["solver_iterations"] >= 1
    changed = dataclasses.replace(traj, controls=traj.controls * 0.5)
    assert not np.array_equal(perf.bare_replay(scene.spec.compile(), changed)[1], traj.qpos_final)


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--only", "moonwalk"], "unknown scenario 'moonwalk'"),
        (["--report", "r.txt"], "expected an .md file"),
        (["--perf", "--only", "flat_forward"], "--only, --report and --seeds do not apply"),
        (["--workers", "0"], "--workers 0: must be >= 1"),
        (["--seeds", "0"], "--seeds 0: must be >= 1"),
    ],
)
def test_bad_bench_input_is_one_line_and_exit_2(tmp_path, args, fragment):
    out = tmp_path / "b.json"
    result = subprocess.run(
        [sys.executable, "-m", "springworm_sim.cli", "bench", "--json", str(out), *args],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], result.stderr
    assert not any(tmp_path.iterdir())


def test_perf_reports_every_figure_and_the_profile(params):
    """`bench --perf` on a short crawl: every figure of the [bench] issue, and the profile."""
    result = perf.measure(params, duration=1.0)
    ff = result["flat_forward"]
    assert ff["bare_replay_identical"]
    for key in (
        "real_time_factor",
        "bare_step_real_time_factor",
        "overhead_ratio",
        "us_per_step",
        "whole_process_real_time_factor",
    ):
        assert ff[key] > 0
    # A fresh process pays for the interpreter, the imports and the compile on top.
    assert ff["whole_process_real_time_factor"] < ff["real_time_factor"]
    assert set(result["batch"]["steps_per_s"]) == {"1", "2"}
    passes = result["batch"]["scaling_passes"]
    assert len(passes) == perf.BATCH_PASSES and result["batch"]["scaling"] == np.median(passes)
    assert result["compile_ms"] > 0 and result["render_fps"] > 0
    # The yardstick is dm_control's suite humanoid itself, stepped bare in the same run.
    ruler = result["yardstick"]
    assert ruler["humanoid_nv"] == 27 and ruler["humanoid_timestep"] == 0.005
    assert ruler["humanoid_contacts_at_end"] > 0 and ruler["humanoid_real_time_factor"] > 0
    text = benchmarks.perf_table(result)
    assert "yardstick.humanoid_real_time_factor" in text
    assert "flat_forward.whole_process_real_time_factor" in text
    assert "flat_forward.real_time_factor" in text and "profile: constraint solve" in text


@pytest.mark.parametrize(
    ("metric", "value"), [("weld_coverage_min", 1.0), ("collisions", 0), ("fell", False)]
)
def test_the_figure_draws_a_suite_of_any_checks(tmp_path, metric, value):
    """`bench --only rpv_full --report` ran an hour and then lost its results: its only float
    check, a coverage fraction, fitted no unit panel and the figure had no columns. A figure
    of the remaining checks, or of none, is drawn instead."""
    from springworm_sim.benchmarks.figures import benchmark_figures
    from springworm_sim.benchmarks.results import CheckResult, ScenarioResult, SuiteResult

    check = CheckResult(metric, value, ">= 1.0", True, "issue 20")
    scenario = ScenarioResult("rpv_full", True, 0, 4.6, 3753.0, metric, value, (check,), {})
    suite = SuiteResult((scenario,), 3753.0, False, 1, Params())
    benchmark_figures(suite, tmp_path / "bench.png")
    assert (tmp_path / "bench.png").stat().st_size > 1000


def test_a_report_that_fails_to_draw_leaves_the_results(tmp_path, monkeypatch):
    """The results are written before the report: a whole inspection's hour is not lost to a
    figure that fails to draw."""
    from springworm_sim.benchmarks import figures
    from springworm_sim.cli import main

    def broken(suite, path):
        raise RuntimeError("the figure failed")

    monkeypatch.setattr(figures, "benchmark_figures", broken)
    out, report = tmp_path / "b.json", tmp_path / "r" / "b.md"
    with pytest.raises(RuntimeError, match="the figure failed"):
        main(
            [
                "bench",
                "--only",
                "validation",
                "--quiet",
                "--json",
                str(out),
                "--report",
                str(report),
            ]
        )
    assert json.loads(out.read_text())["scenarios"][0]["name"] == "validation"
    assert not report.parent.exists()  # the report's plot and Markdown: neither, as one
