"""The weld inspection: which welds a camera's track saw well enough, and for how long."""

import math

import numpy as np
import pytest

from springworm_sim.mission import inspection
from springworm_sim.mission.inspection import (
    InspectionParams,
    Optics,
    fixture_hits,
    inspect_welds,
    looked_at,
)
from springworm_sim.scenes.vessel import RpvGeometry, VesselLayout, vessel_layout
from tests.mission.layouts import SMALL, look_at, with_nozzles


def _weld_views(layout: VesselLayout) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """A camera's track past the welds of ``SMALL`` with an extra nozzle by weld_4_2: (camera
    position, frame, seconds) a segment, each one case of seen well enough or not."""
    weld = {name: layout.feet[k] for k, name in enumerate(layout.weld_names)}
    n = {name: layout.normals[k] for k, name in enumerate(layout.weld_names)}

    def above(name: str, back: float, up: float) -> np.ndarray:
        """A point ``back`` m from the weld along the head, away from the pole, and ``up``
        along the normal."""
        out = np.array([*weld[name][:2], 0.0])
        out -= (out @ n[name]) * n[name]
        return weld[name] + back * out / np.linalg.norm(out) + up * n[name]

    segments = []  # (camera position, frame, seconds)

    def hold(eye: np.ndarray, target: np.ndarray, seconds: float) -> None:
        segments.append((eye, look_at(eye, target), seconds))

    hold(above("weld_3_2", 0.12, 0.08), weld["weld_3_2"], 2.0)  # good: inspected
    hold(above("weld_4_2", 0.12, 0.08), weld["weld_4_2"], 0.5)  # too briefly
    hold(above("weld_1_2", 0.35, 0.10), weld["weld_1_2"], 3.0)  # too far
    hold(above("weld_2_1", 0.15, 0.08), weld["weld_2_1"] + [0, 0, 1.0], 3.0)  # looks away
    hold(above("weld_2_3", 0.15, 0.006), weld["weld_2_3"], 3.0)  # edge-on: too steep
    hold(above("weld_3_4", 0.12, 0.08), weld["weld_3_4"], 0.6)  # twice 0.6 s: 1.2 s in all
    hold(weld["weld_3_1"] + [0.0, 0.0, 0.3], weld["weld_3_1"] + [0.3, 0, 1.0], 1.0)  # upwards
    hold(above("weld_3_4", 0.12, 0.08), weld["weld_3_4"], 0.6)
    # Behind the extra nozzle (whose own weld, right below, the camera sees well).
    hold(weld["weld_4_2"] + [0.0, 0.2, 0.08], weld["weld_4_2"], 3.0)
    return segments


def _sampled(segments: list[tuple[np.ndarray, np.ndarray, float]]) -> tuple[list, list, list]:
    """The track's times, camera positions and frames every 50 ms; at the end, out of sight."""
    rate = 0.05
    times, positions, frames = [], [], []
    t = 0.0
    for eye, frame, seconds in segments:
        for _ in range(round(seconds / rate)):
            times.append(t)
            positions.append(eye)
            frames.append(frame)
            t += rate
    times.append(t)
    positions.append(segments[-1][0] + [0, 0, 5.0])  # the end: out of sight
    frames.append(segments[-1][1])
    return times, positions, frames


