"""``springworm params``: the parameters printed or saved as TOML, or their Markdown table."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from springworm_sim.cli.common import add_command, add_param_options, output, params_from
from springworm_sim.params import ParamError, describe

if TYPE_CHECKING:
    from springworm_sim.cli.common import Subparsers


def cmd_params(args: argparse.Namespace) -> None:
    """Print the parameters as TOML, save them (``--out``), or print their table."""
    from springworm_sim.outputs import write_together
    from springworm_sim.params import save_params

    if args.markdown and (args.params is not None or args.overrides or args.segments):
        raise ParamError(
            "--markdown: the table of the defaults; --params, --set and --segments do not apply"
        )
    params = params_from(args)
    if args.markdown:
        print(parameter_table())
    elif args.out is not None:
        out = output(args.out, "--out", (".toml",))
        write_together([(out, lambda tmp: save_params(params, tmp))])
        print(out)
    else:
        import tomli_w

        from springworm_sim.params import to_dict

        print(tomli_w.dumps(to_dict(params)), end="")


def parameter_table() -> str:
    """Markdown table of every default parameter with its unit, source and reason."""
    rows = ["| parameter | value | unit | source | why |", "|---|---|---|---|---|"]
    for name, value, unit, source, why in describe():
        shown = f"{value:g}" if isinstance(value, float) else str(value)
        rows.append(f"| `{name}` | {shown} | {unit} | {source} | {why} |")
    return "\n".join(rows)


def add_params_command(sub: Subparsers) -> None:
    """The ``params`` subcommand's options."""
    p = add_command(
        sub,
        "params",
        "print or save the parameters (TOML), or their table",
        "--set contact.friction=0.8 --out mine.toml",
        "--markdown",
    )
    shown = p.add_mutually_exclusive_group()
    shown.add_argument(
        "--out", metavar="FILE.toml", help="save them to this file instead of printing them"
    )
    shown.add_argument(
        "--markdown", action="store_true", help="the parameter table (docs/parameters.md)"
    )
    add_param_options(p)
    p.set_defaults(func=cmd_params)
