"""``springworm mission``: the CRDM weld inspection on the reactor head; its metrics, video and
phase table."""

from __future__ import annotations

import argparse
import os
from pathlib import Path
from typing import TYPE_CHECKING

from springworm_sim.cli.common import (
    add_command,
    add_fault_option,
    add_param_options,
    add_quiet_option,
    add_seed_option,
    add_trajectory_outputs,
    check_choice,
    check_run,
    faults_from,
    optional_output,
    params_from,
    read_lines,
    trajectory_outputs,
    write_trajectory_outputs,
)
from springworm_sim.params import ParamError, Params

if TYPE_CHECKING:
    import numpy as np

    from springworm_sim.cli.common import Subparsers, Writer
    from springworm_sim.mission.route import Route
    from springworm_sim.mission.run import MissionParams, MissionRun
    from springworm_sim.runner.batch import Metrics
    from springworm_sim.scenes.rpv import RpvScene


def cmd_mission(args: argparse.Namespace) -> None:
    """Fly the weld inspection on the reactor head; write its metrics, video and phase table."""
    from springworm_sim.mission.run import MissionParams
    from springworm_sim.sim import metrics

    params = params_from(args)
    check_run(args)
    check_choice("--camera", args.camera, ("overview", "head"))
    check_choice("--scope", args.scope, ("full", "sortie"))
    if not 1 <= args.fps <= 60:
        raise ParamError(f"--fps {args.fps}: must be in [1, 60]")
    if not 0.1 <= args.speed <= 1000:
        raise ParamError(f"--speed {args.speed:g}: must be in [0.1, 1000]")
    if args.workers is not None and args.workers < 1:
        raise ParamError(f"--workers {args.workers}: must be >= 1")
    outputs = trajectory_outputs(args)
    report = optional_output(args.report, "--report", (".md",))
    if args.cracks < 0:
        raise ParamError(f"--cracks {args.cracks}: must be >= 0")
    faults = faults_from(args)
    spec = args.scene
    if args.cracks:  # placed by the mission's seed
        spec = _with_option(spec, f"cracks={args.cracks},crack_seed={args.seed}")
    mission = MissionParams(faults=faults)
    scene, plan, run = (_full if args.scope == "full" else _sortie)(args, spec, params, mission)
    result = _mission_result(args, params, plan, run)
    write_trajectory_outputs(
        outputs,
        result,
        lambda path: _mission_video(args, scene, run, path),
        lambda: metrics.phases(run.traj, scene.surface),
        _report_writers(scene, run, report) if report else (),
    )
    print(
        f"mission: completed {result['completed']}, {result['sorties']} sorties, top "
        f"{result['reached_top']}, returned {result['returned']}, entered {result['entered']}, "
        f"exited {result['exited']}, fell {result['fell']}, welds "
        f"{result['welds_inspected']}/{result['welds_total']} (covered "
        f"{result['welds_covered']}), cracks {result['cracks_found']}/{result['cracks_placed']}, "
        f"collisions {result['collisions']}, rim contacts {result['rim_contacts']}, "
        f"{result['sim_time_s']:.0f} s, real-time factor {result['real_time_factor']:.2f}"
    )


def _with_option(spec: str, options: str) -> str:
    """The scene spec with ``key=value,...`` options added."""
    return f"{spec}{',' if ':' in spec else ':'}{options}"


def _sortie(
    args: argparse.Namespace, spec: str, params: Params, mission: MissionParams
) -> tuple[RpvScene, Metrics, MissionRun]:
    """One sortie from the scene's start (``--scope sortie``): the planned route or
    ``--route``; the plan's part of the metrics, and the flown run."""
    from springworm_sim.mission.run import fly, reactor_scene
    from springworm_sim.scenes import build_scene

    scene = reactor_scene(build_scene(spec, params))
    route = _route(args.route, scene)
    run = fly(scene, route, mission, not args.quiet, args.seed)
    run.metrics["sorties"] = 1
    plan = {"route": args.route or "planned", "waypoints_mm": _mm(route.waypoints)}
    return scene, plan, run


def _full(
    args: argparse.Namespace, spec: str, params: Params, mission: MissionParams
) -> tuple[RpvScene, Metrics, MissionRun]:
    """The whole inspection (``--scope full``): in through the hole, every sortie the survey
    plans, and out; the plan's part of the metrics, and the sorties joined as one run."""
    import numpy as np

    from springworm_sim.mission.campaign import inspect_head

    if args.route:
        raise ParamError("--route: gives one sortie's route; use it with --scope sortie")
    workers = args.workers or os.cpu_count() or 1
    rounds = {} if args.revisits is None else {"revisits": args.revisits}
    done = inspect_head(
        spec, params, mission, progress=not args.quiet, seed=args.seed, workers=workers, **rounds
    )
    tours = [(p.port, tour) for p in done.plans for tour in p.tours]
    predicted = np.any([p.survey.predicted for p in done.plans], axis=0)
    plan = {
        "route": "survey",
        "sortie_ports": [n for n, _ in tours],
        "sortie_rounds": [p.round for p in done.plans for _ in p.tours],
        "sortie_waypoints_mm": [_mm(np.array([g.point for g in t.goals])) for _, t in tours],
        "sortie_estimated_s": [t.estimated_s for _, t in tours],
        "predicted_coverage": float(predicted.mean()),
    }
    return done.plans[0].scene, plan, done.campaign.joined


