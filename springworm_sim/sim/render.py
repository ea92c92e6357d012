"""Offscreen rendering of a model state (software EGL on a headless machine), never in physics.

The package sets ``MUJOCO_GL=egl`` before MuJoCo is first imported (see ``springworm_sim``),
so these functions work on a machine without a display.
"""

from __future__ import annotations

import copy
import math
import multiprocessing
import os
import pickle
from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import imageio.v3 as iio
import mujoco
import numpy as np
import numpy.typing as npt

Image = npt.NDArray[np.uint8]
"""An RGB image, (height, width, 3)."""


def use_offscreen_gl() -> None:
    """Render with EGL on a machine without a display, even if MuJoCo was imported first.

    MuJoCo chooses its GL backend when first imported (from ``MUJOCO_GL``); a script that
    imported mujoco before this package gets GLFW, which needs a display. A backend the user
    chose explicitly is left alone.
    """
    if os.environ.get("DISPLAY") or os.environ.get("MUJOCO_GL", "egl") not in ("", "egl"):
        return
    from mujoco.egl import GLContext
    from mujoco.rendering.classic import gl_context

    os.environ["MUJOCO_GL"] = "egl"
    gl_context.GLContext = GLContext


def tracking_camera(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    distance: float = 0.42,
    azimuth: float = 135.0,
    elevation: float = -25.0,
) -> mujoco.MjvCamera:
    """A free camera looking at the worm's middle segment from a three-quarter view."""
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    mid = data.xpos[_middle_body(model)]
    cam.lookat[:] = mid
    cam.distance, cam.azimuth, cam.elevation = distance, azimuth, elevation
    return cam


