"""What the subcommands share: the parser, the common options, and the checks before any work.

Every check here runs before anything is built, so that bad input answers at once (one line,
exit status 2) and leaves no output behind.
"""

from __future__ import annotations

import argparse
import textwrap
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn, TypeAlias

from springworm_sim.params import ParamError, Params, load_params, with_overrides

if TYPE_CHECKING:
    from springworm_sim.faults import Fault
    from springworm_sim.runner.batch import Metrics

PROG = "springworm"
EXIT_BAD_INPUT = 2
LISTING_WIDTH = 88  # characters a listing's line wraps at
MIN_DURATION, MAX_DURATION = 0.01, 1e5  # s: one recorded sample; a day and more
SCHEDULER_PROTOCOLS = ("tcp", "tls", "ucx", "ws", "wss")  # what a Dask scheduler listens on

Writer = Callable[[Path], None]


def error_line(message: object) -> str:
    """Every error the command reports, argparse's own included: one line, one prefix."""
    return f"{PROG}: error: {message}"


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter, argparse.RawDescriptionHelpFormatter):
    """Help that shows each option's default where it has one (not for a flag, an option left
    out by default or a repeatable one), and keeps the examples' lines as written."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        if action.default is None or action.default is False or action.default == []:
            return action.help
        return super()._get_help_string(action)


class Parser(argparse.ArgumentParser):
    """argparse that reports a usage error as one line (``error_line``, exit 2), not a usage
    block, and shows the options' defaults in its help."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, error_line(message) + "\n")


Subparsers: TypeAlias = "argparse._SubParsersAction[Parser]"
"""What each ``add_<command>_command`` adds its subcommand's parser to."""


def add_command(sub: Subparsers, name: str, summary: str, *examples: str) -> Parser:
    """A subcommand's parser: its one-line ``summary`` (listed by ``springworm --help`` and atop
    its own help) and, below its options, ``examples`` of it in use."""
    heading = "example:" if len(examples) == 1 else "examples:"
    lines = "".join(f"\n  {PROG} {name} {example}".rstrip() for example in examples)
    return sub.add_parser(
        name, help=summary, description=f"{PROG} {name}: {summary}", epilog=heading + lines
    )


def listed(text: str, indent: int, first: int = 0) -> str:
    """A listing's entry (``springworm scenes``, ``gaits``) wrapped at ``LISTING_WIDTH``, its
    first line indented by ``first`` spaces, the rest by ``indent``."""
    return textwrap.fill(
        text, LISTING_WIDTH, initial_indent=" " * first, subsequent_indent=" " * indent
    )


# Checking the options, before any work.


def output(value: str, option: str, suffixes: tuple[str, ...]) -> Path:
    """An output file named on the command line, checked before any work: its suffix, and
    that it can be written."""
    from springworm_sim.outputs import check_writable

    path = Path(value)
    if path.suffix.lower() not in suffixes:
        article = "an" if suffixes[0][1] in "aefhilmnorsx" else "a"  # as the letter is said
        raise ParamError(f"{option} {value}: expected {article} {' or '.join(suffixes)} file")
    check_writable(option, path)
    return path


def optional_output(value: str | None, option: str, suffixes: tuple[str, ...]) -> Path | None:
    """``output`` for an option that may be left out (``None`` then)."""
    return None if value is None else output(value, option, suffixes)


def trajectory_outputs(args: argparse.Namespace) -> dict[str, Path | None]:
    """The metrics JSON, the video and the phase table named on the command line, checked (their
    suffixes differ, so no two can name one file)."""
    return {
        "--metrics": output(args.metrics, "--metrics", (".json",)),
        "--video": optional_output(args.video, "--video", (".mp4", ".gif")),
        "--phases": optional_output(args.phases, "--phases", (".csv",)),
    }


def write_trajectory_outputs(
    paths: dict[str, Path | None],
    result: Metrics,
    video: Writer,
    phases: Callable[[], list[dict[str, Any]]],
    more: Sequence[tuple[Path, Writer]] = (),
) -> None:
    """The metrics JSON, with the video and the phase table where asked for, and ``more``
    (a report and its pictures): all of them or, if any fails, none."""
    from springworm_sim.outputs import write_csv, write_json, write_together
    from springworm_sim.sim.metrics import PHASE_COLUMNS

    writers: dict[str, Writer] = {
        "--metrics": lambda tmp: write_json(tmp, result),
        "--video": video,
        "--phases": lambda tmp: write_csv(tmp, phases(), PHASE_COLUMNS),
    }
    asked = [(path, writers[option]) for option, path in paths.items() if path]
    write_together([*asked, *more])


def check_run(args: argparse.Namespace) -> None:
    """The seed and, for a rollout, the duration: before anything is built."""
    if args.seed < 0:
        raise ParamError(f"--seed {args.seed}: must be an integer >= 0")
    duration = getattr(args, "duration", None)
    if duration is not None and not MIN_DURATION <= duration <= MAX_DURATION:
        raise ParamError(
            f"--duration {duration:g}: must be in [{MIN_DURATION:g}, {MAX_DURATION:g}] s"
        )


def check_choice(option: str, value: str, choices: Sequence[str]) -> None:
    """An option that takes one of a few words."""
    if value not in choices:
        raise ParamError(f"{option} {value}: expected {' or '.join(choices)}")


