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

from springworm_sim.benchmarks.reporting import headline_table
from springworm_sim.benchmarks.results import SuiteResult

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "docs" / "results" / "bench.json"
README = ROOT / "README.md"
START = "<!-- results:start -->"
END = "<!-- results:end -->"


def results_table(path: Path = RESULTS) -> str:
    """The table of the suite's JSON at ``path``, as written by `springworm bench --json`."""
    return headline_table(SuiteResult.from_json(json.loads(path.read_text())))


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
    table = results_table(args.json)
    if not args.write:
        print(table)
        return 0
    args.readme.write_text(with_table(args.readme.read_text(), table))
    return 0


if __name__ == "__main__":
    sys.exit(main())
