"""``springworm bench``: the locomotion benchmark suite, or with ``--perf`` the speed figures."""

from __future__ import annotations

import argparse
import importlib.util
from pathlib import Path
from typing import TYPE_CHECKING

from springworm_sim.cli.common import (
    Writer,
    add_command,
    add_param_options,
    add_quiet_option,
    add_scheduler_option,
    add_workers_option,
    check_engine,
    optional_output,
    output,
    params_from,
)
from springworm_sim.params import ParamError, Params, load_gait

if TYPE_CHECKING:
    from springworm_sim.benchmarks import SuiteResult
    from springworm_sim.cli.common import Subparsers


class BenchmarkFailed(Exception):
    """A scenario failed that the registry does not name as a known failure, or a known failure
    passed: exit status 1, after the table is printed."""


def cmd_bench(args: argparse.Namespace) -> None:
    """The benchmark suite (its JSON, table and, with ``--report``, Markdown and plot), or with
    ``--perf`` the speed figures; exit status 1 on a regression."""
    params = params_from(args)
    check_engine(args)
    if args.perf and (args.only is not None or args.report or args.seeds != 1):
        raise ParamError(
            "--perf: measures the flat crawl; --only, --report and --seeds do not apply"
        )
    worlds = _check_backend(args)
    if args.faults and (args.perf or args.only is not None or args.seeds != 1):
        raise ParamError(
            "--faults: runs the robustness table; --perf, --only and --seeds do not apply"
        )
    json_path = output(args.json, "--json", (".json",))
    report = optional_output(args.report, "--report", (".md",))
    if args.faults:
        _bench_faults(params, args, json_path, report)
    elif worlds:
        _bench_warp(params, worlds, args, json_path)
    elif args.perf:
        _bench_perf(params, args.quick, json_path)
    else:
        _bench_suite(args, params, json_path, report)


def _bench_perf(params: Params, quick: bool, json_path: Path) -> None:
    """Measure the speed figures; write them and print their table."""
    from springworm_sim.benchmarks import perf, perf_table
    from springworm_sim.outputs import write_json, write_together

    result = {"perf": perf.measure(params, 25.0 if quick else 45.0)}
    write_together([(json_path, lambda tmp: write_json(tmp, result))])
    print(perf_table(result["perf"]))


def _bench_faults(
    params: Params, args: argparse.Namespace, json_path: Path, report: Path | None
) -> None:
    """The robustness table: the main scenarios under each fault; its JSON (and report)."""
    import time

    import mujoco

    from springworm_sim.benchmarks import faults
    from springworm_sim.benchmarks.figures import fault_figure
    from springworm_sim.outputs import write_json, write_together

    start = time.perf_counter()
    rows = faults.run_table(params, args.workers, not args.quiet, args.scheduler)
    table = faults.table_markdown(rows)
    result = {
        "rows": rows,
        "wall_time_s": round(time.perf_counter() - start, 1),
        "mujoco_version": mujoco.__version__,
    }
    outputs: list[tuple[Path, Writer]] = [(json_path, lambda tmp: write_json(tmp, result))]
    if report:
        plot = report.with_suffix(".png")
        text = (
            "# Robustness: the main scenarios under each fault\n\n"
            f"![the table]({plot.name})\n\n{table}\n"
        )
        outputs += [
            (plot, lambda tmp: fault_figure(rows, tmp)),
            (report, lambda tmp: _write_text(tmp, text)),
        ]
    write_together(outputs)
    print(table)
    survived = sum(r["survived"] for r in rows)
    wrong = [f"{r['scenario']} / {r['fault']}" for r in rows if r["agrees"] is False]
    print(f"{survived}/{len(rows)} survived; not as expected: {', '.join(wrong) or 'none'}")


def _write_text(path: Path, text: str) -> None:
    path.write_text(text)


def _check_backend(args: argparse.Namespace) -> list[int]:
    """The numbers of worlds of ``--backend warp --worlds N,...`` (none for C MuJoCo)."""
    if args.backend == "mujoco":
        if args.worlds is not None or args.device is not None:
            raise ParamError("--worlds and --device: only with --perf --backend warp")
        return []
    if not args.perf:
        raise ParamError("--backend warp: only with --perf (the suite runs on C MuJoCo)")
    try:
        worlds = [int(w) for w in (args.worlds or "1,4").split(",")]
    except ValueError:
        worlds = [0]
    if min(worlds) < 1:
        raise ParamError(f"--worlds {args.worlds}: must be integers >= 1, comma-separated")
    if importlib.util.find_spec("mujoco_warp") is None:
        raise ParamError('--backend warp: needs the warp extra (pip install -e ".[warp]")')
    return worlds


