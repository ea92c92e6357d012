"""``springworm scenes``: every scene by name, what it is, and its options with their defaults."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from springworm_sim.cli.common import add_command, listed

if TYPE_CHECKING:
    from springworm_sim.cli.common import Subparsers


def cmd_scenes(args: argparse.Namespace) -> None:
    """Print every scene with its options."""
    del args
    print(scene_listing())


def scene_listing() -> str:
    """Each scene's name and what it is, then its options as ``key=default``, as ``--scene``
    takes them (the registry's own names and defaults: ``scenes.SCENES``)."""
    from springworm_sim.scenes import (
        MAX_LENGTH,
        SCENES,
        SIGNED_OPTIONS,
        UPPER_BOUNDS,
        scene_options,
    )

    bounds = [f"{k} in [{lo:g}, {hi:g}]" for k, (lo, hi) in SIGNED_OPTIONS.items()]
    bounds += [f"{k} <= {hi:g}" for k, hi in UPPER_BOUNDS.items()]
    header = (
        "--scene NAME[:key=value,...]: lengths in m, angles (NAME_deg) in degrees; each > 0, "
        f"lengths <= {MAX_LENGTH:g} m, but {', '.join(bounds)}"
    )
    lines = [listed(header, 2), ""]
    width = max(map(len, SCENES))
    for name, builder in SCENES.items():
        options = " ".join(f"{k}={v:g}" for k, v in scene_options(name).items())
        lines += [
            listed(f"{name:<{width}}  {first_sentence(builder.__doc__ or '')}", width + 2),
            listed(options or "(no options)", width + 4, first=width + 4),
        ]
    return "\n".join(lines)


def first_sentence(doc: str) -> str:
    """A docstring's first sentence, on one line, without its reST markup."""
    paragraph = " ".join(doc.split("\n\n", 1)[0].split()).replace("``", "")
    return paragraph.split(". ", 1)[0].rstrip(".") + "."


def add_scenes_command(sub: Subparsers) -> None:
    """The ``scenes`` subcommand (no options)."""
    p = add_command(sub, "scenes", "list the scenes, their options and defaults", "")
    p.set_defaults(func=cmd_scenes)
