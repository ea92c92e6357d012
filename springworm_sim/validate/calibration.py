"""Calibration against the bench: the spring's effective active coils, fitted to the article's
precompression (scripts/calibrate.py runs it; the default ``backbone.active_coils`` records
the fit)."""

from __future__ import annotations

from dataclasses import replace

from springworm_sim.params import Params
from springworm_sim.validate.checks import ARTICLE_PRECOMPRESSION
from springworm_sim.validate.figures import precompression
from springworm_sim.validate.rig import PITCH, run_bench_test


def calibrate_active_coils(
    params: Params, target: float = ARTICLE_PRECOMPRESSION, tol: float = 1e-5
) -> float:
    """Effective active coils whose simulated precompression is ``target`` (secant method).

    The precompression is close to proportional to the coil count (the spring's compliance is),
    so a few secant steps from the current value converge.
    """

    def measure(coils: float) -> float:
        p = replace(params, backbone=replace(params.backbone, active_coils=coils))
        return precompression(run_bench_test(p, PITCH)) - target

    x0 = params.backbone.active_coils
    f0 = measure(x0)
    x1 = x0 * (1.0 - f0 / (f0 + target))
    for _ in range(8):
        f1 = measure(x1)
        if abs(f1) < tol:
            break
        x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
    return float(x1)
