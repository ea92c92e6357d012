"""The article's bench test in simulation: theory (constant curvature) against the simulated spring.

``rig`` runs the bench (the clamped spring, its cables pulled); ``figures`` reads the article's
figures off its records; ``checks`` holds them against the article's thresholds; ``report``
runs the whole validation and writes its outputs, with the figures ``plots`` draws;
``calibration`` fits the spring's coils to the article's precompression. This package
re-exports what the command line, the benchmarks, the scripts and the tests use.
"""

from springworm_sim.validate.calibration import calibrate_active_coils
from springworm_sim.validate.checks import (
    ARTICLE_PRECOMPRESSION,
    LOADED_PITCH_LIMIT,
    Check,
    checks,
    load_shape_error,
    suite_checks,
)
from springworm_sim.validate.figures import Summary, bending_figures, precompression, summarise
from springworm_sim.validate.report import run_validation
from springworm_sim.validate.rig import TESTS, BenchRecord, BenchTest, run_all, run_bench_test

__all__ = [
    "ARTICLE_PRECOMPRESSION",
    "LOADED_PITCH_LIMIT",
    "TESTS",
    "BenchRecord",
    "BenchTest",
    "Check",
    "Summary",
    "bending_figures",
    "calibrate_active_coils",
    "checks",
    "load_shape_error",
    "precompression",
    "run_all",
    "run_bench_test",
    "run_validation",
    "suite_checks",
    "summarise",
]
