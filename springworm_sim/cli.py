"""The ``springworm`` command: parse, call, report. Bad input is one line and exit status 2.

Each subcommand checks its options before any work, calls the library (``export``, ``validate``,
``runner``, ``mission``, ``benchmarks``) and writes what comes back, every output file or none.
The library is imported inside each command, so that a usage error answers at once.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

from springworm_sim.params import (
    ParamError,
    Params,
    SimulationError,
    describe,
    load_params,
    with_overrides,
)

if TYPE_CHECKING:
    import mujoco

    from springworm_sim.benchmarks import SuiteResult
    from springworm_sim.interfaces import Controller
    from springworm_sim.mission.route import Route
    from springworm_sim.mission.run import Views
    from springworm_sim.runner.batch import Metrics
    from springworm_sim.scenes import Scene
    from springworm_sim.scenes.rpv import RpvScene
    from springworm_sim.sim.simulation import Trajectory

EXIT_BAD_INPUT = 2
MIN_DURATION, MAX_DURATION = 0.01, 1e5  # s: one recorded sample; a day and more
MAX_SETTLE = 10.0  # s a picture's scene settles, at most
MIN_PIXELS = 16

Writer = Callable[[Path], None]


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error as one line (and exit 2), not a usage block."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message}\n")


class BenchmarkFailed(Exception):
    """A scenario failed that the registry does not name as a known failure, or a known failure
    passed: exit status 1, after the table is printed."""


# Checking the options, before any work.


def _output(value: str, option: str, suffixes: tuple[str, ...]) -> Path:
    """An output file named on the command line, checked before any work: its suffix, and
    that it can be written."""
    from springworm_sim.outputs import check_writable

    path = Path(value)
    if path.suffix.lower() not in suffixes:
        article = "an" if suffixes[0][1] in "aefhilmnorsx" else "a"  # as the letter is said
        raise ParamError(f"{option} {value}: expected {article} {' or '.join(suffixes)} file")
    check_writable(option, path)
    return path


def _optional_output(value: str | None, option: str, suffixes: tuple[str, ...]) -> Path | None:
    """``_output`` for an option that may be left out (``None`` then)."""
    return None if value is None else _output(value, option, suffixes)


def _trajectory_outputs(args: argparse.Namespace) -> dict[str, Path | None]:
    """The metrics JSON, the video and the phase table named on the command line, checked (their
    suffixes differ, so no two can name one file)."""
    return {
        "--metrics": _output(args.metrics, "--metrics", (".json",)),
        "--video": _optional_output(args.video, "--video", (".mp4", ".gif")),
        "--phases": _optional_output(args.phases, "--phases", (".csv",)),
    }


def _write_trajectory_outputs(
    paths: dict[str, Path | None],
    result: Metrics,
    video: Writer,
    phases: Callable[[], list[dict[str, Any]]],
) -> None:
    """The metrics JSON, with the video and the phase table where asked for: all of them or,
    if any fails, none."""
    from springworm_sim.outputs import write_csv, write_json, write_together
    from springworm_sim.sim.metrics import PHASE_COLUMNS

    writers: dict[str, Writer] = {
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


def _check_choice(option: str, value: str, choices: Sequence[str]) -> None:
    """An option that takes one of a few words."""
    if value not in choices:
        raise ParamError(f"{option} {value}: expected {' or '.join(choices)}")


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


def _read_lines(path: str, option: str = "--commands") -> list[str]:
    """A text file named on the command line, as lines, or one clear error."""
    try:
        return Path(path).read_text().splitlines()
    except FileNotFoundError:
        raise ParamError(f"{option} {path}: file not found") from None
    except UnicodeDecodeError:
        raise ParamError(f"{option} {path}: not a text file (UTF-8)") from None
    except OSError as exc:
        raise ParamError(f"{option} {path}: cannot be read ({exc.strerror or exc})") from None


# The commands.


def cmd_model(args: argparse.Namespace) -> None:
    """Write the MJCF of the robot and every scene, with the parameters beside them."""
    from springworm_sim.export import write_model_files
    from springworm_sim.outputs import output_dir

    params = _params(args)
    out = _out_dir(args.out)
    with output_dir(out, params) as scratch:
        written = write_model_files(params, scratch, args.payload)
    for path in written:
        print(out / path.name)


def cmd_validate(args: argparse.Namespace) -> None:
    """Run the article's bench test into a folder; print each check and the verdict."""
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
    """Run a gait (or a command stream) headless; write its metrics, video and phase table."""
    from springworm_sim.runner.batch import RolloutJob, run_rollout
    from springworm_sim.scenes import build_scene
    from springworm_sim.sim import metrics

    params = _params(args)
    _check_run(args)
    _check_choice("--camera", args.camera, ("track", "head"))
    outputs = _trajectory_outputs(args)
    scene = build_scene(args.scene, params, args.payload)
    controller, gait = _controller(args, params)
    job = RolloutJob(args.scene, gait, args.duration, args.payload, args.seed, params=params)
    run = run_rollout(job, scene, controller, progress=not args.quiet)
    traj, result = run.trajectory, run.metrics
    _write_trajectory_outputs(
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

    camera = "track" if args.camera == "track" else names.scoped(names.HEAD_CAMERA)
    render_video(scene.spec.compile(), traj.time, traj.qpos, path, camera, progress=not args.quiet)


def _controller(args: argparse.Namespace, params: Params) -> tuple[Controller, str]:
    """The rollout's controller and its name in the metrics: the gait, or the command stream
    (``remote:FILE``) read from its file or stdin."""
    from springworm_sim.control.gaits import build_gait
    from springworm_sim.control.remote import parse_commands

    if args.commands is None:
        return build_gait(args.gait, params), args.gait
    if not args.commands:
        raise ParamError("--commands: needs a file name, or - for stdin")
    stream = sys.stdin if args.commands == "-" else _read_lines(args.commands)
    try:
        return parse_commands(stream, params), f"remote:{args.commands}"
    except ParamError as exc:
        raise ParamError(f"--commands {args.commands}: {exc}") from None


def cmd_mission(args: argparse.Namespace) -> None:
    """Fly the weld inspection on the reactor head; write its metrics, video and phase table."""
    from springworm_sim.mission.run import reactor_scene, run_mission
    from springworm_sim.scenes import build_scene
    from springworm_sim.sim import metrics

    params = _params(args)
    _check_run(args)
    _check_choice("--camera", args.camera, ("overview", "head"))
    if not 1 <= args.fps <= 60:
        raise ParamError(f"--fps {args.fps}: must be in [1, 60]")
    outputs = _trajectory_outputs(args)
    scene = reactor_scene(build_scene(args.scene, params))
    route = _route(args.route, scene)
    traj, views = run_mission(scene, route, progress=not args.quiet, seed=args.seed)
    result = _mission_result(args, params, scene, route, traj, views)
    _write_trajectory_outputs(
        outputs,
        result,
        lambda path: _mission_video(args, scene, traj, views, path),
        lambda: metrics.phases(traj, scene.surface),
    )
    print(
        f"mission: completed {result['completed']}, top {result['reached_top']}, returned "
        f"{result['returned']} ({result['return_error_mm']:.0f} mm), fell {result['fell']}, "
        f"welds {result['welds_inspected']}/{result['welds_total']}, collisions "
        f"{result['collisions']}, {result['sim_time_s']:.0f} s, real-time factor "
        f"{result['real_time_factor']:.2f}"
    )


def _route(path: str | None, scene: RpvScene) -> Route:
    """The mission's route: planned on the scene, or read from the ``--route`` file."""
    from springworm_sim.mission.route import plan_route, read_route

    if path is None:
        return plan_route(scene.vessel)
    if not path:
        raise ParamError("--route: needs a file name")
    lines = _read_lines(path, "--route")
    try:
        return read_route(lines, scene.vessel)
    except ParamError as exc:
        raise ParamError(f"--route {path}: {exc}") from None


def _mission_result(
    args: argparse.Namespace,
    params: Params,
    scene: RpvScene,
    route: Route,
    traj: Trajectory,
    views: Views,
) -> Metrics:
    """The mission's metrics JSON: what was asked, the route and the commands sent, the grade."""
    import mujoco

    from springworm_sim.mission.run import grade
    from springworm_sim.params import to_dict

    graded, _ = grade(scene, route, traj, views)
    return {
        "scene": args.scene,
        "route": args.route or "planned",
        "waypoints_mm": (route.waypoints * 1e3).round(1).tolist(),
        "commands": traj.info["commands"],
        **graded,
        "mujoco_version": mujoco.__version__,
        "params": to_dict(params),
    }


def _mission_video(
    args: argparse.Namespace, scene: RpvScene, traj: Trajectory, views: Views, path: Path
) -> None:
    """The mission replayed from the head camera or the overview, the weld in view ringed."""
    from springworm_sim.mission.run import HEAD_CAMERA, weld_marker
    from springworm_sim.sim.render import render_video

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


def cmd_render(args: argparse.Namespace) -> None:
    """A picture of the worm in a scene, once it has settled (PNG)."""
    from springworm_sim.outputs import write_together
    from springworm_sim.runner.snapshot import snapshot
    from springworm_sim.scenes import build_scene
    from springworm_sim.sim.render import save_png

    params = _params(args)
    out = _output(args.out, "--out", (".png",))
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


def cmd_bench(args: argparse.Namespace) -> None:
    """The benchmark suite (its JSON, table and, with ``--report``, Markdown and plot), or with
    ``--perf`` the speed figures; exit status 1 on a regression."""
    params = _params(args)
    if args.workers is not None and args.workers < 1:
        raise ParamError(f"--workers {args.workers}: must be >= 1")
    if args.perf and (args.only is not None or args.report or args.seeds != 1):
        raise ParamError(
            "--perf: measures the flat crawl; --only, --report and --seeds do not apply"
        )
    json_path = _output(args.json, "--json", (".json",))
    report = _optional_output(args.report, "--report", (".md",))
    if args.perf:
        _bench_perf(params, args.quick, json_path)
    else:
        _bench_suite(args, params, json_path, report)


def _bench_perf(params: Params, quick: bool, json_path: Path) -> None:
    """Measure the speed figures; write them and print their table."""
    from springworm_sim.benchmarks import perf, perf_table
    from springworm_sim.outputs import write_json, write_together

    result = {"perf": perf.measure(params, 25.0 if quick else 45.0)}
    write_together([(json_path, lambda tmp: write_json(tmp, result))])
    print(perf_table(result["perf"]))


def _bench_suite(
    args: argparse.Namespace, params: Params, json_path: Path, report: Path | None
) -> None:
    """Run the chosen scenarios; write the JSON (and the report), print the table and verdict."""
    from springworm_sim import benchmarks
    from springworm_sim.outputs import write_json, write_together

    scenarios = benchmarks.select(args.only)
    suite = benchmarks.run_suite(
        scenarios, args.quick, params, args.workers, progress=not args.quiet, seeds=args.seeds
    )
    outputs: list[tuple[Path, Writer]] = [(json_path, lambda tmp: write_json(tmp, suite.to_json()))]
    if report:
        outputs += _report_writers(suite, report)
    write_together(outputs)
    print(benchmarks.table(suite.scenarios))
    print(benchmarks.summary_line(suite))
    if suite.regressions:
        raise BenchmarkFailed


def _report_writers(suite: SuiteResult, report: Path) -> list[tuple[Path, Writer]]:
    """The Markdown report and, beside it, its plot (.json, .md, .png: three files)."""
    from springworm_sim import benchmarks
    from springworm_sim.benchmarks.figures import benchmark_figures

    plot = report.with_suffix(".png")
    return [
        (plot, lambda tmp: benchmark_figures(suite, tmp)),
        (report, lambda tmp: tmp.write_text(benchmarks.report(suite, plot.name))),
    ]


def cmd_params(args: argparse.Namespace) -> None:
    """Print the parameters as TOML, save them (``--out``), or print their table."""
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


# The parser: one function per subcommand's options.


def _add_param_options(parser: argparse.ArgumentParser) -> None:
    """--params, --set and --segments: the parameters a command runs with."""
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
    """--payload: a steel block on the spring."""
    parser.add_argument(
        "--payload",
        type=float,
        default=0.0,
        metavar="KG",
        help="a steel block of this mass strapped on top of the middle of the spring",
    )


def _add_quiet_option(parser: argparse.ArgumentParser) -> None:
    """--quiet: no progress bar."""
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def _add_trajectory_outputs(parser: argparse.ArgumentParser) -> None:
    """--video and --phases, beside a run's metrics."""
    parser.add_argument("--video", metavar="FILE.mp4", help="rendered afterwards (.mp4 or .gif)")
    parser.add_argument(
        "--phases",
        metavar="FILE.csv",
        help="one row per gait phase: the "
        "holding claw, each claw's advance, slip, heading and seated magnets",
    )


def _add_model_command(sub: argparse._SubParsersAction[_Parser]) -> None:
    p = sub.add_parser("model", help="write the MJCF of the robot and every scene")
    p.add_argument("--out", required=True, metavar="DIR")
    _add_payload_option(p)
    _add_param_options(p)
    p.set_defaults(func=cmd_model)


def _add_validate_command(sub: argparse._SubParsersAction[_Parser]) -> None:
    p = sub.add_parser("validate", help="the article's bench test: theory against simulation")
    p.add_argument("--out", required=True, metavar="DIR")
    _add_quiet_option(p)
    _add_param_options(p)
    p.set_defaults(func=cmd_validate)


def _add_rollout_command(sub: argparse._SubParsersAction[_Parser]) -> None:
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
    _add_quiet_option(p)
    _add_payload_option(p)
    _add_param_options(p)
    p.set_defaults(func=cmd_rollout)


def _add_mission_command(sub: argparse._SubParsersAction[_Parser]) -> None:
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
    _add_quiet_option(p)
    _add_param_options(p)
    p.set_defaults(func=cmd_mission)


def _add_render_command(sub: argparse._SubParsersAction[_Parser]) -> None:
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


def _add_bench_command(sub: argparse._SubParsersAction[_Parser]) -> None:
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
    _add_quiet_option(p)
    _add_param_options(p)
    p.set_defaults(func=cmd_bench)


def _add_params_command(sub: argparse._SubParsersAction[_Parser]) -> None:
    p = sub.add_parser("params", help="print or save the parameters (TOML), or their table")
    shown = p.add_mutually_exclusive_group()
    shown.add_argument("--out", metavar="FILE.toml")
    shown.add_argument("--markdown", action="store_true", help="the README's parameter table")
    _add_param_options(p)
    p.set_defaults(func=cmd_params)


COMMANDS = (
    _add_model_command,
    _add_validate_command,
    _add_rollout_command,
    _add_mission_command,
    _add_render_command,
    _add_bench_command,
    _add_params_command,
)
"""Each subcommand's options, in the order ``springworm --help`` lists them."""


def _version() -> str:
    import mujoco

    from springworm_sim import __version__

    return f"springworm-sim {__version__} (MuJoCo {mujoco.__version__})"


def build_parser() -> argparse.ArgumentParser:
    """The ``springworm`` parser: ``--version`` and every subcommand."""
    parser = _Parser(prog="springworm", description="SpringWorm simulation in MuJoCo")
    parser.add_argument("--version", action="version", version=_version())
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for add_command in COMMANDS:
        add_command(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; the exit status: 0, 1 (a failure or a regression), 2 (bad input)."""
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
