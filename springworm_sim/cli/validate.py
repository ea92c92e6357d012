"""``springworm validate``: the article's bench test, theory against simulation."""

from __future__ import annotations

import argparse
import time
from typing import TYPE_CHECKING

from springworm_sim.cli.common import (
    add_command,
    add_param_options,
    add_quiet_option,
    out_dir,
    params_from,
)

if TYPE_CHECKING:
    from springworm_sim.cli.common import Subparsers


def cmd_validate(args: argparse.Namespace) -> None:
    """Run the article's bench test into a folder; print each check and the verdict."""
    from springworm_sim.outputs import output_dir
    from springworm_sim.validate import checks, run_validation

    params = params_from(args)
    out = out_dir(args.out)
    start = time.perf_counter()
    with output_dir(out, params) as scratch:
        summary = run_validation(params, scratch, progress=not args.quiet)
    results = checks(summary)
    width = max(len(c.figure) for c in results)
    for c in results:
        verdict = "pass" if c.passed else ("FAIL (physical limit)" if c.known_limit else "FAIL")
        print(f"{c.figure:<{width}}  {c.value:10.4g}  {c.threshold:<10}  {verdict}")
    failed = sum(not c.passed for c in results)
    print(
        f"checks: {len(results) - failed} pass, {failed} fail "
        f"({time.perf_counter() - start:.0f} s); report: {out / 'validation_report.md'}"
    )


def add_validate_command(sub: Subparsers) -> None:
    """The ``validate`` subcommand's options."""
    p = add_command(
        sub,
        "validate",
        "the article's bench test: theory against simulation",
        "--out validation",
    )
    p.add_argument(
        "--out",
        required=True,
        metavar="DIR",
        help="folder for the report, its plots, every sample as CSV and params.toml",
    )
    add_quiet_option(p)
    add_param_options(p)
    p.set_defaults(func=cmd_validate)