def _bench_warp(
    params: Params, worlds: list[int], args: argparse.Namespace, json_path: Path
) -> None:
    """Measure the batched backend's throughput for each number of worlds; write, print."""
    from springworm_sim.benchmarks import perf_warp
    from springworm_sim.outputs import write_json, write_together

    def show(point: perf_warp.WarpPoint) -> None:
        if not args.quiet:
            print(f"{point['worlds']} worlds: {point['steps_per_s']:.0f} steps/s", flush=True)

    duration = 0.5 if args.quick else 1.0
    result = {"perf": {"warp": perf_warp.measure(params, worlds, duration, args.device, show)}}
    write_together([(json_path, lambda tmp: write_json(tmp, result))])
    print(perf_warp.warp_table(result["perf"]["warp"]))


def _bench_suite(
    args: argparse.Namespace, params: Params, json_path: Path, report: Path | None
) -> None:
    """Run the chosen scenarios; write the JSON, then the report (its Markdown and plot
    together), print the table and verdict."""
    from springworm_sim import benchmarks
    from springworm_sim.outputs import write_json, write_together

    scenarios = benchmarks.select(args.only)
    found = load_gait(args.params) if args.params else None
    if found:  # a params file's [gait], as springworm optimize writes: the bench under it
        own, scenarios = scenarios, benchmarks.under_gait(scenarios, found)
        swapped = [s.name for s, o in zip(scenarios, own, strict=True) if s.gait != o.gait]
        print(f"under the --params file's gait {found}: {', '.join(swapped) or 'no scenario'}")
    suite = benchmarks.run_suite(
        scenarios,
        args.quick,
        params,
        args.workers,
        progress=not args.quiet,
        seeds=args.seeds,
        scheduler=args.scheduler,
    )
    # The results first, on their own: a report that fails to draw costs the report, not the
    # hour a whole inspection took to fly.
    write_together([(json_path, lambda tmp: write_json(tmp, suite.to_json()))])
    if report:
        write_together(_report_writers(suite, report))
    print(benchmarks.table(suite.scenarios))
    print(benchmarks.summary_line(suite))
    if suite.regressions:
        raise BenchmarkFailed


def _report_writers(suite: SuiteResult, report: Path) -> list[tuple[Path, Writer]]:
    """The Markdown report and, beside it, its plot (.json, .md, .png: three files)."""
    from springworm_sim import benchmarks
    from springworm_sim.benchmarks.figures import benchmark_figures

    plot = report.with_suffix(".png")
    return [
        (plot, lambda tmp: benchmark_figures(suite, tmp)),
        (report, lambda tmp: tmp.write_text(benchmarks.report(suite, plot.name))),
    ]


def add_bench_command(sub: Subparsers) -> None:
    """The ``bench`` subcommand's options."""
    p = add_command(
        sub,
        "bench",
        "the locomotion benchmark suite (or --perf: speed)",
        "--quick --json bench.json --report bench.md",
        "--only flat_forward,wall_lateral --seeds 12 --json b.json",
        "--perf --json perf.json",
        "--faults --json faults.json --report faults.md",
        "--perf --backend warp --worlds 1,64,4096 --json warp.json",
    )
    p.add_argument(
        "--json", required=True, metavar="FILE.json", help="every scenario's result, or the speed"
    )
    p.add_argument("--report", metavar="FILE.md", help="Markdown report, with a plot beside it")
    p.add_argument("--quick", action="store_true", help="shorter runs where they still mean it")
    p.add_argument("--only", metavar="NAME,...", help="run only these scenarios")
    p.add_argument(
        "--seeds",
        type=int,
        default=1,
        metavar="N",
        help="run each scenario under seeds 0..N-1; it passes only under all",
    )
    p.add_argument(
        "--faults",
        action="store_true",
        help="the robustness table instead: the main scenarios under each robot fault",
    )
    p.add_argument(
        "--perf",
        action="store_true",
        help="measure speed instead (flat crawl), with a profile of the step",
    )
    p.add_argument(
        "--backend",
        choices=("mujoco", "warp"),
        default="mujoco",
        help="with --perf: C MuJoCo (default) or N worlds batched on MuJoCo Warp",
    )
    p.add_argument(
        "--worlds",
        metavar="N,...",
        help="with --backend warp: the numbers of worlds to time (default 1,4)",
    )
    p.add_argument(
        "--device", metavar="NAME", help="with --backend warp: a Warp device (cpu, cuda:0)"
    )
    add_workers_option(p)
    add_scheduler_option(p)
    add_quiet_option(p)
    add_param_options(p)
    p.set_defaults(func=cmd_bench)
