"""Output folders that appear whole or not at all, with the parameters saved beside them."""

from __future__ import annotations

import csv
import json
import os
import shutil
import tempfile
from collections.abc import Callable, Iterator, Sequence
from contextlib import ExitStack, contextmanager
from pathlib import Path
from typing import Any

from springworm_sim.params import ParamError, Params, save_params

PARAMS_FILE = "params.toml"


@contextmanager
def _parents(folder: Path, keep: bool = True) -> Iterator[None]:
    """Create whatever is missing of ``folder``; remove what was created (deepest first) if
    the body fails, or in any case without ``keep``: a failed run leaves no empty folders."""
    missing = []
    while not folder.exists():
        missing.append(folder)
        folder = folder.parent
    created: list[Path] = []
    done = False
    try:
        for new in reversed(missing):
            new.mkdir()
            created.append(new)
        yield
        done = keep
    finally:
        if not done:
            for new in reversed(created):
                new.rmdir()


@contextmanager
def output_dir(out: str | Path, params: Params) -> Iterator[Path]:
    """Yield a scratch folder; on success move its files into ``out``, on error leave no trace.

    The parameters used are saved as ``params.toml`` among the outputs.
    """
    out = Path(out)
    parent = out.resolve().parent
    with _parents(parent):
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


def check_writable(option: str, path: Path, shown: str | None = None) -> None:
    """Refuse an output that cannot be written, before any work is done: create whatever is
    missing of its folder and a probe file in it, then remove both (no trace either way).
    ``shown`` is what the message calls it (default: the path)."""
    shown = shown or str(path)
    if path.name in ("", ".", ".."):
        raise ParamError(f"{option} {shown!r}: needs a file name")
    if path.is_dir():
        raise ParamError(f"{option} {shown}: is a folder")
    folder = path.absolute().parent
    try:
        with _parents(folder, keep=False):
            handle, probe = tempfile.mkstemp(dir=folder, prefix=f".{path.name}.")
            os.close(handle)
            os.unlink(probe)
    except OSError as exc:
        raise ParamError(f"{option} {shown}: cannot be written ({exc.strerror or exc})") from None


def write_together(outputs: Sequence[tuple[Path, Callable[[Path], None]]]) -> None:
    """Write each output with its writer to a temporary file beside it (same suffix, for the
    writers that choose a format by it), then move them all into place: a run that fails on
    any of them leaves none."""
    temps: list[Path] = []
    with ExitStack() as undo:  # last in, first out: each temporary, then the folder made for it
        for path, write in outputs:
            undo.enter_context(_parents(path.absolute().parent))
            temps.append(path.with_name(f".{path.stem}.tmp{path.suffix}"))
            undo.callback(temps[-1].unlink, missing_ok=True)
            write(temps[-1])
        for (path, _), tmp in zip(outputs, temps, strict=True):
            tmp.replace(path)


def write_json(path: Path, data: object) -> None:
    """JSON with a stable layout (sorted keys are not used: the order is the schema's)."""
    path.write_text(json.dumps(data, indent=2) + "\n")


def write_csv(path: Path, rows: list[dict[str, Any]], columns: Sequence[str]) -> None:
    """Rows as CSV under a header of ``columns`` (written even when there are no rows)."""
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(columns))
        writer.writeheader()
        writer.writerows(rows)


def emit(text: str, path: Path | None = None) -> None:
    """A script's Markdown result: written to ``path`` when one is given, and printed."""
    if path:
        path.write_text(text)
    print(text, end="")
