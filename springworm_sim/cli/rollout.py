"""``springworm rollout``: a gait, or a command stream, run headless; its metrics, video and
phase table."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from springworm_sim.cli.common import (
    add_command,
    add_fault_option,
    add_param_options,
    add_payload_option,
    add_quiet_option,
    add_seed_option,
    add_trajectory_outputs,
    check_choice,
    check_run,
    faults_from,
    params_from,
    read_lines,
    trajectory_outputs,
    write_trajectory_outputs,
)
from springworm_sim.params import ParamError, Params

if TYPE_CHECKING:
    from springworm_sim.cli.common import Subparsers
    from springworm_sim.interfaces import Controller
    from springworm_sim.scenes import Scene
    from springworm_sim.sim.simulation import Trajectory

DEFAULT_GAIT = "forward"  # without --gait, --commands or a [gait] table in --params


def cmd_rollout(args: argparse.Namespace) -> None:
    """Run a gait (or a command stream) headless; write its metrics, video and phase table."""
    from springworm_sim.runner.batch import RolloutJob, run_rollout
    from springworm_sim.scenes import build_scene
    from springworm_sim.sim import metrics

    params = params_from(args)
    check_run(args)
    check_choice("--camera", args.camera, ("track", "head"))
    faults = faults_from(args)
    outputs = trajectory_outputs(args)
    scene = build_scene(args.scene, params, args.payload)
    controller, gait = _controller(args, params)
    job = RolloutJob(
        args.scene, gait, args.duration, args.payload, args.seed, params=params, faults=faults
    )
    run = run_rollout(job, scene, controller, progress=not args.quiet)
    traj, result = run.trajectory, run.metrics
    write_trajectory_outputs(
        outputs,
        result,
        lambda path: _rollout_video(args, scene, traj, path),
        lambda: metrics.phases(traj, scene.surface, controller.direction),
    )
    print(
        f"{args.scene} {gait}: {result['distance_mm']:.1f} mm, "
        f"{result['mean_speed_mm_s']:.2f} mm/s, heading {result['heading_change_deg']:+.1f} deg, "
        f"fell {result['fell']}, real-time factor {result['real_time_factor']:.2f}"
    )


def _rollout_video(args: argparse.Namespace, scene: Scene, traj: Trajectory, path: Path) -> None:
    """The rollout replayed by the tracking camera, or from the worm's head camera."""
    from springworm_sim import names
    from springworm_sim.sim.render import render_video

    camera = "track" if args.camera == "track" else names.HEAD_CAMERA
    model = scene.spec.compile()
    render_video(model, traj.time, traj.qpos, path, camera, progress=not args.quiet, workers=None)


def _controller(args: argparse.Namespace, params: Params) -> tuple[Controller, str]:
    """The rollout's controller and its name in the metrics: the gait, or the command stream
    (``remote:FILE``) read from its file or stdin."""
    from springworm_sim.control.gaits import build_gait
    from springworm_sim.control.remote import parse_commands
    from springworm_sim.params import load_gait

    if args.commands is None:
        gait = args.gait or (load_gait(args.params) if args.params else None) or DEFAULT_GAIT
        return build_gait(gait, params), gait
    if not args.commands:
        raise ParamError("--commands: needs a file name, or - for stdin")
    stream = sys.stdin if args.commands == "-" else read_lines(args.commands)
    try:
        return parse_commands(stream, params), f"remote:{args.commands}"
    except ParamError as exc:
        raise ParamError(f"--commands {args.commands}: {exc}") from None


def add_rollout_command(sub: Subparsers) -> None:
    """The ``rollout`` subcommand's options."""
    p = add_command(
        sub,
        "rollout",
        "run a gait headless, write metrics (and a video)",
        "--scene wall --payload 0.5 --duration 60 --metrics m.json --video m.mp4",
        "--scene pipe --gait turn:angle_deg=90 --metrics m.json --phases p.csv",
        "--commands moves.txt --metrics m.json",
    )
    p.add_argument(
        "--scene",
        default="flat",
        metavar="NAME[:key=value,...]",
        help="e.g. wall:start_height=0.3 (the scenes and their options: 'springworm scenes')",
    )
    drive = p.add_mutually_exclusive_group()
    drive.add_argument(
        "--gait",
        metavar="NAME[:key=value,...]",
        help=f"e.g. turn:angle_deg=90 (the gaits and their options: 'springworm gaits'); "
        f"default: the --params file's [gait] table (springworm optimize writes one), "
        f"else {DEFAULT_GAIT}",
    )
    drive.add_argument(
        "--commands",
        metavar="FILE",
        help="remote control: a command stream (one command a line, '-' for stdin) instead "
        "of --gait (the commands: 'springworm gaits')",
    )
    p.add_argument("--duration", type=float, default=45.0, metavar="SECONDS", help="simulated time")
    add_seed_option(p)
    add_fault_option(p)
    p.add_argument("--metrics", required=True, metavar="FILE.json", help="the run's metrics")
    add_trajectory_outputs(p)
    p.add_argument(
        "--camera",
        default="track",
        metavar="track|head",
        help="the video's: track (follows the worm) or head (the worm's inspection camera)",
    )
    add_quiet_option(p)
    add_payload_option(p)
    add_param_options(p)
    p.set_defaults(func=cmd_rollout)