def _middle_body(model: mujoco.MjModel) -> int:
    """Id of the middle backbone segment (the worm's centre, whatever its segment count)."""
    segs = [i for i in range(model.nbody) if model.body(i).name.startswith("seg")]
    return segs[len(segs) // 2]


def render_frame(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    width: int = 960,
    height: int = 720,
    camera: mujoco.MjvCamera | str | None = None,
) -> Image:
    """RGB image (height, width, 3) of the current state from ``camera`` (default: tracking)."""
    use_offscreen_gl()
    cam = tracking_camera(model, data) if camera is None else camera
    with mujoco.Renderer(model, height=height, width=width) as renderer:
        renderer.update_scene(data, camera=cam)
        image: Image = renderer.render().copy()
        return image


def save_png(image: Image, path: str | Path) -> None:
    """Write an RGB image as PNG."""
    iio.imwrite(path, image)


Decorate = Callable[[mujoco.MjModel, mujoco.MjData, mujoco.MjvScene, int], None]

# Round shapes' tessellation in a video frame, per 640 px of its width (MuJoCo's default is 28
# slices, 16 stacks): at 640x480 the same picture (0.25 % of the pixels differ by more than 8 of
# 255 levels, all at shapes' edges), painted 1.4x faster in software GL (docs/speed.md).
SLICES_PER_640 = 16
CHUNK_FRAMES = 25
"""Frames a render worker paints per task: few enough to keep every core busy to the end,
many enough that sending them back costs little beside painting them."""


@dataclass(frozen=True)
class Replay:
    """Recorded states to paint, one a frame; picklable, so that worker processes can paint
    them too (a ``decorate`` that pickles, such as a module-level function or an instance of
    a module-level class, goes with it; a closure does not)."""

    model: mujoco.MjModel
    qpos: npt.NDArray[np.float64]  # (frames, nq): the state each frame shows
    samples: npt.NDArray[np.int64]  # (frames,): the recorded sample each frame shows
    camera: str = "track"
    width: int = 640
    height: int = 480
    decorate: Decorate | None = None


def replay(
    model: mujoco.MjModel,
    times: npt.NDArray[np.float64],
    qpos: npt.NDArray[np.float64],
    camera: str = "track",
    width: int = 640,
    height: int = 480,
    fps: int = 25,
    decorate: Decorate | None = None,
) -> Replay:
    """The recorded states shown at ``fps`` of simulated time (the real pace), as
    ``render_frames`` takes them."""
    frame_times = np.arange(times[0], times[-1] + 1e-9, 1.0 / fps)
    samples = np.clip(np.searchsorted(times, frame_times), 0, len(times) - 1)
    return Replay(model, qpos[samples], samples, camera, width, height, decorate)


class _Painter:
    """One offscreen renderer painting a ``Replay``'s frames, in this process or a worker."""

    def __init__(self, job: Replay) -> None:
        use_offscreen_gl()
        self.job = job
        self.data = mujoco.MjData(job.model)
        model = copy.copy(job.model)  # the caller's model keeps its own tessellation
        quality = model.vis.quality
        quality.numslices = min(quality.numslices, SLICES_PER_640 * math.ceil(job.width / 640))
        quality.numstacks = min(quality.numstacks, quality.numslices // 2)
        self.renderer = mujoco.Renderer(model, height=job.height, width=job.width)

    def paint(self, frame: int) -> Image:
        """The RGB image of frame ``frame``: positions only (a picture needs no velocities,
        forces or sensors), and without shadows and reflections, which cost ~4x the frame
        time in software GL."""
        job, data, renderer = self.job, self.data, self.renderer
        data.qpos[:] = job.qpos[frame]
        mujoco.mj_fwdPosition(job.model, data)
        cam = tracking_camera(job.model, data) if job.camera == "track" else job.camera
        renderer.update_scene(data, camera=cam)
        renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
        renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
        if job.decorate is not None:
            job.decorate(job.model, data, renderer.scene, int(job.samples[frame]))
        image: Image = renderer.render()  # a new array each call
        return image

    def close(self) -> None:
        """Free the GL context."""
        self.renderer.close()


def render_frames(
    model: mujoco.MjModel,
    times: npt.NDArray[np.float64],
    qpos: npt.NDArray[np.float64],
    camera: str = "track",
    width: int = 640,
    height: int = 480,
    fps: int = 25,
    decorate: Decorate | None = None,
) -> Iterator[Image]:
    """Replay recorded states as RGB frames at ``fps`` of simulated time (the real pace), one
    at a time in this process.

    ``camera`` is ``track`` (a free camera that follows the worm) or a model camera's name,
    e.g. the inspection camera ``head_camera``. ``decorate(model, data, scene, k)`` may
    add marker geoms to each frame's scene (``k``: the recorded sample shown).
    """
    yield from _serial(replay(model, times, qpos, camera, width, height, fps, decorate))


def _serial(job: Replay) -> Iterator[Image]:
    """The replay's frames painted in this process."""
    painter = _Painter(job)
    try:
        yield from (painter.paint(i) for i in range(len(job.samples)))
    finally:
        painter.close()


def paint_parallel(job: Replay, workers: int | None = None) -> Iterator[Image]:
    """The replay's frames in order, painted by ``workers`` processes (default: every core
    this process may use), each with its own renderer and a copy of the model, in chunks of
    ``CHUNK_FRAMES`` consecutive frames. A decoration that does not pickle, or a replay too
    short to share, is painted in this process. The workers are spawned: they import the
    caller's main module, so a script that renders keeps its work under
    ``if __name__ == "__main__":``."""
    n = len(job.samples)
    chunks = [range(a, min(a + CHUNK_FRAMES, n)) for a in range(0, n, CHUNK_FRAMES)]
    workers = min(workers or len(os.sched_getaffinity(0)), len(chunks))
    if workers <= 1 or not _pickles(job.decorate):
        yield from _serial(job)
        return
    # Spawned, not forked: a forked child would inherit this process's GL state, if any.
    with ProcessPoolExecutor(
        workers, multiprocessing.get_context("spawn"), _start_worker, (job,)
    ) as pool:
        for frames in pool.map(_paint_chunk, chunks):
            yield from frames


def _pickles(decorate: Decorate | None) -> bool:
    """Whether a decoration can be sent to a worker process."""
    try:
        pickle.dumps(decorate)
    except (pickle.PicklingError, AttributeError, TypeError):
        return False
    return True


_painter: _Painter | None = None
"""A worker process's painter, made once by ``_start_worker``."""


def _start_worker(job: Replay) -> None:
    """Make this worker's renderer (``paint_parallel``'s pool initializer)."""
    global _painter
    _painter = _Painter(job)


def _paint_chunk(frames: range) -> Image:
    """A worker's chunk of consecutive frames, stacked (frames, height, width, 3)."""
    assert _painter is not None, "paint_parallel's worker was not started"
    return np.stack([_painter.paint(i) for i in frames])


def render_video(
    model: mujoco.MjModel,
    times: npt.NDArray[np.float64],
    qpos: npt.NDArray[np.float64],
    path: str | Path,
    camera: str = "track",
    width: int = 640,
    height: int = 480,
    fps: int = 25,
    progress: bool = True,
    decorate: Decorate | None = None,
    workers: int | None = 1,
) -> int:
    """Write ``render_frames``' pictures to mp4 (or gif, by the extension), painted by
    ``workers`` processes (``paint_parallel``; None: every core); returns the frame count. The
    mp4 is encoded by ffmpeg's own process as the frames come. One worker paints in this
    process; more are spawned, and import the caller's main module, which must then keep its
    work under ``if __name__ == "__main__":`` (the command line does)."""
    import imageio.v2 as iio2
    from tqdm import tqdm

    job = replay(model, times, qpos, camera, width, height, fps, decorate)
    frames = tqdm(
        paint_parallel(job, workers),
        total=len(job.samples),
        desc="video",
        unit="frame",
        disable=not progress,
        leave=False,
    )
    path = Path(path)
    if path.suffix.lower() == ".gif":
        iio.imwrite(path, np.stack(list(frames)), duration=1000 / fps, loop=0)
        return len(job.samples)
    writer = iio2.get_writer(path, fps=fps, codec="libx264", macro_block_size=8)
    try:
        for frame in frames:
            writer.append_data(frame)
    finally:
        writer.close()
    return len(job.samples)
