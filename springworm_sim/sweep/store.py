"""A sweep's result store, ``results.csv``: one row a job, appended (and flushed to disk) as
soon as the job finishes, so that a sweep that is killed resumes where it stopped.

This is the one output of the package written as it goes, by design; everything else a sweep
writes (``summary.json``, the plot) is written whole at the end. A row holds the job's inputs
(its id, scenario, seed and swept values), whether it passed the scenario's checks, its failure
if any, its wall time and every scalar metric; a row that a kill cut short is dropped on
reopening, and its job runs again.
"""

from __future__ import annotations

import csv
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from springworm_sim.outputs import write_together

RESULTS = "results.csv"
Row = dict[str, Any]


class Store:
    """The rows of ``folder/results.csv``, read back on opening and appended one by one."""

    def __init__(self, folder: Path) -> None:
        self.path = folder / RESULTS
        self.rows: list[dict[str, str]] = []
        self.columns: list[str] = []
        if self.path.exists():
            self._read()

    def _read(self) -> None:
        """The rows already stored, less a last line that a kill left unfinished."""
        text = self.path.read_text()
        if text and not text.endswith("\n"):
            text = text[: text.rfind("\n") + 1]
            self.path.write_text(text)
        reader = csv.DictReader(text.splitlines())
        self.columns = list(reader.fieldnames or [])
        self.rows = [r for r in reader if None not in r.values()]

    def done(self) -> set[str]:
        """The ids of the jobs stored."""
        return {r["job"] for r in self.rows}

    def add(self, row: Mapping[str, Any]) -> None:
        """Store one job's row: appended, or the file rewritten whole (atomically) when the
        row brings columns the header lacks (the first metrics after failed jobs)."""
        text = {k: _cell(v) for k, v in row.items()}
        new = [k for k in text if k not in self.columns]
        self.rows.append(text)
        if new or not self.path.exists():
            self.columns += new
            write_together([(self.path, self._write_all)])
            return
        with self.path.open("a", newline="") as f:
            csv.DictWriter(f, self.columns, restval="").writerow(text)
            f.flush()
            os.fsync(f.fileno())

    def order(self, ids: list[str]) -> None:
        """Rewrite the file whole (atomically) with its rows in the order of ``ids`` (the
        sweep's), those of other jobs last."""
        rank = {job: i for i, job in enumerate(ids)}
        self.rows.sort(key=lambda r: rank.get(r["job"], len(rank)))
        if self.path.exists():
            write_together([(self.path, self._write_all)])

    def _write_all(self, path: Path) -> None:
        """Every row under the header."""
        with path.open("w", newline="") as f:
            writer = csv.DictWriter(f, self.columns, restval="")
            writer.writeheader()
            writer.writerows(self.rows)


def _cell(value: Any) -> str:
    """A value as the CSV holds it (nothing for None)."""
    return "" if value is None else str(value)


def number(text: str) -> float | None:
    """A cell as a number (True/False as 1/0), or None where it holds none."""
    if text in ("True", "False"):
        return float(text == "True")
    try:
        return float(text)
    except ValueError:
        return None
