"""``springworm gaits``: every gait by name with its options (and their defaults), and the
remote-control commands that ``rollout --commands`` takes instead."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from springworm_sim.cli.common import add_command, listed

if TYPE_CHECKING:
    from springworm_sim.cli.common import Subparsers


def cmd_gaits(args: argparse.Namespace) -> None:
    """Print every gait with its options, then the remote-control commands."""
    del args
    print(gait_listing())


def gait_listing() -> str:
    """Each gait's name and its options as ``key=default [lo, hi]`` (or the choices), then the
    remote-control commands as ``control.remote`` documents them."""
    from springworm_sim.control import remote
    from springworm_sim.control.gaits import GAITS

    header = (
        "--gait NAME[:key=value,...]: lengths in m, angles (NAME_deg) in degrees; what each "
        "does: docs/locomotion.md"
    )
    lines = [listed(header, 2), ""]
    width = max(map(len, GAITS))
    for name, gait in GAITS.items():
        shown = [f"{key}={option.describe()}" for key, option in gait.options.items()]
        lines.append(f"{name:<{width}}  {'  '.join(shown) or '(no options)'}")
    table = [line for line in (remote.__doc__ or "").splitlines() if line.startswith("    ")]
    lines += ["", "remote control, rollout --commands FILE ('-': stdin), one command a line:"]
    return "\n".join(lines + table)


def add_gaits_command(sub: Subparsers) -> None:
    """The ``gaits`` subcommand (no options)."""
    p = add_command(sub, "gaits", "list the gaits, their options and the remote commands", "")
    p.set_defaults(func=cmd_gaits)
