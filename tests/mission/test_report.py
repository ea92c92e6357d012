"""The inspection report: a short mission (one leg up and back) writes the Markdown page, the
map of the head and the contact sheet, all three or none."""

import imageio.v3 as iio
import pytest

from springworm_sim.cli import main
from springworm_sim.sim.render import use_offscreen_gl


@pytest.fixture(scope="module")
def short_mission(tmp_path_factory):
    """``springworm mission`` up one 40 mm leg and back, with 6 cracks and a report."""
    use_offscreen_gl()
    out = tmp_path_factory.mktemp("mission")
    route = out / "route.txt"
    route.write_text("27.5 8.2\n")  # polar, azimuth (deg): 1.5 degrees up from the start
    args = ["mission", "--scope", "sortie", "--route", str(route), "--cracks", "6", "--seed", "1"]
    args += ["--quiet"]
    args += ["--report", str(out / "r.md"), "--metrics", str(out / "m.json")]
    assert main(args) == 0
    return out


def test_the_report_has_its_metrics_every_weld_and_every_crack(short_mission):
    text = (short_mission / "r.md").read_text()
    for key in ("welds_covered", "weld_coverage_mean", "cracks_placed", "cracks_found"):
        assert f"`{key}`" in text
    assert text.count("| weld_") == 37 + 6  # the weld table, then the crack table
    assert "![the head, each weld coloured by coverage](r.png)" in text
    assert "## Phases" in text


def test_the_report_brings_its_pictures(short_mission):
    for name in ("r.png", "r_welds.png"):
        image = iio.imread(short_mission / name)
        assert image.ndim == 3 and min(image.shape[:2]) > 100, name