def params_from(args: argparse.Namespace) -> Params:
    """Parameters from the defaults, the file, then each override, in that order (and the
    payload, where the command takes one, checked with them: before any work)."""
    if getattr(args, "payload", None) is not None:
        from springworm_sim.robot.worm import check_payload

        check_payload(args.payload)
    if args.params == "":
        raise ParamError("--params: needs a file name")
    params = load_params(args.params) if args.params else Params()
    overrides = list(args.overrides)
    if args.segments is not None:
        overrides.append(f"backbone.segments={args.segments}")
    return with_overrides(params, overrides)


def out_dir(path: str) -> Path:
    """An output folder named on the command line, checked before any work."""
    from springworm_sim.outputs import PARAMS_FILE, check_writable

    if not path:
        raise ParamError("--out: needs a folder name")
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise ParamError(f"--out {path}: exists and is not a folder")
    check_writable("--out", out / PARAMS_FILE, shown=path)
    return out


def read_lines(path: str, option: str = "--commands") -> list[str]:
    """A text file named on the command line, as lines, or one clear error."""
    try:
        return Path(path).read_text().splitlines()
    except FileNotFoundError:
        raise ParamError(f"{option} {path}: file not found") from None
    except UnicodeDecodeError:
        raise ParamError(f"{option} {path}: not a text file (UTF-8)") from None
    except OSError as exc:
        raise ParamError(f"{option} {path}: cannot be read ({exc.strerror or exc})") from None


# The options more than one subcommand takes.


def add_param_options(parser: argparse.ArgumentParser) -> None:
    """--params, --set and --segments: the parameters a command runs with."""
    parser.add_argument(
        "--params",
        metavar="FILE",
        help="TOML parameter file, any subset of the parameters (see 'springworm params')",
    )
    parser.add_argument(
        "--set",
        metavar="GROUP.FIELD=VALUE",
        action="append",
        default=[],
        dest="overrides",
        help="override one parameter; repeatable",
    )
    parser.add_argument(
        "--segments",
        type=int,
        metavar="N",
        help="backbone segments (same as --set backbone.segments=N)",
    )


def add_payload_option(parser: argparse.ArgumentParser) -> None:
    """--payload: a steel block on the spring."""
    parser.add_argument(
        "--payload",
        type=float,
        default=0.0,
        metavar="KG",
        help="a steel block of this mass strapped on top of the middle of the spring",
    )


def add_fault_option(parser: argparse.ArgumentParser) -> None:
    """--fault: a robot fault the run flies with (repeatable)."""
    parser.add_argument(
        "--fault",
        action="append",
        default=[],
        metavar="KIND[:key=value,...]",
        help="a robot fault, e.g. dead-magnet:claw=head,index=2 (repeatable; the faults and "
        "their options: 'springworm faults'); the fault supervisor then watches the run",
    )


def faults_from(args: argparse.Namespace) -> tuple[Fault, ...]:
    """The ``--fault`` options, parsed and checked (one clear error otherwise)."""
    from springworm_sim.faults import parse_faults

    return parse_faults(args.fault)


def add_seed_option(parser: argparse.ArgumentParser) -> None:
    """--seed: where exactly the worm starts."""
    parser.add_argument(
        "--seed",
        type=int,
        default=0,
        metavar="N",
        help="0: the worm as placed; any other seed moves its start by up to 0.5 mm and "
        "0.5 degrees, as a person placing it would",
    )


def add_scheduler_option(parser: argparse.ArgumentParser) -> None:
    """--scheduler: run on an existing Dask cluster instead of a local one."""
    parser.add_argument(
        "--scheduler",
        metavar="tcp://HOST:PORT",
        help="the scheduler of a running Dask cluster to run on (default: a local cluster "
        "on this machine's cores)",
    )


def add_workers_option(parser: argparse.ArgumentParser) -> None:
    """--workers: the local cluster's size (``check_engine`` checks it)."""
    parser.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="local cluster's worker processes (default: every core)",
    )


def check_engine(args: argparse.Namespace) -> None:
    """--scheduler and --workers, as ``add_scheduler_option`` and ``add_workers_option`` add
    them."""
    check_scheduler(args.scheduler)
    if args.workers is not None and args.workers < 1:
        raise ParamError(f"--workers {args.workers}: must be >= 1")


def check_scheduler(address: str | None) -> None:
    """A scheduler's address names a protocol, a host and a port."""
    if address is None:
        return
    protocol, sep, where = address.partition("://")
    host, colon, port = where.rpartition(":")
    if not (sep and protocol in SCHEDULER_PROTOCOLS and colon and host and port.isdigit()):
        raise ParamError(
            f"--scheduler {address}: expected PROTOCOL://HOST:PORT, e.g. tcp://127.0.0.1:8786 "
            f"(protocols: {', '.join(SCHEDULER_PROTOCOLS)})"
        )


def add_quiet_option(parser: argparse.ArgumentParser) -> None:
    """--quiet: no progress bar."""
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def add_trajectory_outputs(parser: argparse.ArgumentParser) -> None:
    """--video and --phases, beside a run's metrics."""
    parser.add_argument("--video", metavar="FILE.mp4", help="rendered afterwards (.mp4 or .gif)")
    parser.add_argument(
        "--phases",
        metavar="FILE.csv",
        help="one row per gait phase: the "
        "holding claw, each claw's advance, slip, heading and seated magnets",
    )
