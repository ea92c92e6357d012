"""The bench validation: the figures the article reports, and the physics behind them."""

from dataclasses import replace

import numpy as np
import pytest

from springworm_sim import validate
from springworm_sim.robot.backbone import spring_stiffness


@pytest.fixture(scope="module")
def records(params):
    return validate.run_all(params, progress=False)


@pytest.fixture(scope="module")
def summary(records):
    return validate.summarise(records)


def test_summary_has_exactly_the_issues_keys(summary):
    bending = {
        "max_displacement_mm",
        "angle_vs_displacement_r2",
        "max_angle_error_pct",
        "max_top_position_error_mm",
    }
    assert set(summary) == {"yaw", "pitch", "axial", "precompression_mm"}
    assert set(summary["yaw"]) == bending and set(summary["pitch"]) == bending
    assert set(summary["axial"]) == {"stiffness_n_per_m", "force_vs_displacement_r2"}


def test_bending_is_linear_over_20_mm(summary):
    for plane in ("yaw", "pitch"):
        assert summary[plane]["max_displacement_mm"] >= 20
        assert summary[plane]["angle_vs_displacement_r2"] >= 0.98


def test_theory_matches_simulation_within_the_articles_errors(summary):
    assert summary["yaw"]["max_angle_error_pct"] <= 6.0
    assert summary["pitch"]["max_angle_error_pct"] <= 12.0
    assert summary["yaw"]["max_top_position_error_mm"] <= 2.0


def test_precompression_is_the_articles(summary):
    assert summary["precompression_mm"] == pytest.approx(17.3, abs=2.0)


def test_axial_pull_obeys_hooke_with_the_spring_formula(params, summary):
    assert summary["axial"]["force_vs_displacement_r2"] >= 0.98
    expected = spring_stiffness(params.backbone).axial
    assert summary["axial"]["stiffness_n_per_m"] == pytest.approx(expected, rel=0.02)


def test_yaw_bends_towards_the_pulled_cables(records):
    rec = records["yaw"]
    assert rec.angle[-1] > np.radians(20)  # towards -x0, the side of cables 1 and 2
    assert rec.head_pos[-1, 0] < -0.02 and abs(rec.head_pos[-1, 1]) < 1e-4


def test_the_loaded_pitch_error_is_the_cantilever_shape(params, summary):
    """Under the 283 g head the error is P L^2 / (12 K) (plus self-weight), not a chain artefact.

    This is why the pitch head-position figure stays above the article's 2 mm: see the report.
    """
    predicted = validate.load_shape_error(params) * 1e3
    assert summary["pitch"]["max_top_position_error_mm"] == pytest.approx(predicted, rel=0.3)


def test_the_bare_pitch_meets_the_articles_position_error(records):
    assert validate.bending_figures(records["pitch_unloaded"])["max_top_position_error_mm"] <= 2.0


def test_precompression_scales_with_the_spring_compliance(params):
    """More coils, softer spring: the same load needs a longer pull to level the head."""
    soft = replace(params, backbone=replace(params.backbone, active_coils=9.0))
    pitch = next(t for t in validate.TESTS if t.name == "pitch")
    base = validate.precompression(validate.run_bench_test(params, pitch))
    softer = validate.precompression(validate.run_bench_test(soft, pitch))
    assert softer / base == pytest.approx(9.0 / params.backbone.active_coils, rel=0.05)


def test_twenty_segments_agree_with_the_default(params, summary):
    """The default segment count is fine enough: a 20-segment chain changes nothing material."""
    fine = replace(params, backbone=replace(params.backbone, segments=20))
    fine_summary = validate.summarise(validate.run_all(fine, progress=False))
    assert fine_summary["precompression_mm"] == pytest.approx(summary["precompression_mm"], abs=0.5)
    for plane in ("yaw", "pitch"):
        assert fine_summary[plane]["max_top_position_error_mm"] == pytest.approx(
            summary[plane]["max_top_position_error_mm"], abs=0.3
        )
    assert fine_summary["axial"]["stiffness_n_per_m"] == pytest.approx(
        summary["axial"]["stiffness_n_per_m"], rel=0.01
    )


def test_checks_flag_a_failing_figure(summary):
    bad = {**summary, "precompression_mm": 25.0}
    by_name = {c.figure: c for c in validate.checks(bad)}
    assert not by_name["precompression (mm)"].passed
    assert by_name["yaw max angle error (%)"].passed
