"""Fit the spring's effective active coils to the article's 17.3 mm precompression.

Run: python scripts/calibrate.py [--params FILE]. Prints the value for backbone.active_coils;
the default holds the fit made with the cables as servos on tendon length (source "calibrated";
docs/model.md (Calibration) says why it is not refitted).
"""

from __future__ import annotations

import argparse

from springworm_sim.params import Params, load_params
from springworm_sim.validate import ARTICLE_PRECOMPRESSION, calibrate_active_coils


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--params", help="TOML parameter file (defaults otherwise)")
    args = parser.parse_args()
    params = load_params(args.params) if args.params else Params()
    coils = calibrate_active_coils(params)
    print(
        f"backbone.active_coils = {coils:.3f}  "
        f"(precompression {ARTICLE_PRECOMPRESSION * 1e3:.1f} mm)"
    )


if __name__ == "__main__":
    main()
