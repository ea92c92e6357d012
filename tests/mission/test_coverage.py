"""All-round weld coverage: which parts of a weld ring a camera's poses imaged."""

import math

import numpy as np
import pytest

from springworm_sim.mission.coverage import (
    Camera,
    cracks_found,
    resolving_distance,
    ring_coverage,
    weld_rings,
)
from springworm_sim.mission.inspection import Optics
from springworm_sim.params import ParamError
from springworm_sim.scenes.vessel import (
    CRACK_LENGTH,
    CRACK_WIDTH,
    Crack,
    place_cracks,
    vessel_layout,
)
from tests.mission.layouts import SMALL, look_at

LAYOUT = vessel_layout(SMALL)
TOP = int(np.argmax(LAYOUT.feet[:, 2]))  # the nozzle at the pole: its neighbours stand round it


def _circle(k: int, distance: float, height: float, views: int) -> tuple[np.ndarray, np.ndarray]:
    """Camera poses on a horizontal circle round nozzle k's axis, ``distance`` from its weld
    ring's centre line and ``height`` above its foot, each looking at the nearest ring point."""
    centre, foot = LAYOUT.axes[k], LAYOUT.feet[k]
    angles = 2 * math.pi * np.arange(views) / views
    ring_r = LAYOUT.weld_radius
    eyes, frames = [], []
    for a in angles:
        out = np.array([math.cos(a), math.sin(a)])
        target = np.array([*(centre + ring_r * out), foot[2]])
        eye = np.array([*(centre + (ring_r + distance) * out), foot[2] + height])
        eyes.append(eye)
        frames.append(look_at(eye, target))
    return np.array(eyes), np.array(frames)


def test_the_rings_lie_on_the_head_round_each_nozzle():
    rings = weld_rings(LAYOUT, 36)
    radius = np.linalg.norm(rings.points[..., :2] - LAYOUT.axes[:, None], axis=2)
    assert np.allclose(radius, LAYOUT.weld_radius)
    assert np.allclose(np.linalg.norm(rings.points, axis=2), LAYOUT.head_radius)
    assert np.allclose(np.linalg.norm(rings.normals, axis=2), 1.0)


def test_a_camera_that_goes_round_a_nozzle_covers_its_whole_ring():
    """Twelve views round the top nozzle at 80 mm, 50 mm up: every point of its ring imaged."""
    covered = ring_coverage(*_circle(TOP, 0.08, 0.05, 12), LAYOUT)
    assert covered[TOP].all()


def test_one_view_sees_the_near_side_of_a_ring_only():
    """Its own nozzle hides the far side: one view covers under half the ring, but some."""
    eyes, frames = _circle(TOP, 0.08, 0.05, 12)
    fraction = ring_coverage(eyes[:1], frames[:1], LAYOUT)[TOP].mean()
    assert 0.1 < fraction < 0.5, fraction


@pytest.mark.parametrize(
    ("distance", "height", "sharp"),
    [(0.30, 0.05, Camera(focus_max=0.4)), (0.015, 0.01, Camera(focus_min=0.01))],
    ids=["too far", "too near"],
)
def test_a_ring_out_of_focus_is_not_covered(distance, height, sharp):
    """Out of the default focus range nothing is covered; a camera whose range takes that
    distance in covers part of the ring from the same poses."""
    poses = _circle(TOP, distance, height, 12)
    assert not ring_coverage(*poses, LAYOUT)[TOP].any()
    assert ring_coverage(*poses, LAYOUT, camera=sharp)[TOP].any()


def test_the_lamp_must_light_it_and_the_camera_face_it():
    """Looking away (the lamp pointing elsewhere) images nothing; so does a grazing view."""
    eyes, frames = _circle(TOP, 0.08, 0.05, 12)
    away = frames * np.array([-1.0, 1.0, -1.0])  # turned half round about the camera's y axis
    assert not ring_coverage(eyes, away, LAYOUT)[TOP].any()
    grazing = Camera(max_incidence_deg=5.0)
    assert not ring_coverage(eyes, frames, LAYOUT, camera=grazing)[TOP].any()


def test_a_bad_camera_is_refused_with_one_line():
    with pytest.raises(ParamError, match=r"camera\.focus_min: must be below focus_max"):
        Camera(focus_min=0.3)
    with pytest.raises(ParamError, match=r"camera\.ring_points: must be in \[4, 720\]"):
        Camera(ring_points=2)


def test_cracks_are_placed_by_their_seed_on_welds():
    cracks = place_cracks(LAYOUT, 6, seed=3)
    assert cracks == place_cracks(LAYOUT, 6, seed=3) != place_cracks(LAYOUT, 6, seed=4)
    assert len(cracks) == 6 and all(0 <= c.weld < len(LAYOUT.labels) for c in cracks)
    with pytest.raises(ParamError, match="cracks: must be a whole number >= 0"):
        place_cracks(LAYOUT, -1, seed=0)


def test_a_crack_is_found_only_where_its_width_spans_a_few_pixels():
    """A 1 mm crack spans 3 pixels of the 720 px image out to 171 mm: round the nozzle at 80 mm
    it is found, at 185 mm (in focus, but too far) it is not; 2 mm wide, it is found there."""
    crack = Crack(TOP, 0.3, CRACK_LENGTH, CRACK_WIDTH)
    assert resolving_distance(CRACK_WIDTH, Optics(), Camera()) == pytest.approx(0.171, abs=1e-3)
    near, far = _circle(TOP, 0.08, 0.05, 12), _circle(TOP, 0.185, 0.05, 12)
    assert cracks_found(*near, LAYOUT, [crack]).all()
    assert not cracks_found(*far, LAYOUT, [crack]).any()
    wide = Crack(TOP, 0.3, CRACK_LENGTH, 2 * CRACK_WIDTH)
    assert cracks_found(*far, LAYOUT, [wide]).all()
