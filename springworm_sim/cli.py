"""The ``springworm`` command: parse, call, report. Bad input is one line and exit status 2."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import NoReturn

from springworm_sim.params import (
    ParamError,
    Params,
    SimulationError,
    describe,
    load_params,
    with_overrides,
)

EXIT_BAD_INPUT = 2


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error as one line (and exit 2), not a usage block."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message}\n")


def _add_param_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--params", metavar="FILE", help="TOML parameter file (see 'params')")
    parser.add_argument("--set", metavar="GROUP.FIELD=VALUE", action="append", default=[],
                        dest="overrides", help="override one parameter; repeatable")
    parser.add_argument("--segments", type=int, metavar="N",
                        help="backbone segments (same as --set backbone.segments=N)")


def _add_payload_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--payload", type=float, default=0.0, metavar="KG",
                        help="a steel block of this mass strapped on top of the middle of the "
                             "spring")


def _add_trajectory_outputs(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--video", metavar="FILE.mp4", help="rendered afterwards (.mp4 or .gif)")
    parser.add_argument("--phases", metavar="FILE.csv", help="one row per gait phase: the "
                        "holding claw, each claw's advance, slip, heading and seated magnets")


def _check_trajectory_outputs(args: argparse.Namespace) -> None:
    if args.video and Path(args.video).suffix.lower() not in (".mp4", ".gif"):
        raise ParamError(f"--video {args.video}: expected an .mp4 or .gif file")
    if args.phases and Path(args.phases).suffix.lower() != ".csv":
        raise ParamError(f"--phases {args.phases}: expected a .csv file")


def _trajectory_outputs(args: argparse.Namespace, video: Callable[[], None],
                        phases: Callable[[], list[dict]]) -> Callable[[], None]:
    """What is written before the metrics JSON appears: the video and the phase table, as
    asked for on the command line."""
    from springworm_sim.outputs import write_csv
    from springworm_sim.sim.metrics import PHASE_COLUMNS

    def write() -> None:
        if args.video:
            video()
        if args.phases:
            write_csv(Path(args.phases), phases(), PHASE_COLUMNS)

    return write


def _params(args: argparse.Namespace) -> Params:
    """Parameters from the defaults, the file, then each override, in that order."""
    params = load_params(args.params) if args.params else Params()
    overrides = list(args.overrides)
    if args.segments is not None:
        overrides.append(f"backbone.segments={args.segments}")
    return with_overrides(params, overrides)


def _out_dir(path: str) -> Path:
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise ParamError(f"--out {path}: exists and is not a folder")
    return out


def cmd_model(args: argparse.Namespace) -> None:
    from springworm_sim.export import write_model_files
    from springworm_sim.outputs import output_dir

    params = _params(args)
    out = _out_dir(args.out)
    with output_dir(out, params) as scratch:
        written = write_model_files(params, scratch, args.payload)
    for path in written:
        print(out / path.name)


def cmd_validate(args: argparse.Namespace) -> None:
    from springworm_sim.outputs import output_dir
    from springworm_sim.validate import checks, run_validation

    params = _params(args)
    out = _out_dir(args.out)
    start = time.perf_counter()
    with output_dir(out, params) as scratch:
        summary = run_validation(params, scratch, progress=not args.quiet)
    results = checks(summary)
    width = max(len(c.figure) for c in results)
    for c in results:
        verdict = "pass" if c.passed else ("FAIL (physical limit)" if c.known_limit else "FAIL")
        print(f"{c.figure:<{width}}  {c.value:10.4g}  {c.threshold:<10}  {verdict}")
    failed = sum(not c.passed for c in results)
    print(f"checks: {len(results) - failed} pass, {failed} fail "
          f"({time.perf_counter() - start:.0f} s); report: {out / 'validation_report.md'}")


def cmd_rollout(args: argparse.Namespace) -> None:
    import mujoco

    from springworm_sim.control.gaits import build_gait
    from springworm_sim.params import to_dict
    from springworm_sim.scenes import build_scene
    from springworm_sim.sim import metrics
    from springworm_sim.sim.render import render_video
    from springworm_sim.sim.rollout import rollout

    params = _params(args)
    if not args.duration > 0:
        raise ParamError(f"--duration {args.duration:g}: must be > 0 s")
    _check_trajectory_outputs(args)
    scene = build_scene(args.scene, params, args.payload)
    if args.commands:
        from springworm_sim.control.remote import parse_commands

        stream = sys.stdin if args.commands == "-" else _read_lines(args.commands)
        controller = parse_commands(stream, params)
        args.gait = f"remote:{args.commands}"
    else:
        controller = build_gait(args.gait, params)
    if args.camera not in ("track", "head"):
        raise ParamError(f"--camera {args.camera}: expected track or head")
    traj = rollout(scene, controller, args.duration, progress=not args.quiet, seed=args.seed)
    result = {"scene": args.scene, "gait": args.gait, "seed": args.seed,
              **metrics.summarise(traj, scene.surface, controller.direction, scene.crossing),
              "payload_kg": args.payload, "mujoco_version": mujoco.__version__,
              "params": to_dict(params)}
    def video() -> None:
        camera = "track" if args.camera == "track" else "worm/head_camera"
        render_video(scene.spec.compile(), traj.time, traj.qpos, args.video, camera,
                     progress=not args.quiet)

    _write_atomic(Path(args.metrics), result, _trajectory_outputs(
        args, video, lambda: metrics.phases(traj, scene.surface, controller.direction)))
    print(f"{args.scene} {args.gait}: {result['distance_mm']:.1f} mm, "
          f"{result['mean_speed_mm_s']:.2f} mm/s, heading {result['heading_change_deg']:+.1f} deg, "
          f"fell {result['fell']}, real-time factor {result['real_time_factor']:.2f}")


def cmd_mission(args: argparse.Namespace) -> None:
    import mujoco

    from springworm_sim.mission.route import plan_route, read_route
    from springworm_sim.mission.run import HEAD_CAMERA, grade, run_mission, weld_marker
    from springworm_sim.params import to_dict
    from springworm_sim.scenes import build_scene
    from springworm_sim.sim import metrics
    from springworm_sim.sim.render import render_video

    params = _params(args)
    _check_trajectory_outputs(args)
    if args.camera not in ("overview", "head"):
        raise ParamError(f"--camera {args.camera}: expected overview or head")
    if not 1 <= args.fps <= 60:
        raise ParamError(f"--fps {args.fps}: must be in [1, 60]")
    scene = build_scene(args.scene, params)
    if scene.vessel is None:
        raise ParamError(f"--scene {args.scene}: the mission runs on the rpv scene")
    route = (read_route(_read_lines(args.route, "--route"), scene.vessel) if args.route
             else plan_route(scene.vessel))
    traj, views = run_mission(scene, route, progress=not args.quiet, seed=args.seed)
    result, _ = grade(scene, route, traj, views)
    result = {"scene": args.scene, "route": args.route or "planned",
              "waypoints_mm": (route.waypoints * 1e3).round(1).tolist(),
              "commands": traj.info["commands"], **result,
              "mujoco_version": mujoco.__version__, "params": to_dict(params)}

    def video() -> None:
        model = scene.spec.compile()
        camera = HEAD_CAMERA if args.camera == "head" else "overview"
        if args.camera == "overview":
            # The vessel is dark; the overview is a viewer's aid, lit by a render-only headlight.
            model.vis.headlight.ambient[:] = 0.35
            model.vis.headlight.diffuse[:] = 0.6
        render_video(model, traj.time, traj.qpos, args.video, camera, fps=args.fps,
                     progress=not args.quiet, decorate=weld_marker(scene, views))

    _write_atomic(Path(args.metrics), result, _trajectory_outputs(
        args, video, lambda: metrics.phases(traj, scene.surface)))
    print(f"mission: completed {result['completed']}, top {result['reached_top']}, returned "
          f"{result['returned']} ({result['return_error_mm']:.0f} mm), fell {result['fell']}, "
          f"welds {result['welds_inspected']}/{result['welds_total']}, collisions "
          f"{result['collisions']}, {result['sim_time_s']:.0f} s, real-time factor "
          f"{result['real_time_factor']:.2f}")


def _read_lines(path: str, option: str = "--commands") -> list[str]:
    try:
        return Path(path).read_text().splitlines()
    except FileNotFoundError:
        raise ParamError(f"{option} {path}: file not found") from None


def cmd_render(args: argparse.Namespace) -> None:
    import mujoco
    import numpy as np

    from springworm_sim.scenes import build_scene
    from springworm_sim.sim.render import render_frame, save_png, tracking_camera
    from springworm_sim.sim.rollout import Plant

    params = _params(args)
    out = Path(args.out)
    if out.suffix.lower() != ".png":
        raise ParamError(f"--out {args.out}: expected a .png file")
    scene = build_scene(args.scene, params, args.payload)
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    plant = Plant(model, params)
    mujoco.mj_forward(model, data)
    while data.time < args.settle:  # both claws holding, as the robot is placed
        plant.sense(data)
        plant.apply(data, np.zeros(4), True, True)
        mujoco.mj_step(model, data)
    camera = tracking_camera(model, data, args.distance, args.azimuth, args.elevation)
    image = render_frame(model, data, args.width, args.height, camera)
    out.parent.mkdir(parents=True, exist_ok=True)
    save_png(image, out)
    print(out)


def cmd_bench(args: argparse.Namespace) -> None:
    from springworm_sim import benchmarks

    params = _params(args)
    json_path = Path(args.json)
    if args.report and Path(args.report).suffix.lower() != ".md":
        raise ParamError(f"--report {args.report}: expected a .md file")
    if args.workers is not None and args.workers < 1:
        raise ParamError(f"--workers {args.workers}: must be >= 1")
    if args.perf:
        from springworm_sim import perf

        if args.only or args.report or args.seeds != 1:
            raise ParamError("--perf: measures the flat crawl; --only, --report and --seeds do "
                             "not apply")
        result = {"perf": perf.measure(params, 25.0 if args.quick else 45.0)}
        _write_atomic(json_path, result)
        print(perf.table(result["perf"]))
        return
    scenarios = benchmarks.select(args.only)
    suite = benchmarks.run_suite(scenarios, args.quick, params, args.workers,
                                 progress=not args.quiet, seeds=args.seeds)
    _write_atomic(json_path, suite)
    if args.report:
        from springworm_sim.plots import benchmark_figures

        report = Path(args.report)
        plot = report.with_suffix(".png")
        benchmark_figures(suite, plot)
        report.write_text(benchmarks.report(suite, plot.name))
    print(benchmarks.table(suite))
    failed = [r["name"] for r in suite["scenarios"] if not r["passed"]]
    known = [r["name"] for r in suite["scenarios"] if "known_failure" in r and not r["passed"]]
    print(f"{len(scenarios) - len(failed)}/{len(scenarios)} scenarios pass "
          f"({suite['wall_time_s']:.0f} s)"
          + (f"; known failures: {', '.join(known)}" if known else "")
          + (f"; REGRESSIONS: {', '.join(suite['regressions'])}" if suite["regressions"] else ""))
    if suite["regressions"]:
        raise BenchmarkFailed


class BenchmarkFailed(Exception):
    """A scenario failed that the registry does not name as a known failure, or a known failure
    passed: exit status 1, after the table is printed."""


def _write_atomic(path: Path, data: object, then: Callable[[], None] | None = None) -> None:
    """Write JSON through a temporary file, and ``then`` (a video, a phase table) before the
    JSON appears: a failed run leaves no half-written output."""
    from springworm_sim.outputs import write_json

    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    write_json(tmp, data)
    try:
        if then is not None:
            then()
        tmp.replace(path)
    finally:
        tmp.unlink(missing_ok=True)


def cmd_params(args: argparse.Namespace) -> None:
    from springworm_sim.params import save_params

    params = _params(args)
    if args.markdown:
        print(parameter_table())
    elif args.out:
        save_params(params, args.out)
        print(args.out)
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


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="springworm", description="SpringWorm simulation in MuJoCo")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("model", help="write the MJCF of the robot and every scene")
    p.add_argument("--out", required=True, metavar="DIR")
    _add_payload_option(p)
    _add_param_options(p)
    p.set_defaults(func=cmd_model)

    p = sub.add_parser("validate", help="the article's bench test: theory against simulation")
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_param_options(p)
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("rollout", help="run a gait headless, write metrics (and a video)")
    p.add_argument("--scene", default="flat", help="NAME[:key=value,...], e.g. wall")
    drive = p.add_mutually_exclusive_group()
    drive.add_argument("--gait", default="forward",
                       help="NAME[:key=value,...], e.g. turn:angle_deg=90")
    drive.add_argument("--commands", metavar="FILE", help="remote control: a command stream "
                       "(one command a line, '-' for stdin) instead of --gait")
    p.add_argument("--duration", type=float, default=45.0, metavar="SECONDS")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--metrics", required=True, metavar="FILE.json")
    _add_trajectory_outputs(p)
    p.add_argument("--camera", default="track", help="track (follows the worm) or head")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_payload_option(p)
    _add_param_options(p)
    p.set_defaults(func=cmd_rollout)

    p = sub.add_parser("mission", help="the CRDM weld inspection mission on the RPV head")
    p.add_argument("--scene", default="rpv", help="rpv[:key=value,...], e.g. rpv:start_deg=20")
    p.add_argument("--route", metavar="FILE", help="waypoints by hand (polar_deg azimuth_deg "
                   "a line) instead of the planned route")
    p.add_argument("--metrics", required=True, metavar="FILE.json")
    _add_trajectory_outputs(p)
    p.add_argument("--camera", default="overview", help="overview or head")
    p.add_argument("--fps", type=int, default=10, help="video frames per simulated second "
                   "(the video plays at the mission's real pace)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_param_options(p)
    p.set_defaults(func=cmd_mission)

    p = sub.add_parser("render", help="a picture of the worm in a scene (PNG)")
    p.add_argument("--out", required=True, metavar="FILE.png")
    p.add_argument("--scene", default="flat")
    _add_payload_option(p)
    p.add_argument("--width", type=int, default=960)
    p.add_argument("--height", type=int, default=720)
    p.add_argument("--distance", type=float, default=0.36, help="camera distance (m)")
    p.add_argument("--azimuth", type=float, default=140.0, help="degrees")
    p.add_argument("--elevation", type=float, default=-22.0, help="degrees")
    p.add_argument("--settle", type=float, default=0.5, help="seconds simulated first")
    _add_param_options(p)
    p.set_defaults(func=cmd_render)

    p = sub.add_parser("bench", help="the locomotion benchmark suite (or --perf: speed)")
    p.add_argument("--json", required=True, metavar="FILE.json")
    p.add_argument("--report", metavar="FILE.md", help="Markdown report, with a plot beside it")
    p.add_argument("--quick", action="store_true", help="shorter runs where they still mean it")
    p.add_argument("--only", metavar="NAME,...", help="run only these scenarios")
    p.add_argument("--seeds", type=int, default=1, metavar="N",
                   help="run each scenario under seeds 0..N-1; it passes only under all")
    p.add_argument("--perf", action="store_true",
                   help="measure speed instead (flat crawl), with a profile of the step")
    p.add_argument("--workers", type=int, help="parallel processes (default: every core)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_param_options(p)
    p.set_defaults(func=cmd_bench)

    p = sub.add_parser("params", help="print or save the parameters (TOML), or their table")
    p.add_argument("--out", metavar="FILE.toml")
    p.add_argument("--markdown", action="store_true", help="the README's parameter table")
    _add_param_options(p)
    p.set_defaults(func=cmd_params)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    import mujoco

    # Divergence is reported as one line (SimulationError); keep MuJoCo from also printing it
    # and writing MUJOCO_LOG.TXT into the working folder.
    mujoco.set_mju_user_warning(lambda message: None)
    try:
        args.func(args)
    except ParamError as exc:
        print(f"springworm: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except (OSError, SimulationError) as exc:
        print(f"springworm: error: {exc}", file=sys.stderr)
        return 1
    except BenchmarkFailed:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