def test_inspection_counts_the_welds_seen_well_enough():
    # An extra nozzle stands between weld_4_2 and the last view of it.
    layout = with_nozzles(vessel_layout(SMALL), np.array([[2 * SMALL.nozzle_pitch, 0.1]]))
    names_ = list(layout.weld_names)
    segments = _weld_views(layout)
    times, positions, frames = _sampled(segments)
    results = inspect_welds(np.array(times), np.array(positions), np.array(frames), layout)
    by_name = {r.name: r for r in results}
    assert {r.name for r in results if r.inspected} == {"weld_3_2", "weld_3_4", "weld_extra0"}
    assert by_name["weld_3_2"].seen_s == pytest.approx(2.0)
    assert by_name["weld_3_4"].seen_s == pytest.approx(1.2)
    assert by_name["weld_4_2"].seen_s == pytest.approx(0.5)  # not from behind the nozzle
    assert by_name["weld_1_2"].seen_s == 0 and by_name["weld_1_2"].closest_m > 0.25
    assert by_name["weld_2_1"].seen_s == 0 and by_name["weld_2_3"].seen_s == 0
    assert by_name["weld_3_2"].closest_m == pytest.approx(math.hypot(0.12, 0.08))
    # Without the occlusion check, the hidden weld counts.
    free = inspect_welds(
        np.array(times),
        np.array(positions),
        np.array(frames),
        layout,
        params=InspectionParams(occlusion=False),
    )
    assert {r.name for r in free if r.inspected} == {
        "weld_3_2",
        "weld_3_4",
        "weld_4_2",
        "weld_extra0",
    }
    # Looked at off the image centre, still seen; a narrow lamp beam leaves it dark.
    eye, frame, _ = segments[0]
    k = names_.index("weld_3_2")
    assert looked_at(eye, frame, layout) == k
    turned = look_at(eye, layout.feet[k] + np.array([0.0, 0.05, 0.0]))  # 19 deg off
    assert looked_at(eye, turned, layout) == k
    assert looked_at(eye, turned, layout, Optics(lamp_cutoff=math.radians(3.0))) is None
    assert looked_at(segments[6][0], segments[6][1], layout) is None


def test_the_fixtures_guides_hide_what_lies_beyond_them_lower_than_their_top():
    """From the middle of the deck, a point beside the shelf beyond a guide is hidden when
    the sight line crosses the guide lower than its 45 mm top, and seen over it when higher;
    without the fixture nothing is hidden."""
    layout = vessel_layout(RpvGeometry(entry=1))
    port = layout.port
    across = np.cross([0.0, 0.0, 1.0], port.inward)
    camera = port.at(port.wall_inner - 0.05, 0.03)  # 30 mm up
    low = port.at(port.wall_inner - 0.1, 0.01) + 0.1 * across  # 100 mm aside, 10 mm up
    high = port.at(port.wall_inner - 0.1, 0.2) + 0.1 * across
    cameras, targets = np.array([camera, camera]), np.array([low, high])
    assert fixture_hits(layout, cameras, targets).tolist() == [True, False]
    bare = vessel_layout(RpvGeometry())
    assert not fixture_hits(bare, cameras, targets).any()


def test_a_long_path_is_checked_in_batches_with_the_same_result(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """30 000 poses looking at the welds: the batched check gives what one pass over all gives,
    bit for bit, in a fraction of its memory (a whole inspection's 1.7 million poses in one
    pass took over 5 GB)."""
    import tracemalloc

    layout = vessel_layout(RpvGeometry())
    rng = np.random.default_rng(0)
    k = rng.integers(len(layout.feet), size=30_000)
    eyes = layout.feet[k] + 0.25 * layout.normals[k] + rng.normal(0, 0.02, (len(k), 3))
    frames = np.array([look_at(e, layout.feet[j]) for e, j in zip(eyes, k, strict=True)])
    peaks, results = [], []
    for batch in (inspection.POSES_AT_ONCE, len(k)):
        monkeypatch.setattr(inspection, "POSES_AT_ONCE", batch)
        tracemalloc.start()
        results.append(inspection.seen(eyes, frames, layout))
        peaks.append(tracemalloc.get_traced_memory()[1])
        tracemalloc.stop()
    (visible, off_axis), (visible_1, off_axis_1) = results
    assert visible.sum() > 5_000  # the welds are in view
    np.testing.assert_array_equal(visible, visible_1)
    np.testing.assert_array_equal(off_axis, off_axis_1)
    assert peaks[0] < peaks[1] / 3
