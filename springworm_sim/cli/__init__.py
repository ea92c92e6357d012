"""The ``springworm`` command: parse, call, report. Bad input is one line and exit status 2.

Each subcommand (a module here: ``model``, ``validate``, ``rollout``, ``mission``, ``render``,
``bench``, ``optimize``, ``sweep``, ``soak``, ``params``, and the listings ``scenes`` and
``gaits``; what they share in ``common``) checks its options before any work, calls the library
(``export``, ``validate``, ``runner``, ``mission``, ``benchmarks``, ``optimize``, ``sweep``)
and writes what comes back, every output file or none. The library is imported inside each
command, so that a usage error answers at once. Every error is one line, ``springworm: error:
...``: exit status 2 for bad input, 1 for a run that fails.
"""

from __future__ import annotations

import argparse
import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager

from springworm_sim.cli.bench import BenchmarkFailed, add_bench_command
from springworm_sim.cli.common import EXIT_BAD_INPUT, PROG, Parser, error_line
from springworm_sim.cli.faults import add_faults_command
from springworm_sim.cli.gaits import add_gaits_command
from springworm_sim.cli.mission import add_mission_command
from springworm_sim.cli.model import add_model_command
from springworm_sim.cli.optimize import add_optimize_command
from springworm_sim.cli.params import add_params_command, parameter_table
from springworm_sim.cli.render import add_render_command
from springworm_sim.cli.rollout import add_rollout_command
from springworm_sim.cli.scenes import add_scenes_command
from springworm_sim.cli.soak import SoakFailed, add_soak_command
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
    add_soak_command,
    add_params_command,
    add_scenes_command,
    add_gaits_command,
    add_faults_command,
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


class Stopped(BaseException):
    """SIGTERM, raised in the main thread as Ctrl-C raises ``KeyboardInterrupt``, so that every
    output being written is removed on the way out (``outputs``) instead of left half-written."""


@contextmanager
def _sigterm_raises() -> Iterator[None]:
    """SIGTERM raises ``Stopped`` while the command runs (in the main thread, where signals
    arrive; a call from another thread keeps the handler it has)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum: int, frame: object) -> None:
        raise Stopped

    previous = signal.signal(signal.SIGTERM, stop)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


# Exit statuses of a stopped command, as a shell gives a process killed by the signal.
EXIT_INTERRUPTED = 128 + signal.SIGINT
EXIT_TERMINATED = 128 + signal.SIGTERM
STOPPED = "stopped by {}: no output written (a sweep keeps the rows it stored; --resume goes on)"


def main(argv: list[str] | None = None) -> int:
    """Run the command line; the exit status: 0, 1 (a failure or a regression), 2 (bad input),
    130 or 143 (stopped by Ctrl-C or SIGTERM, with nothing half-written left behind)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    from springworm_sim.sim.stability import quiet_warnings

    quiet_warnings()
    try:
        with _sigterm_raises():
            args.func(args)
    except ParamError as exc:
        print(error_line(exc), file=sys.stderr)
        return EXIT_BAD_INPUT
    except (OSError, SimulationError) as exc:
        print(error_line(exc), file=sys.stderr)
        return 1
    except (BenchmarkFailed, SoakFailed):
        return 1
    except KeyboardInterrupt:
        print(error_line(STOPPED.format("Ctrl-C")), file=sys.stderr)
        return EXIT_INTERRUPTED
    except Stopped:
        print(error_line(STOPPED.format("SIGTERM")), file=sys.stderr)
        return EXIT_TERMINATED
    return 0
