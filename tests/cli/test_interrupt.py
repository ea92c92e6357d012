"""A command stopped by Ctrl-C or SIGTERM leaves no output, not even half of one, and says so
in one line, with the shell's exit status for the signal."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from springworm_sim import outputs
from springworm_sim.cli import EXIT_INTERRUPTED, EXIT_TERMINATED, main


def _tree(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


@pytest.mark.parametrize(
    ("signum", "status", "name"),
    [(signal.SIGTERM, EXIT_TERMINATED, "SIGTERM"), (signal.SIGINT, EXIT_INTERRUPTED, "Ctrl-C")],
)
def test_a_signal_while_an_output_is_written_leaves_none(
    signum: int,
    status: int,
    name: str,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """The signal arrives half way through writing the metrics file (its first half on disk):
    the command stops with one line, and neither the file nor its temporary is left."""

    def half_then_signal(path: Path, data: object) -> None:
        path.write_text('{"half": ')
        os.kill(os.getpid(), signum)
        time.sleep(5)  # the handler raises before this ends
        raise AssertionError("the signal did not stop the write")

    monkeypatch.setattr(outputs, "write_json", half_then_signal)
    # Ctrl-C raises KeyboardInterrupt, as in a terminal: a job started in the background (as
    # CI starts this) inherits SIGINT ignored.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    sigterm = signal.getsignal(signal.SIGTERM)
    out = tmp_path / "out"
    argv = ["rollout", "--scene", "flat", "--gait", "hold", "--duration", "0.01", "--quiet"]
    try:
        assert main([*argv, "--metrics", str(out / "m.json")]) == status
    finally:
        signal.signal(signal.SIGINT, previous)
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and f"stopped by {name}: no output written" in lines[0], lines
    assert _tree(tmp_path) == []
    assert signal.getsignal(signal.SIGTERM) == sigterm  # the handler is put back


def test_sigterm_stops_a_running_rollout_with_nothing_written(tmp_path: Path) -> None:
    """``springworm rollout`` in its own process, sent SIGTERM while it runs: exit 143, one
    line, an empty folder."""
    out = tmp_path / "out"
    command = [
        *(sys.executable, "-m", "springworm_sim.cli", "rollout", "--scene", "flat"),
        *("--gait", "forward", "--duration", "60", "--quiet"),
        *("--metrics", str(out / "m.json"), "--video", str(out / "v.mp4")),
    ]
    proc = subprocess.Popen(command, stderr=subprocess.PIPE, text=True)
    time.sleep(6)  # imports, the build and a few simulated seconds
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == EXIT_TERMINATED
    assert err.strip().splitlines()[-1].endswith("--resume goes on)"), err
    assert _tree(tmp_path) == []
