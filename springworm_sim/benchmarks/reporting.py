"""The results for people: the suite as a plain-text table, a Markdown report and a one-line
verdict; the speed figures as a table.

The suite's tables show every check, and name the failures the registry expects (a physical limit, a
known bug) as such; the figure beside the report is ``figures.benchmark_figures``.
"""

from __future__ import annotations

from collections.abc import Sequence

from springworm_sim.benchmarks.results import (
    CheckResult,
    MetricValue,
    Perf,
    Profile,
    ScenarioResult,
    SuiteResult,
)

POSITION_PARTS = ("kinematics_and_tendons", "inertia", "collision", "constraint_rows")
"""The position stage's parts in the profile, indented under it in the speed table."""


def table(scenarios: Sequence[ScenarioResult]) -> str:
    """The scenarios as a plain-text table: scenario, figure, value, threshold, pass, RTF."""
    rows = [("scenario", "figure", "value", "threshold", "pass", "RTF")]
    for r in scenarios:
        for c in r.checks:
            rows.append(
                (
                    _label(r),
                    c.metric,
                    format_value(c.value),
                    c.threshold,
                    verdict(r, c),
                    _rtf(r),
                )
            )
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    return "\n".join(
        "  ".join(v.ljust(w) for v, w in zip(row, widths, strict=True)).rstrip() for row in rows
    )


def summary_line(suite: SuiteResult) -> str:
    """How many scenarios pass, the wall time, and the known failures and regressions."""
    failed = [r.name for r in suite.scenarios if not r.passed]
    known = [r.name for r in suite.scenarios if r.known_failure and not r.passed]
    total = len(suite.scenarios)
    return (
        f"{total - len(failed)}/{total} scenarios pass ({suite.wall_time_s:.0f} s)"
        + (f"; known failures: {', '.join(known)}" if known else "")
        + (f"; REGRESSIONS: {', '.join(suite.regressions)}" if suite.regressions else "")
    )


