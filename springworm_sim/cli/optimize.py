"""``springworm optimize``: CMA-ES over a scenario's gait options (and, with ``--design``, named
parameters), scored by the scenario's figure; writes ``best.toml`` with its history and plot."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from springworm_sim.cli.common import (
    add_command,
    add_param_options,
    add_quiet_option,
    add_scheduler_option,
    add_seed_option,
    check_choice,
    check_run,
    check_scheduler,
    output,
    params_from,
)
from springworm_sim.params import ParamError

if TYPE_CHECKING:
    from springworm_sim.cli.common import Subparsers
    from springworm_sim.optimize.search import Evaluator


def cmd_optimize(args: argparse.Namespace) -> None:
    """Search, write ``best.toml``, its history and plot, and print the start and the best."""
    from springworm_sim.optimize.report import companions, write_outputs
    from springworm_sim.optimize.search import optimize, shown

    evaluate = _evaluator(args)
    best = output(args.out, "--out", (".toml",))
    for path in companions(best):
        output(str(path), "--out", (path.suffix,))
    search = optimize(evaluate, args.budget, progress=not args.quiet)
    write_outputs(search, evaluate, best)
    start, found = search.start.score, search.best.score
    print(
        f"{evaluate.scenario.name}: {search.goal.metric} ({search.goal.sense}) "
        f"{shown(found)} with {search.best.gait} (start {shown(start)}; "
        f"{sum(map(len, search.generations))} candidates x {evaluate.seeds} seeds); wrote {best}"
    )


def _evaluator(args: argparse.Namespace) -> Evaluator:
    """Every option checked, before any work: the scenario, its goal, the space and the runs."""
    from springworm_sim.benchmarks.registry import REGISTRY
    from springworm_sim.optimize.search import GOALS, Evaluator, scenario_goal
    from springworm_sim.optimize.space import search_space

    params = params_from(args)
    check_run(args)
    if args.scenario not in REGISTRY:
        raise ParamError(f"--scenario {args.scenario}: unknown; allowed: {', '.join(REGISTRY)}")
    if args.budget < 2:
        raise ParamError(f"--budget {args.budget}: must be >= 2 candidates")
    for option, value in (("--seeds", args.seeds), ("--workers", args.workers or 1)):
        if value < 1:
            raise ParamError(f"{option} {value}: must be >= 1")
    if args.goal is not None:
        check_choice("--goal", args.goal, GOALS)
    scenario = REGISTRY[args.scenario]
    goal = scenario_goal(scenario, args.goal)
    design = [d.strip() for d in (args.design or "").split(",") if d.strip()]
    space = search_space(scenario.gait, design, params)
    duration = args.duration if args.duration is not None else scenario.duration
    check_scheduler(args.scheduler)
    return Evaluator(
        scenario, space, goal, params, duration, args.seeds, args.seed, args.workers, args.scheduler
    )


def add_optimize_command(sub: Subparsers) -> None:
    """The ``optimize`` subcommand's options."""
    p = add_command(
        sub,
        "optimize",
        "CMA-ES over a scenario's gait (and parameters); writes the best for --params",
        "--scenario flat_forward --budget 16 --goal max --out best.toml",
        "--scenario wall_forward_0.5kg --design claws.cantilever_width --out wall.toml",
    )
    p.add_argument(
        "--scenario",
        required=True,
        metavar="NAME",
        help="a rollout scenario of springworm bench, e.g. flat_forward",
    )
    p.add_argument("--budget", type=int, default=16, metavar="N", help="candidates to evaluate")
    p.add_argument(
        "--out",
        required=True,
        metavar="FILE.toml",
        help="best parameters with a [gait] table; FILE.history.json and FILE.png beside it",
    )
    p.add_argument(
        "--design",
        metavar="GROUP.FIELD,...",
        help="also search these parameters, within their ranges (e.g. claws.cantilever_width)",
    )
    p.add_argument(
        "--seeds",
        type=int,
        default=2,
        metavar="N",
        help="rollouts per candidate, under seeds --seed, --seed + 1, ...; --seed seeds CMA-ES too",
    )
    add_seed_option(p)
    p.add_argument(
        "--duration", type=float, metavar="SECONDS", help="rollout length; default: the scenario's"
    )
    p.add_argument(
        "--goal",
        metavar="max|min|target",
        help="the figure as large, as small, or as near its threshold's centre as can be; "
        "default: as the scenario's threshold asks",
    )
    p.add_argument(
        "--workers", type=int, metavar="N", help="parallel processes; default: every core"
    )
    add_scheduler_option(p)
    add_quiet_option(p)
    add_param_options(p)
    p.set_defaults(func=cmd_optimize)
