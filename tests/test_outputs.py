"""Outputs appear whole or not at all, and a path is checked writable without a trace."""

import pytest

from springworm_sim.outputs import check_writable, write_together


def test_outputs_appear_together_or_not_at_all(tmp_path):
    def fail(path):
        path.write_text("half")
        raise OSError("disk full")

    first, second = tmp_path / "a" / "m.json", tmp_path / "v.gif"
    with pytest.raises(OSError, match="disk full"):
        write_together([(first, lambda p: p.write_text("{}")), (second, fail)])
    assert not first.exists() and not second.exists()
    assert list(tmp_path.iterdir()) == []  # no temporary left, nor the folder made for it
    check_writable("--metrics", tmp_path / "new" / "deeper" / "m.json")  # can be written...
    assert not (tmp_path / "new").exists()  # ...and the probe's folders are gone again
