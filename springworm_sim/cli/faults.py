"""``springworm faults``: every robot fault ``--fault`` takes, what it is, its options (with
their defaults and ranges) and what the robot can sense of it."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from springworm_sim.cli.common import add_command, listed

if TYPE_CHECKING:
    from springworm_sim.cli.common import Subparsers


def cmd_faults(args: argparse.Namespace) -> None:
    """Print every fault with its meaning, options and what the robot senses of it."""
    del args
    print(fault_listing())


def fault_listing() -> str:
    """Each fault's name and meaning, its options as ``key=default [lo, hi]`` (or the choices)
    and, where the robot can sense it, how."""
    from springworm_sim.faults import FAULTS

    header = (
        "--fault KIND[:key=value,...] (repeatable) on rollout and mission, faults= on the "
        "environments; SI units, or the unit in the name; magnets 0-4, cables 1-4; times are "
        "s of simulated time from the start: docs/robustness.md"
    )
    lines = [listed(header, 2)]
    for name, kind in FAULTS.items():
        lines += ["", listed(f"{name}: {kind.meaning}", 2)]
        for key, option in kind.options.items():
            meaning = f"  {option.meaning}" if option.meaning else ""
            lines.append(f"    {key}={option.describe()}{meaning}")
        sensed = f"sensed: {kind.sensed}" if kind.sensed else "sensed: not by the robot"
        lines.append(listed(sensed, 4, 4))
    return "\n".join(lines)


def add_faults_command(sub: Subparsers) -> None:
    """The ``faults`` subcommand (no options)."""
    p = add_command(sub, "faults", "list the robot faults --fault injects, and their options", "")
    p.set_defaults(func=cmd_faults)
