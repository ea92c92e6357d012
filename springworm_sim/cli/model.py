"""``springworm model``: the MJCF of the robot and every scene, written into a folder."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from springworm_sim.cli.common import (
    add_command,
    add_param_options,
    add_payload_option,
    out_dir,
    params_from,
)

if TYPE_CHECKING:
    from springworm_sim.cli.common import Subparsers


def cmd_model(args: argparse.Namespace) -> None:
    """Write the MJCF of the robot and every scene, with the parameters beside them."""
    from springworm_sim.export import write_model_files
    from springworm_sim.outputs import output_dir

    params = params_from(args)
    out = out_dir(args.out)
    with output_dir(out, params) as scratch:
        written = write_model_files(params, scratch, args.payload)
    for path in written:
        print(out / path.name)


def add_model_command(sub: Subparsers) -> None:
    """The ``model`` subcommand's options."""
    p = add_command(
        sub,
        "model",
        "write the MJCF of the robot and every scene",
        "--out my_model --segments 8 --payload 0.5",
    )
    p.add_argument(
        "--out",
        required=True,
        metavar="DIR",
        help="folder for springworm.xml, a scene_NAME.xml for every scene and params.toml",
    )
    add_payload_option(p)
    add_param_options(p)
    p.set_defaults(func=cmd_model)