def report(suite: SuiteResult, plot_name: str | None = None) -> str:
    """The suite as Markdown: the verdict, the table of checks, and the plot when there is one;
    then the physical limits and the known failures, each with its reason."""
    outcome = "passed" if suite.passed else "FAILED"
    lines = [
        f"# Benchmark suite: {outcome}",
        "",
        f"{len(suite.scenarios)} scenarios{' (quick)' if suite.quick else ''}, "
        f"{suite.wall_time_s:.0f} s wall.",
        "",
    ]
    if plot_name:
        lines += [f"![headline figures]({plot_name})", ""]
    lines += [
        "| scenario | figure | value | threshold | pass | real-time factor | source |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in suite.scenarios:
        lines += [
            f"| {_label(r)} | {c.metric} | {format_value(c.value)} | {c.threshold} | "
            f"{verdict(r, c, markdown=True)} | {_rtf(r)} | {c.source} |"
            for c in r.checks
        ]
    return "\n".join(lines + _known_lines(suite.scenarios)) + "\n"


def _known_lines(scenarios: Sequence[ScenarioResult]) -> list[str]:
    """The report's lists of the physical limits and the known failures, where there are any."""
    lines: list[str] = []
    limits = [(r.name, c) for r in scenarios for c in r.checks if c.known_limit]
    if limits:
        lines += ["", "Physical limits (failing, shown, not a regression):", ""]
        lines += [f"- {name}, {c.metric}: {c.known_limit}" for name, c in limits]
    known = [r for r in scenarios if r.known_failure]
    if known:
        lines += ["", "Known failures (open bugs; a pass here is flagged too):", ""]
        lines += [
            f"- {r.name} ({'now passes' if r.passed else 'fails'}): {r.known_failure}"
            for r in known
        ]
    return lines


def format_value(value: MetricValue) -> str:
    """A metric's value as the tables show it: true/false/none in lower case, a float to four
    significant digits, an integer whole."""
    if isinstance(value, bool) or value is None:
        return str(value).lower()
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def _rtf(scenario: ScenarioResult) -> str:
    """The scenario's real-time factor, or '-' where it has none (the validation bench)."""
    rtf = scenario.real_time_factor
    return "-" if rtf is None else f"{rtf:.2f}"


def verdict(scenario: ScenarioResult, check: CheckResult, markdown: bool = False) -> str:
    """How a check reads in a table: pass, fail, or a failure the registry names (in Markdown:
    yes, **no**, or no with the reason)."""
    if check.passed:
        return "yes" if markdown else "pass"
    if check.known_limit:
        return "no (physical limit)" if markdown else "limit"
    if scenario.known_failure:
        return "no (known bug)" if markdown else "known"
    return "**no**" if markdown else "FAIL"


def headline_table(suite: SuiteResult) -> str:
    """The README's results: one Markdown row a scenario (its headline figure against the
    article's threshold, and the source), then how many passed and the command that ran them."""
    rows = [
        "| scenario | figure | value | threshold | pass | source |",
        "|---|---|---|---|---|---|",
    ]
    for s in suite.scenarios:
        c = next(c for c in s.checks if c.metric == s.figure)
        rows.append(
            f"| `{s.name}` | {c.metric} | {format_value(c.value)} | {c.threshold} "
            f"| {verdict(s, c, markdown=True)} | {c.source} |"
        )
    passed = sum(s.passed for s in suite.scenarios)
    command = "springworm bench" + (" --quick" if suite.quick else "")
    if suite.seeds > 1:
        command += f" --seeds {suite.seeds}"
    rows += ["", f"{passed} of {len(suite.scenarios)} scenarios pass (`{command}`)."]
    return "\n".join(rows)


def _label(scenario: ScenarioResult) -> str:
    """A scenario's name, with the seed shown and how many seeds passed when it ran several."""
    seeds = scenario.seeds
    if len(seeds) < 2:
        return scenario.name
    ok = sum(x.passed for x in seeds)
    return f"{scenario.name} (seed {scenario.seed}; {ok}/{len(seeds)} seeds pass)"


def perf_table(perf: Perf) -> str:
    """The speed figures as lines of text, with the targets of the [bench] issue, then where
    a step's time goes."""
    rows = _speed_rows(perf) + _profile_rows(perf["flat_forward"]["profile"])
    width = max(len(r[0]) for r in rows)
    return "\n".join(
        f"{name:<{width}}  {value:>10}  {target}".rstrip() for name, value, target in rows
    )


def _speed_rows(perf: Perf) -> list[tuple[str, str, str]]:
    """(figure, value, target) for the crawl's and the batch's speed and the yardstick."""
    ff, batch = perf["flat_forward"], perf["batch"]
    humanoid = perf["yardstick"]["humanoid_real_time_factor"]
    rows = [
        (
            "flat_forward.whole_process_real_time_factor",
            f"{ff['whole_process_real_time_factor']:.2f}",
            ">= 10 on one core (a fresh process, timed outside)",
        ),
        ("flat_forward.real_time_factor", f"{ff['real_time_factor']:.2f}", "the pipeline"),
        (
            "flat_forward.bare_step_real_time_factor",
            f"{ff['bare_step_real_time_factor']:.2f}",
            "the limit",
        ),
        (
            "flat_forward.overhead_ratio",
            f"{ff['overhead_ratio']:.3f}",
            f"<= 1.10 (median of {', '.join(f'{x:.2f}' for x in ff['overhead_ratio_passes'])})",
        ),
        ("flat_forward.us_per_step", f"{ff['us_per_step']:.0f}", ""),
        ("batch.steps_per_s[1]", f"{batch['steps_per_s']['1']:.0f}", ""),
        ("batch.steps_per_s[2]", f"{batch['steps_per_s']['2']:.0f}", ""),
        (
            "batch.scaling",
            f"{batch['scaling']:.2f}",
            f">= 1.5 (median of {', '.join(f'{x:.2f}' for x in batch['scaling_passes'])})",
        ),
        (
            "yardstick.humanoid_real_time_factor",
            f"{perf['yardstick']['humanoid_real_time_factor']:.1f}",
            f"dm_control's humanoid, bare, {perf['yardstick']['humanoid_us_per_step']:.0f} us/step",
        ),
        (
            "worm / humanoid, per simulated second",
            f"{humanoid / ff['bare_step_real_time_factor']:.1f}",
            "the bare steps' ratio",
        ),
        ("compile_ms", f"{perf['compile_ms']:.1f}", ""),
        ("render_fps (640x480)", f"{perf['render_fps']:.1f}", ""),
    ]
    return rows


def _profile_rows(prof: Profile) -> list[tuple[str, str, str]]:
    """(stage, microseconds, unit) for each stage of a step, then its contacts and solver."""
    rows = [
        (
            f"profile: {'  ' * (name in POSITION_PARTS)}{name.replace('_', ' ')}",
            f"{us:.0f}",
            "us/step",
        )
        for name, us in prof["stages_us"].items()
    ]
    return [
        *rows,
        (
            "profile: contacts / constraint rows",
            f"{prof['contacts']:.1f} / {prof['constraint_rows']:.1f}",
            "",
        ),
        ("profile: solver iterations", f"{prof['solver_iterations']:.2f}", "per step"),
    ]
