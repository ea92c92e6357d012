"""Output folders that appear whole or not at all, with the parameters saved beside them."""

from __future__ import annotations

import csv
import json
import shutil
import tempfile
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from springworm_sim.params import Params, save_params

PARAMS_FILE = "params.toml"


@contextmanager
def output_dir(out: str | Path, params: Params) -> Iterator[Path]:
    """Yield a scratch folder; on success move its files into ``out``, on error leave no trace.

    The parameters used are saved as ``params.toml`` among the outputs.
    """
    out = Path(out)
    parent = out.resolve().parent
    parent.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix=f".{out.name}-", dir=parent))
    try:
        save_params(params, scratch / PARAMS_FILE)
        yield scratch
        out.mkdir(parents=True, exist_ok=True)
        for item in scratch.iterdir():
            target = out / item.name
            if target.is_dir():
                shutil.rmtree(target)
            item.replace(target)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def write_json(path: Path, data: Any) -> None:
    """JSON with a stable layout (sorted keys are not used: the order is the schema's)."""
    path.write_text(json.dumps(data, indent=2) + "\n")


def write_csv(path: Path, rows: list[dict[str, Any]], columns: Sequence[str]) -> None:
    """Rows as CSV under a header of ``columns`` (written even when there are no rows),
    through a temporary file (none half-written)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        with tmp.open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(columns))
            writer.writeheader()
            writer.writerows(rows)
        tmp.replace(path)
    finally:
        tmp.unlink(missing_ok=True)


def emit(text: str, path: Path | None = None) -> None:
    """A script's Markdown result: written to ``path`` when one is given, and printed."""
    if path:
        path.write_text(text)
    print(text, end="")
