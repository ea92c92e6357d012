"""``springworm soak``: many short rollouts of random valid inputs across the scenes, on the
sweep's engine; their outcomes, reruns and the memory over environment resets as JSON; exit
status 1 if any run crashed or a rerun differed."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from springworm_sim.cli.common import (
    add_command,
    add_quiet_option,
    add_scheduler_option,
    add_workers_option,
    check_engine,
    output,
)
from springworm_sim.params import ParamError

if TYPE_CHECKING:
    from springworm_sim.cli.common import Subparsers


class SoakFailed(Exception):
    """A run crashed or a rerun differed: exit status 1, after the JSON and the summary."""


def cmd_soak(args: argparse.Namespace) -> None:
    """Run the soak; write its JSON; print its line."""
    from springworm_sim.outputs import write_json, write_together
    from springworm_sim.runner.batch import default_workers
    from springworm_sim.sweep.soak import soak

    check_engine(args)
    for name, value, low in (("--runs", args.runs, 1), ("--resets", args.resets, 0)):
        if value < low:
            raise ParamError(f"{name} {value}: must be an integer >= {low}")
    if not 0 < args.duration <= 60:
        raise ParamError(f"--duration {args.duration}: must be > 0 and <= 60 s")
    if args.seed < 0:
        raise ParamError(f"--seed {args.seed}: must be an integer >= 0")
    path = output(args.json, "--json", (".json",))
    workers = args.workers or default_workers()
    result = soak(
        args.runs, args.seed, args.duration, args.resets, workers, args.scheduler, not args.quiet
    )
    write_together([(path, lambda tmp: write_json(tmp, result))])
    s = result
    print(
        f"soak: {s['runs']} runs: {s['ok']} ok, {s['refused']} refused, {s['diverged']} diverged, "
        f"{s['crashes']} crashed; {s['reruns']} reruns "
        f"{'identical' if s['reruns_identical'] else 'DIFFERENT'}; memory "
        f"{s['memory_growth_mb_per_1000']:+.1f} MB per 1000 resets; {s['wall_s']:.0f} s"
    )
    if s["crashes"] or not s["reruns_identical"]:
        raise SoakFailed


def add_soak_command(sub: Subparsers) -> None:
    """The ``soak`` subcommand's options."""
    p = add_command(
        sub,
        "soak",
        "many short rollouts of random valid inputs: no crash, divergences reported, reruns equal",
        "--runs 1000 --json soak.json",
        "--runs 50 --resets 100 --json soak.json",
    )
    p.add_argument("--runs", type=int, default=1000, metavar="N", help="random runs")
    p.add_argument(
        "--json", required=True, metavar="FILE.json", help="the summary and every run's row"
    )
    p.add_argument(
        "--duration", type=float, default=0.5, metavar="S", help="s of each run after the settle"
    )
    p.add_argument("--seed", type=int, default=0, help="draws the runs' inputs")
    p.add_argument(
        "--resets",
        type=int,
        default=1000,
        metavar="N",
        help="environment resets while the memory is read",
    )
    add_workers_option(p)
    add_scheduler_option(p)
    add_quiet_option(p)
    p.set_defaults(func=cmd_soak)
