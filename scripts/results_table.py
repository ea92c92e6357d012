"""The README's headline results table, made from a committed benchmark suite's JSON.

`springworm bench --quick --json docs/results/bench.json` writes the file; this script prints
one Markdown row a scenario (its headline figure against the article's threshold) and, with
`--write`, puts the table between the README's results markers, so that the README shows what
the committed file holds and `tests/test_docs.py` can check it without running the suite.

    python scripts/results_table.py            # print the table
    python scripts/results_table.py --write    # rewrite it in README.md
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import NotRequired, TypedDict, cast

from springworm_sim.benchmarks.reporting import format_value
from springworm_sim.benchmarks.results import MetricValue

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "docs" / "results" / "bench.json"
README = ROOT / "README.md"
START = "<!-- results:start -->"
END = "<!-- results:end -->"


class Check(TypedDict):
    """One figure of a scenario against its threshold, as the suite's JSON holds it."""

    metric: str
    value: MetricValue
    threshold: str
    passed: bool
    source: str
    known_limit: NotRequired[str]


class Scenario(TypedDict):
    """One scenario of the suite's JSON: its checks and which of them is its headline figure."""

    name: str
    passed: bool
    figure: str
    checks: list[Check]
    known_failure: NotRequired[str]


class Suite(TypedDict):
    """The parts of `springworm bench --json` that the table reads."""

    quick: bool
    seeds: int
    scenarios: list[Scenario]


def load_suite(path: Path = RESULTS) -> Suite:
    """The suite's JSON as written by `springworm bench --json`."""
    return cast(Suite, json.loads(path.read_text()))


def _verdict(scenario: Scenario, check: Check) -> str:
    """Pass, fail, or a failure that the benchmark registry names with its reason."""
    if check["passed"]:
        return "yes"
    if "known_limit" in check:
        return "no (physical limit)"
    if "known_failure" in scenario:
        return "no (known bug)"
    return "**no**"


def headline(scenario: Scenario) -> Check:
    """The check of the scenario's headline figure (the one its entry names)."""
    return next(c for c in scenario["checks"] if c["metric"] == scenario["figure"])


def results_table(suite: Suite) -> str:
    """The Markdown table, one row a scenario, and a line saying how many passed and how run."""
    rows = [
        "| scenario | figure | value | threshold | pass | source |",
        "|---|---|---|---|---|---|",
    ]
    for s in suite["scenarios"]:
        c = headline(s)
        rows.append(
            f"| `{s['name']}` | {c['metric']} | {format_value(c['value'])} | {c['threshold']} "
            f"| {_verdict(s, c)} | {c['source']} |"
        )
    passed = sum(s["passed"] for s in suite["scenarios"])
    command = "springworm bench" + (" --quick" if suite["quick"] else "")
    if suite["seeds"] > 1:
        command += f" --seeds {suite['seeds']}"
    rows += ["", f"{passed} of {len(suite['scenarios'])} scenarios pass (`{command}`)."]
    return "\n".join(rows)


def between_markers(text: str) -> str:
    """What the README holds between its results markers, without the surrounding blank lines."""
    _, sep, rest = text.partition(START)
    body, sep2, _ = rest.partition(END)
    if not (sep and sep2):
        raise ValueError(f"README has no {START} ... {END} block")
    return body.strip("\n")


def with_table(text: str, table: str) -> str:
    """The README text with the block between its results markers replaced by the table."""
    between_markers(text)  # both markers are there
    head, _, rest = text.partition(START)
    _, _, tail = rest.partition(END)
    return f"{head}{START}\n{table}\n{END}{tail}"


def main(argv: list[str] | None = None) -> int:
    """Print the table, or write it into the README with --write."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", type=Path, default=RESULTS, help="the suite's JSON")
    parser.add_argument("--readme", type=Path, default=README, help="the file to rewrite")
    parser.add_argument("--write", action="store_true", help="rewrite the README's table")
    args = parser.parse_args(argv)
    table = results_table(load_suite(args.json))
    if not args.write:
        print(table)
        return 0
    args.readme.write_text(with_table(args.readme.read_text(), table))
    return 0


if __name__ == "__main__":
    sys.exit(main())
