"""``springworm render``: a picture of the worm in a scene, once it has settled (PNG).

The free camera looks at the worm's middle from a three-quarter view, a scene's own view where
that one would not show it (``VIEWS``); a dark scene is lit for the picture unless ``--dark``.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
from typing import TYPE_CHECKING

from springworm_sim.cli.common import (
    add_command,
    add_param_options,
    add_payload_option,
    output,
    params_from,
)
from springworm_sim.params import ParamError, parse_spec

if TYPE_CHECKING:
    import mujoco

    from springworm_sim.cli.common import Subparsers

MAX_SETTLE = 10.0  # s a picture's scene settles, at most
MIN_PIXELS = 16


@dataclasses.dataclass(frozen=True)
class View:
    """Where the free camera sees the worm's middle from."""

    distance: float = 0.36  # m
    azimuth: float = 140.0  # degrees
    elevation: float = -22.0  # degrees


VIEWS: dict[str, View] = {"rpv": View(distance=0.4, azimuth=0.0, elevation=-45.0)}
"""Scenes seen from their own view. On the reactor head the three-quarter view sits behind a
nozzle or the round wall: the camera looks down the corridor between two nozzle rows from the
pole's side, clear wherever the start is along it."""


def scene_view(scene: str, **given: float | None) -> View:
    """The camera of a picture of ``scene`` (``NAME[:key=value,...]``): its scene's view, with
    what is ``given`` (not ``None``) instead."""
    view = VIEWS.get(parse_spec(scene, "scene")[0], View())
    return dataclasses.replace(view, **{k: v for k, v in given.items() if v is not None})


def cmd_render(args: argparse.Namespace) -> None:
    """A picture of the worm in a scene, once it has settled (PNG)."""
    from springworm_sim.outputs import write_together
    from springworm_sim.runner.snapshot import snapshot
    from springworm_sim.scenes import build_scene
    from springworm_sim.sim.render import save_png

    params = params_from(args)
    out = output(args.out, "--out", (".png",))
    if not 0.0 <= args.settle <= MAX_SETTLE:
        raise ParamError(f"--settle {args.settle:g}: must be in [0, {MAX_SETTLE:g}] s")
    view = scene_view(
        args.scene, **{f.name: getattr(args, f.name) for f in dataclasses.fields(View)}
    )
    if not (math.isfinite(view.distance) and view.distance > 0):
        raise ParamError(f"--distance {view.distance:g}: must be > 0 m")
    scene = build_scene(args.scene, params, args.payload)
    model = scene.spec.compile()
    _check_image_size(args, model)
    image = snapshot(
        model,
        params,
        settle=args.settle,
        width=args.width,
        height=args.height,
        **dataclasses.asdict(view),
        label=f"render {args.scene}",
        dark=args.dark,
    )
    write_together([(out, lambda tmp: save_png(image, tmp))])
    print(out)


def _check_image_size(args: argparse.Namespace, model: mujoco.MjModel) -> None:
    """The picture's width and height, within what the model's offscreen buffer holds."""
    size = model.vis.global_.offwidth, model.vis.global_.offheight
    for option, value, most in (
        ("--width", args.width, size[0]),
        ("--height", args.height, size[1]),
    ):
        if not MIN_PIXELS <= value <= most:
            raise ParamError(f"{option} {value}: must be in [{MIN_PIXELS}, {most}] pixels")


def _view_help(field: str, unit: str) -> str:
    """An option of the camera's view, with its default and each scene's own."""
    own = "".join(f"; {name}: {getattr(view, field):g}" for name, view in VIEWS.items())
    return f"camera {field}, {unit} (default: {getattr(View(), field):g}{own})"


def add_render_command(sub: Subparsers) -> None:
    """The ``render`` subcommand's options."""
    p = add_command(
        sub,
        "render",
        "a picture of the worm in a scene, once it has settled (PNG)",
        "--scene wall --out wall.png",
        "--scene sphere --azimuth 120 --elevation -20 --distance 0.5 --out sphere.png",
        "--scene rpv --dark --out rpv_dark.png",
    )
    p.add_argument("--out", required=True, metavar="FILE.png", help="the picture (PNG)")
    p.add_argument(
        "--scene", default="flat", help="NAME[:key=value,...] (the scenes: 'springworm scenes')"
    )
    add_payload_option(p)
    p.add_argument("--width", type=int, default=960, metavar="PIXELS", help="picture width")
    p.add_argument("--height", type=int, default=720, metavar="PIXELS", help="picture height")
    for field, unit in (("distance", "m"), ("azimuth", "degrees"), ("elevation", "degrees")):
        p.add_argument(
            f"--{field}", type=float, metavar=unit[:3].upper(), help=_view_help(field, unit)
        )
    p.add_argument(
        "--settle", type=float, default=0.5, metavar="SECONDS", help="simulated before the picture"
    )
    p.add_argument(
        "--dark",
        action="store_true",
        help="no light added: a dark scene as it is (the rpv head: lit by the worm's lamp alone)",
    )
    add_param_options(p)
    p.set_defaults(func=cmd_render)
