"""The locomotion benchmark suite: scenarios with thresholds from the article, run in parallel.

Three parts, each a module: the registry (``registry``: every scenario, its checks and their
sources), the runner (``suite``: ``run_suite`` runs them on a process pool and grades them) and
the report (``reporting``: tables and Markdown; ``figures``: the plot). Typed results pass between
them (``results``: ``CheckResult``, ``ScenarioResult``, ``SuiteResult``, whose ``to_json`` is the
``springworm bench --json`` file). ``perf`` measures speed instead.

The suite passes only when every check does. Failures the registry names (a check's
``known_limit``, a scenario's ``known_failure``) are shown as failing in every table and in the
JSON; the command's exit status flags only regressions: an unexpected failure, or a known failure
that now passes (so the list cannot rot).
"""

from springworm_sim.benchmarks.registry import (
    FIG8,
    HOLDS,
    REGISTRY,
    SCENARIOS,
    Scenario,
    Threshold,
    at_least,
    at_most,
    equals,
    select,
    under_gait,
    within,
)
from springworm_sim.benchmarks.reporting import (
    format_value,
    headline_table,
    perf_table,
    report,
    summary_line,
    table,
    verdict,
)
from springworm_sim.benchmarks.results import (
    CheckResult,
    MetricValue,
    ScenarioResult,
    SeedVerdict,
    SuiteResult,
)
from springworm_sim.benchmarks.suite import mission_metrics, run_scenario, run_suite

__all__ = [
    "FIG8",
    "HOLDS",
    "REGISTRY",
    "SCENARIOS",
    "CheckResult",
    "MetricValue",
    "Scenario",
    "ScenarioResult",
    "SeedVerdict",
    "SuiteResult",
    "Threshold",
    "at_least",
    "at_most",
    "equals",
    "format_value",
    "headline_table",
    "mission_metrics",
    "perf_table",
    "report",
    "run_scenario",
    "run_suite",
    "select",
    "summary_line",
    "table",
    "under_gait",
    "verdict",
    "within",
]
