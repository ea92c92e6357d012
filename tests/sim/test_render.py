"""Video frames painted by worker processes are the pictures one renderer paints."""

import mujoco
import numpy as np
import pytest

from springworm_sim.scenes import build_scene
from springworm_sim.sim import render

FRAMES = 6


@pytest.fixture(scope="module")
def recorded(params):
    """A compiled flat scene and six recorded states, the worm moved and turned between them
    (so that each frame is a different picture), 0.04 s apart (one frame each at 25 fps)."""
    model = build_scene("flat", params).spec.compile()
    qpos = np.tile(model.qpos0, (FRAMES, 1))
    qpos[:, 0] += np.linspace(0.0, 0.05, FRAMES)
    qpos[:, 7:] += np.linspace(0.0, 0.05, FRAMES)[:, None]
    return model, np.arange(FRAMES) * 0.04, qpos


@pytest.fixture()
def small_chunks(monkeypatch):
    """Chunks of 2 frames, so that six frames keep two workers busy."""
    monkeypatch.setattr(render, "CHUNK_FRAMES", 2)


def glow(model: mujoco.MjModel, data: mujoco.MjData, scene: mujoco.MjvScene, k: int) -> None:
    """A picklable decoration: a glowing sphere above the worm, higher with each sample."""
    geom = scene.geoms[scene.ngeom]
    mujoco.mjv_initGeom(
        geom,
        mujoco.mjtGeom.mjGEOM_SPHERE,
        np.array([0.02, 0.0, 0.0]),
        data.xpos[1] + [0.0, 0.0, 0.03 + 0.005 * k],
        np.eye(3).ravel(),
        np.array([1.0, 0.0, 1.0, 1.0], np.float32),
    )
    geom.emission = 1.0
    scene.ngeom += 1


def test_frames_painted_by_two_workers_equal_one_renderers_pixel_for_pixel(recorded, small_chunks):
    model, times, qpos = recorded
    serial = list(render.render_frames(model, times, qpos))
    parallel = list(render.paint_parallel(render.replay(model, times, qpos), workers=2))
    assert len(serial) == len(parallel) == FRAMES
    assert len({f.tobytes() for f in serial}) == FRAMES  # six different pictures, in order
    for a, b in zip(serial, parallel, strict=True):
        np.testing.assert_array_equal(a, b)


def test_a_picklable_decoration_is_drawn_by_the_workers(recorded, small_chunks):
    model, times, qpos = recorded
    plain = list(render.render_frames(model, times, qpos))
    serial = list(render.render_frames(model, times, qpos, decorate=glow))
    job = render.replay(model, times, qpos, decorate=glow)
    parallel = list(render.paint_parallel(job, workers=2))
    for a, b, c in zip(serial, parallel, plain, strict=True):
        np.testing.assert_array_equal(a, b)
        assert not np.array_equal(a, c)


def test_a_closure_decoration_is_painted_in_this_process_with_every_sample(recorded, small_chunks):
    """A closure does not pickle: its frames are painted here, and it sees every sample."""
    model, times, qpos = recorded
    seen: list[int] = []

    def record(m: mujoco.MjModel, d: mujoco.MjData, s: mujoco.MjvScene, k: int) -> None:
        seen.append(k)
        glow(m, d, s, k)

    job = render.replay(model, times, qpos, decorate=record)
    frames = list(render.paint_parallel(job, workers=2))
    assert seen == list(range(FRAMES))
    for a, b in zip(frames, render.render_frames(model, times, qpos, decorate=glow), strict=True):
        np.testing.assert_array_equal(a, b)


def test_render_video_writes_every_frame_in_order(recorded, small_chunks, tmp_path):
    import imageio.v3 as iio

    model, times, qpos = recorded
    path = tmp_path / "v.mp4"
    n = render.render_video(model, times, qpos, path, progress=False, workers=2)
    video = list(iio.imiter(path))
    assert n == len(video) == FRAMES
    assert video[0].shape == (480, 640, 3)
    # H.264 is lossy: each decoded frame is nearest to the picture it encodes.
    serial = list(render.render_frames(model, times, qpos))
    for i, frame in enumerate(video):
        errors = [np.abs(frame.astype(int) - s).mean() for s in serial]
        assert int(np.argmin(errors)) == i
