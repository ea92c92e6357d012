"""The ``springworm`` command: parse, call, report. Bad input is one line and exit status 2.

Each subcommand (a module here: ``model``, ``validate``, ``rollout``, ``mission``, ``render``,
``bench``, ``optimize``, ``sweep``, ``params``, and the listings ``scenes`` and ``gaits``; what
they share in ``common``) checks its options before any work, calls the library (``export``,
``validate``, ``runner``, ``mission``, ``benchmarks``, ``optimize``, ``sweep``) and writes what
comes back, every output file or none. The library is imported inside each command, so that a
usage error answers at once. Every error is one line, ``springworm: error: ...``: exit status
2 for bad input, 1 for a run that fails.
"""

from __future__ import annotations

import argparse
import sys

from springworm_sim.cli.bench import BenchmarkFailed, add_bench_command
from springworm_sim.cli.common import EXIT_BAD_INPUT, PROG, Parser, error_line
from springworm_sim.cli.gaits import add_gaits_command
from springworm_sim.cli.mission import add_mission_command
from springworm_sim.cli.model import add_model_command
from springworm_sim.cli.optimize import add_optimize_command
from springworm_sim.cli.params import add_params_command, parameter_table
from springworm_sim.cli.render import add_render_command
from springworm_sim.cli.rollout import add_rollout_command
from springworm_sim.cli.scenes import add_scenes_command
from springworm_sim.cli.sweep import add_sweep_command
from springworm_sim.cli.validate import add_validate_command
from springworm_sim.params import ParamError, SimulationError

__all__ = ["build_parser", "main", "parameter_table"]

COMMANDS = (
    add_model_command,
    add_validate_command,
    add_rollout_command,
    add_mission_command,
    add_render_command,
    add_bench_command,
    add_optimize_command,
    add_sweep_command,
    add_params_command,
    add_scenes_command,
    add_gaits_command,
)
"""Each subcommand's options, in the order ``springworm --help`` lists them."""


def _version() -> str:
    """What ``springworm --version`` prints: the package's version and MuJoCo's."""
    import mujoco

    from springworm_sim import __version__

    return f"springworm-sim {__version__} (MuJoCo {mujoco.__version__})"


def build_parser() -> argparse.ArgumentParser:
    """The ``springworm`` parser: ``--version`` and every subcommand."""
    parser = Parser(
        prog=PROG,
        description="SpringWorm simulation in MuJoCo: the cable-driven spring worm robot.",
        epilog=f"example:\n  {PROG} rollout --scene wall --gait forward --metrics m.json\n"
        f"'{PROG} COMMAND --help' shows a command's options and an example.",
    )
    parser.add_argument("--version", action="version", version=_version())
    sub = parser.add_subparsers(
        title="commands", dest="command", metavar="COMMAND", required=True, parser_class=Parser
    )
    for add_command in COMMANDS:
        add_command(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; the exit status: 0, 1 (a failure or a regression), 2 (bad input)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    import mujoco

    # Divergence is reported as one line (SimulationError); keep MuJoCo from also printing it
    # and writing MUJOCO_LOG.TXT into the working folder.
    mujoco.set_mju_user_warning(lambda message: None)
    try:
        args.func(args)
    except ParamError as exc:
        print(error_line(exc), file=sys.stderr)
        return EXIT_BAD_INPUT
    except (OSError, SimulationError) as exc:
        print(error_line(exc), file=sys.stderr)
        return 1
    except BenchmarkFailed:
        return 1
    return 0
