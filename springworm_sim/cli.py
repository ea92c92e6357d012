"""The ``springworm`` command: parse, call, report. Bad input is one line and exit status 2."""

from __future__ import annotations

import argparse
import math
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
MIN_DURATION, MAX_DURATION = 0.01, 1e5  # s: one recorded sample; a day and more
MAX_SETTLE = 10.0  # s a picture's scene settles, at most
MIN_PIXELS = 16


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error as one line (and exit 2), not a usage block."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message}\n")


def _add_param_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--params", metavar="FILE", help="TOML parameter file (see 'params')")
    parser.add_argument(
        "--set",
        metavar="GROUP.FIELD=VALUE",
        action="append",
        default=[],
        dest="overrides",
        help="override one parameter; repeatable",
    )
    parser.add_argument(
        "--segments",
        type=int,
        metavar="N",
        help="backbone segments (same as --set backbone.segments=N)",
    )


def _add_payload_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--payload",
        type=float,
        default=0.0,
        metavar="KG",
        help="a steel block of this mass strapped on top of the middle of the spring",
    )


def _add_trajectory_outputs(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--video", metavar="FILE.mp4", help="rendered afterwards (.mp4 or .gif)")
    parser.add_argument(
        "--phases",
        metavar="FILE.csv",
        help="one row per gait phase: the "
        "holding claw, each claw's advance, slip, heading and seated magnets",
    )


def _output(value: str | None, option: str, suffixes: tuple[str, ...]) -> Path | None:
    """An output file named on the command line, checked before any work: its suffix, and
    that it can be written (``None`` when the option was not given)."""
    from springworm_sim.outputs import check_writable

    if value is None:
        return None
    path = Path(value)
    if path.suffix.lower() not in suffixes:
        article = "an" if suffixes[0][1] in "aefhilmnorsx" else "a"  # as the letter is said
        raise ParamError(f"{option} {value}: expected {article} {' or '.join(suffixes)} file")
    check_writable(option, path)
    return path


def _trajectory_outputs(args: argparse.Namespace) -> dict[str, Path | None]:
    """The metrics JSON, the video and the phase table named on the command line, checked (their
    suffixes differ, so no two can name one file)."""
    return {
        "--metrics": _output(args.metrics, "--metrics", (".json",)),
        "--video": _output(args.video, "--video", (".mp4", ".gif")),
        "--phases": _output(args.phases, "--phases", (".csv",)),
    }


def _write_trajectory_outputs(
    paths: dict[str, Path | None],
    result: dict,
    video: Callable[[Path], None],
    phases: Callable[[], list[dict]],
) -> None:
    """The metrics JSON, with the video and the phase table where asked for: all of them or,
    if any fails, none."""
    from springworm_sim.outputs import write_csv, write_json, write_together
    from springworm_sim.sim.metrics import PHASE_COLUMNS

    writers: dict[str, Callable[[Path], None]] = {
        "--metrics": lambda tmp: write_json(tmp, result),
        "--video": video,
        "--phases": lambda tmp: write_csv(tmp, phases(), PHASE_COLUMNS),
    }
    write_together([(path, writers[option]) for option, path in paths.items() if path])


def _check_run(args: argparse.Namespace) -> None:
    """The seed and, for a rollout, the duration: before anything is built."""
    if args.seed < 0:
        raise ParamError(f"--seed {args.seed}: must be an integer >= 0")
    duration = getattr(args, "duration", None)
    if duration is not None and not MIN_DURATION <= duration <= MAX_DURATION:
        raise ParamError(
            f"--duration {duration:g}: must be in [{MIN_DURATION:g}, {MAX_DURATION:g}] s"
        )


def _params(args: argparse.Namespace) -> Params:
    """Parameters from the defaults, the file, then each override, in that order (and the
    payload, where the command takes one, checked with them: before any work)."""
    if getattr(args, "payload", None) is not None:
        from springworm_sim.robot.worm import check_payload

        check_payload(args.payload)
    if args.params == "":
        raise ParamError("--params: needs a file name")
    params = load_params(args.params) if args.params else Params()
    overrides = list(args.overrides)
    if args.segments is not None:
        overrides.append(f"backbone.segments={args.segments}")
    return with_overrides(params, overrides)


def _out_dir(path: str) -> Path:
    """An output folder named on the command line, checked before any work."""
    from springworm_sim.outputs import PARAMS_FILE, check_writable

    if not path:
        raise ParamError("--out: needs a folder name")
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise ParamError(f"--out {path}: exists and is not a folder")
    check_writable("--out", out / PARAMS_FILE, shown=path)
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
    print(
        f"checks: {len(results) - failed} pass, {failed} fail "
        f"({time.perf_counter() - start:.0f} s); report: {out / 'validation_report.md'}"
    )


def cmd_rollout(args: argparse.Namespace) -> None:
    import mujoco

    from springworm_sim.control.gaits import build_gait
    from springworm_sim.params import to_dict
    from springworm_sim.runner.rollout import rollout
    from springworm_sim.scenes import build_scene
    from springworm_sim.sim import metrics
    from springworm_sim.sim.render import render_video

    params = _params(args)
    _check_run(args)
    if args.camera not in ("track", "head"):
        raise ParamError(f"--camera {args.camera}: expected track or head")
    outputs = _trajectory_outputs(args)
    scene = build_scene(args.scene, params, args.payload)
    if args.commands is not None:
        from springworm_sim.control.remote import parse_commands

        if not args.commands:
            raise ParamError("--commands: needs a file name, or - for stdin")
        stream = sys.stdin if args.commands == "-" else _read_lines(args.commands)
        try:
            controller = parse_commands(stream, params)
        except ParamError as exc:
            raise ParamError(f"--commands {args.commands}: {exc}") from None
        args.gait = f"remote:{args.commands}"
    else:
        controller = build_gait(args.gait, params)
    traj = rollout(scene, controller, args.duration, progress=not args.quiet, seed=args.seed)
    result = {
        "scene": args.scene,
        "gait": args.gait,
        "seed": args.seed,
        **metrics.summarise(traj, scene.surface, controller.direction, scene.crossing),
        "payload_kg": args.payload,
        "mujoco_version": mujoco.__version__,
        "params": to_dict(params),
    }

    def video(path: Path) -> None:
        camera = "track" if args.camera == "track" else "worm/head_camera"
        render_video(
            scene.spec.compile(), traj.time, traj.qpos, path, camera, progress=not args.quiet
        )

    _write_trajectory_outputs(
        outputs, result, video, lambda: metrics.phases(traj, scene.surface, controller.direction)
    )
    print(
        f"{args.scene} {args.gait}: {result['distance_mm']:.1f} mm, "
        f"{result['mean_speed_mm_s']:.2f} mm/s, heading {result['heading_change_deg']:+.1f} deg, "
        f"fell {result['fell']}, real-time factor {result['real_time_factor']:.2f}"
    )


def cmd_mission(args: argparse.Namespace) -> None:
    import mujoco

    from springworm_sim.mission.route import plan_route, read_route
    from springworm_sim.mission.run import (
        HEAD_CAMERA,
        grade,
        reactor_scene,
        run_mission,
        weld_marker,
    )
    from springworm_sim.params import to_dict
    from springworm_sim.scenes import build_scene
    from springworm_sim.sim import metrics
    from springworm_sim.sim.render import render_video

    params = _params(args)
    _check_run(args)
    if args.camera not in ("overview", "head"):
        raise ParamError(f"--camera {args.camera}: expected overview or head")
    if not 1 <= args.fps <= 60:
        raise ParamError(f"--fps {args.fps}: must be in [1, 60]")
    outputs = _trajectory_outputs(args)
    scene = reactor_scene(build_scene(args.scene, params))
    if args.route is None:
        route = plan_route(scene.vessel)
    elif not args.route:
        raise ParamError("--route: needs a file name")
    else:
        lines = _read_lines(args.route, "--route")
        try:
            route = read_route(lines, scene.vessel)
        except ParamError as exc:
            raise ParamError(f"--route {args.route}: {exc}") from None
    traj, views = run_mission(scene, route, progress=not args.quiet, seed=args.seed)
    result, _ = grade(scene, route, traj, views)
    result = {
        "scene": args.scene,
        "route": args.route or "planned",
        "waypoints_mm": (route.waypoints * 1e3).round(1).tolist(),
        "commands": traj.info["commands"],
        **result,
        "mujoco_version": mujoco.__version__,
        "params": to_dict(params),
    }

    def video(path: Path) -> None:
        model = scene.spec.compile()
        camera = HEAD_CAMERA if args.camera == "head" else "overview"
        if args.camera == "overview":
            # The vessel is dark; the overview is a viewer's aid, lit by a render-only headlight.
            model.vis.headlight.ambient[:] = 0.35
            model.vis.headlight.diffuse[:] = 0.6
        render_video(
            model,
            traj.time,
            traj.qpos,
            path,
            camera,
            fps=args.fps,
            progress=not args.quiet,
            decorate=weld_marker(scene, views),
        )

    _write_trajectory_outputs(outputs, result, video, lambda: metrics.phases(traj, scene.surface))
    print(
        f"mission: completed {result['completed']}, top {result['reached_top']}, returned "
        f"{result['returned']} ({result['return_error_mm']:.0f} mm), fell {result['fell']}, "
        f"welds {result['welds_inspected']}/{result['welds_total']}, collisions "
        f"{result['collisions']}, {result['sim_time_s']:.0f} s, real-time factor "
        f"{result['real_time_factor']:.2f}"
    )


def _read_lines(path: str, option: str = "--commands") -> list[str]:
    try:
        return Path(path).read_text().splitlines()
    except FileNotFoundError:
        raise ParamError(f"{option} {path}: file not found") from None
    except UnicodeDecodeError:
        raise ParamError(f"{option} {path}: not a text file (UTF-8)") from None
    except OSError as exc:
        raise ParamError(f"{option} {path}: cannot be read ({exc.strerror or exc})") from None


def cmd_render(args: argparse.Namespace) -> None:
    import mujoco
    import numpy as np

    from springworm_sim.outputs import write_together
    from springworm_sim.scenes import build_scene
    from springworm_sim.sim.render import render_frame, save_png, tracking_camera
    from springworm_sim.sim.simulation import Plant
    from springworm_sim.sim.stability import check_stable

    params = _params(args)
    out = _output(args.out, "--out", (".png",))
    if not 0.0 <= args.settle <= MAX_SETTLE:
        raise ParamError(f"--settle {args.settle:g}: must be in [0, {MAX_SETTLE:g}] s")
    if not (math.isfinite(args.distance) and args.distance > 0):
        raise ParamError(f"--distance {args.distance:g}: must be > 0 m")
    scene = build_scene(args.scene, params, args.payload)
    model = scene.spec.compile()
    size = model.vis.global_.offwidth, model.vis.global_.offheight
    for option, value, most in (
        ("--width", args.width, size[0]),
        ("--height", args.height, size[1]),
    ):
        if not MIN_PIXELS <= value <= most:
            raise ParamError(f"{option} {value}: must be in [{MIN_PIXELS}, {most}] pixels")
    data = mujoco.MjData(model)
    plant = Plant(model, params)
    mujoco.mj_forward(model, data)
    while data.time < args.settle:  # both claws holding, as the robot is placed
        plant.sense(data)
        plant.apply(data, np.zeros(4), True, True)
        mujoco.mj_step(model, data)
        check_stable(model, data, f"render {args.scene}")
    camera = tracking_camera(model, data, args.distance, args.azimuth, args.elevation)
    image = render_frame(model, data, args.width, args.height, camera)
    write_together([(out, lambda tmp: save_png(image, tmp))])
    print(out)


def cmd_bench(args: argparse.Namespace) -> None:
    from springworm_sim import benchmarks
    from springworm_sim.outputs import write_json, write_together

    params = _params(args)
    if args.workers is not None and args.workers < 1:
        raise ParamError(f"--workers {args.workers}: must be >= 1")
    if args.perf and (args.only is not None or args.report or args.seeds != 1):
        raise ParamError(
            "--perf: measures the flat crawl; --only, --report and --seeds do not apply"
        )
    json_path = _output(args.json, "--json", (".json",))
    report = _output(args.report, "--report", (".md",))
    plot = report.with_suffix(".png") if report else None  # .json, .md, .png: three files
    if args.perf:
        from springworm_sim.benchmarks import perf

        result = {"perf": perf.measure(params, 25.0 if args.quick else 45.0)}
        write_together([(json_path, lambda tmp: write_json(tmp, result))])
        print(perf.table(result["perf"]))
        return
    scenarios = benchmarks.select(args.only)
    suite = benchmarks.run_suite(
        scenarios, args.quick, params, args.workers, progress=not args.quiet, seeds=args.seeds
    )
    outputs = [(json_path, lambda tmp: write_json(tmp, suite))]
    if report:
        from springworm_sim.benchmarks.figures import benchmark_figures

        outputs += [
            (plot, lambda tmp: benchmark_figures(suite, tmp)),
            (report, lambda tmp: tmp.write_text(benchmarks.report(suite, plot.name))),
        ]
    write_together(outputs)
    print(benchmarks.table(suite))
    failed = [r["name"] for r in suite["scenarios"] if not r["passed"]]
    known = [r["name"] for r in suite["scenarios"] if "known_failure" in r and not r["passed"]]
    print(
        f"{len(scenarios) - len(failed)}/{len(scenarios)} scenarios pass "
        f"({suite['wall_time_s']:.0f} s)"
        + (f"; known failures: {', '.join(known)}" if known else "")
        + (f"; REGRESSIONS: {', '.join(suite['regressions'])}" if suite["regressions"] else "")
    )
    if suite["regressions"]:
        raise BenchmarkFailed


class BenchmarkFailed(Exception):
    """A scenario failed that the registry does not name as a known failure, or a known failure
    passed: exit status 1, after the table is printed."""


def cmd_params(args: argparse.Namespace) -> None:
    from springworm_sim.outputs import write_together
    from springworm_sim.params import save_params

    if args.markdown and (args.params is not None or args.overrides or args.segments):
        raise ParamError(
            "--markdown: the table of the defaults; --params, --set and --segments do not apply"
        )
    params = _params(args)
    if args.markdown:
        print(parameter_table())
    elif args.out is not None:
        out = _output(args.out, "--out", (".toml",))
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


def _version() -> str:
    import mujoco

    from springworm_sim import __version__

    return f"springworm-sim {__version__} (MuJoCo {mujoco.__version__})"


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="springworm", description="SpringWorm simulation in MuJoCo")
    parser.add_argument("--version", action="version", version=_version())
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
    drive.add_argument(
        "--gait", default="forward", help="NAME[:key=value,...], e.g. turn:angle_deg=90"
    )
    drive.add_argument(
        "--commands",
        metavar="FILE",
        help="remote control: a command stream "
        "(one command a line, '-' for stdin) instead of --gait",
    )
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
    p.add_argument(
        "--route",
        metavar="FILE",
        help="waypoints by hand (polar_deg azimuth_deg a line) instead of the planned route",
    )
    p.add_argument("--metrics", required=True, metavar="FILE.json")
    _add_trajectory_outputs(p)
    p.add_argument("--camera", default="overview", help="overview or head")
    p.add_argument(
        "--fps",
        type=int,
        default=10,
        help="video frames per simulated second (the video plays at the mission's real pace)",
    )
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
    p.add_argument(
        "--seeds",
        type=int,
        default=1,
        metavar="N",
        help="run each scenario under seeds 0..N-1; it passes only under all",
    )
    p.add_argument(
        "--perf",
        action="store_true",
        help="measure speed instead (flat crawl), with a profile of the step",
    )
    p.add_argument("--workers", type=int, help="parallel processes (default: every core)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_param_options(p)
    p.set_defaults(func=cmd_bench)

    p = sub.add_parser("params", help="print or save the parameters (TOML), or their table")
    shown = p.add_mutually_exclusive_group()
    shown.add_argument("--out", metavar="FILE.toml")
    shown.add_argument("--markdown", action="store_true", help="the README's parameter table")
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
