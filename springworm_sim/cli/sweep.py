"""``springworm sweep``: a grid or a random sample over a bench scenario's parameters, gait
options and seeds, on a local Dask cluster or an existing one; ``results.csv`` (written as each
job finishes, so ``--resume`` recomputes nothing), ``summary.json`` and ``sweep.png``."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from springworm_sim.cli.common import (
    add_command,
    add_param_options,
    add_quiet_option,
    add_scheduler_option,
    add_workers_option,
    check_engine,
    out_dir,
    params_from,
)
from springworm_sim.params import ParamError, Params

if TYPE_CHECKING:
    from springworm_sim.cli.common import Subparsers

SPEC_COPY = "spec.toml"  # the spec the folder's results belong to, kept beside them


def cmd_sweep(args: argparse.Namespace) -> None:
    """Check the spec and the folder, run what is not stored yet, print the summary."""
    from springworm_sim.sweep.run import PLOT, SUMMARY, run_sweep
    from springworm_sim.sweep.spec import load_spec
    from springworm_sim.sweep.store import RESULTS

    params = params_from(args)
    check_engine(args)
    spec = load_spec(args.spec, params)
    out = out_dir(args.out)
    _claim(out, Path(args.spec), params, args.resume, RESULTS)
    summary = run_sweep(spec, out, params, args.scheduler, args.workers, not args.quiet)
    print(
        f"sweep: {summary['done']} of {summary['jobs']} jobs stored ({summary['failed']} failed, "
        f"{summary['passed']} passed their checks) in {summary['elapsed_s']:.1f} s; wrote "
        f"{out / RESULTS}, {out / SUMMARY}, {out / PLOT}"
    )


def _claim(out: Path, spec: Path, params: Params, resume: bool, results: str) -> None:
    """The folder for this sweep: new, or with ``--resume`` one that holds this very spec's
    results under the same base parameters; the spec and the parameters kept beside them."""
    from springworm_sim.outputs import PARAMS_FILE
    from springworm_sim.params import params_toml

    if (out / results).exists() and not resume:
        raise ParamError(
            f"--out {out}: holds a sweep already ({results}); add --resume to go on with it, "
            "or name another folder"
        )
    kept = {SPEC_COPY: spec.read_text(), PARAMS_FILE: params_toml(params)}
    for name, text in kept.items():
        if resume and (out / name).exists() and (out / name).read_text() != text:
            what = "spec" if name == SPEC_COPY else "base parameters (--params, --set)"
            raise ParamError(f"--resume: {out} holds a sweep of another {what} ({out / name})")
    out.mkdir(parents=True, exist_ok=True)
    for name, text in kept.items():
        (out / name).write_text(text)


def add_sweep_command(sub: Subparsers) -> None:
    """The ``sweep`` subcommand's options."""
    p = add_command(
        sub,
        "sweep",
        "a grid or random sample of a scenario's parameters and gait options, on Dask",
        "sweep.toml --out sweep",
        "sweep.toml --out sweep --resume",
        "sweep.toml --out sweep --scheduler tcp://127.0.0.1:8786",
    )
    p.add_argument("spec", metavar="SPEC.toml", help="what to sweep (see docs/scale.md)")
    p.add_argument(
        "--out", required=True, metavar="DIR", help="results.csv, summary.json, sweep.png"
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="go on with the sweep in --out: run only what it lacks",
    )
    add_workers_option(p)
    add_scheduler_option(p)
    add_quiet_option(p)
    add_param_options(p)
    p.set_defaults(func=cmd_sweep)