def _mm(points: np.ndarray) -> list[list[float]]:
    """Points (m) as mm, rounded to 0.1 mm, for the metrics JSON."""
    mm: list[list[float]] = (points * 1e3).round(1).tolist()
    return mm


def _route(path: str | None, scene: RpvScene) -> Route:
    """The mission's route: planned on the scene, or read from the ``--route`` file."""
    from springworm_sim.mission.route import plan_route, read_route

    if path is None:
        return plan_route(scene.vessel)
    if not path:
        raise ParamError("--route: needs a file name")
    lines = read_lines(path, "--route")
    try:
        return read_route(lines, scene.vessel)
    except ParamError as exc:
        raise ParamError(f"--route {path}: {exc}") from None


def _mission_result(
    args: argparse.Namespace, params: Params, plan: Metrics, run: MissionRun
) -> Metrics:
    """The mission's metrics JSON: what was asked, the plan and the commands sent, the grade."""
    import mujoco

    from springworm_sim.params import to_dict

    return {
        "scene": args.scene,
        "scope": args.scope,
        **plan,
        "commands": run.traj.info["commands"],
        **run.metrics,
        "mujoco_version": mujoco.__version__,
        "params": to_dict(params),
    }


def _report_writers(scene: RpvScene, run: MissionRun, report: Path) -> list[tuple[Path, Writer]]:
    """The Markdown report and, beside it, the head's map and the contact sheet."""
    from springworm_sim.mission import report as pages

    head_map, sheet = pages.report_files(report)
    return [
        (head_map, lambda tmp: pages.head_map(scene, run, tmp)),
        (sheet, lambda tmp: pages.contact_sheet(scene, run, tmp)),
        (report, lambda tmp: tmp.write_text(pages.report_markdown(scene, run, report))),
    ]


def _mission_video(args: argparse.Namespace, scene: RpvScene, run: MissionRun, path: Path) -> None:
    """The mission replayed from the head camera or the overview, the weld in view ringed."""
    from springworm_sim.mission.run import HEAD_CAMERA, OVERVIEW_CAMERA, render_mission

    camera = HEAD_CAMERA if args.camera == "head" else OVERVIEW_CAMERA
    render_mission(
        scene, run, path, camera, fps=args.fps, progress=not args.quiet, speed=args.speed
    )


def add_mission_command(sub: Subparsers) -> None:
    """The ``mission`` subcommand's options."""
    p = add_command(
        sub,
        "mission",
        "the CRDM weld inspection mission on the RPV head",
        "--metrics mission.json --video mission.mp4",
        "--scene rpv:start_deg=20 --camera head --metrics m.json --video head.mp4",
    )
    p.add_argument(
        "--scene",
        default="rpv",
        metavar="rpv[:key=value,...]",
        help="e.g. rpv:start_deg=20 (its options: 'springworm scenes')",
    )
    p.add_argument(
        "--route",
        metavar="FILE",
        help="waypoints by hand (polar_deg azimuth_deg a line) instead of the planned route",
    )
    p.add_argument(
        "--metrics", required=True, metavar="FILE.json", help="the mission's metrics and grade"
    )
    add_trajectory_outputs(p)
    p.add_argument(
        "--camera",
        default="overview",
        metavar="overview|head",
        help="the video's: overview (from above the head, lit) or head (the worm's, by its lamp)",
    )
    p.add_argument(
        "--fps",
        type=int,
        default=10,
        metavar="N",
        help="video frames per second of the video",
    )
    p.add_argument(
        "--speed",
        type=float,
        default=1.0,
        metavar="X",
        help="the video plays X times the mission's real pace (default 1; the whole "
        "inspection is about 4 simulated hours: --speed 60 shows it in 4 minutes)",
    )
    p.add_argument(
        "--report",
        metavar="FILE.md",
        help="an inspection report, with a map of the head by weld coverage (FILE.png) and the "
        "head camera's best view of each weld (FILE_welds.png) beside it",
    )
    p.add_argument(
        "--cracks",
        type=int,
        default=0,
        metavar="N",
        help="synthetic cracks on random welds, placed by --seed; the metrics say which the "
        "head camera imaged well enough to find",
    )
    p.add_argument(
        "--scope",
        default="full",
        metavar="full|sortie",
        help="full: the whole inspection, in through the hole and out, every sortie the survey "
        "plans to see every weld all round; sortie: one sortie from the scene's start, up to "
        "the top and back (the quick bench's) (default: full)",
    )
    p.add_argument(
        "--revisits",
        type=int,
        metavar="N",
        help="with --scope full: rounds of sorties planned, after the footage is reviewed, to "
        "the parts of rings not yet imaged (0 to 10; default: 2, mission.campaign.REVISITS)",
    )
    p.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="sorties flown at once, each in a process of its own (default: every core)",
    )
    add_seed_option(p)
    add_fault_option(p)
    add_quiet_option(p)
    add_param_options(p)
    p.set_defaults(func=cmd_mission)
