"""``springworm render``: a picture of the worm in a scene, once it has settled (PNG)."""

from __future__ import annotations

import argparse
import math
from typing import TYPE_CHECKING

from springworm_sim.cli.common import add_param_options, add_payload_option, output, params_from
from springworm_sim.params import ParamError

if TYPE_CHECKING:
    import mujoco

    from springworm_sim.cli.common import Subparsers

MAX_SETTLE = 10.0  # s a picture's scene settles, at most
MIN_PIXELS = 16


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
    if not (math.isfinite(args.distance) and args.distance > 0):
        raise ParamError(f"--distance {args.distance:g}: must be > 0 m")
    scene = build_scene(args.scene, params, args.payload)
    model = scene.spec.compile()
    _check_image_size(args, model)
    image = snapshot(
        model,
        params,
        settle=args.settle,
        width=args.width,
        height=args.height,
        distance=args.distance,
        azimuth=args.azimuth,
        elevation=args.elevation,
        label=f"render {args.scene}",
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


def add_render_command(sub: Subparsers) -> None:
    """The ``render`` subcommand's options."""
    p = sub.add_parser("render", help="a picture of the worm in a scene (PNG)")
    p.add_argument("--out", required=True, metavar="FILE.png")
    p.add_argument("--scene", default="flat")
    add_payload_option(p)
    p.add_argument("--width", type=int, default=960)
    p.add_argument("--height", type=int, default=720)
    p.add_argument("--distance", type=float, default=0.36, help="camera distance (m)")
    p.add_argument("--azimuth", type=float, default=140.0, help="degrees")
    p.add_argument("--elevation", type=float, default=-22.0, help="degrees")
    p.add_argument("--settle", type=float, default=0.5, help="seconds simulated first")
    add_param_options(p)
    p.set_defaults(func=cmd_render)
