"""Offscreen rendering of a model state (software EGL on a headless machine), never in physics.

The package sets ``MUJOCO_GL=egl`` before MuJoCo is first imported (see ``springworm_sim``),
so these functions work on a machine without a display.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from pathlib import Path

import imageio.v3 as iio
import mujoco
import numpy as np
import numpy.typing as npt

from springworm_sim import names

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
    segs = [i for i in range(model.nbody) if model.body(i).name.startswith(names.PREFIX + "seg")]
    if not segs:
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
    """Replay recorded states as RGB frames at ``fps`` of simulated time (the real pace).

    ``camera`` is ``track`` (a free camera that follows the worm) or a model camera's name,
    e.g. the inspection camera ``worm/head_camera``. ``decorate(model, data, scene, k)`` may
    add marker geoms to each frame's scene (``k``: the recorded sample shown).
    """
    use_offscreen_gl()
    data = mujoco.MjData(model)
    frame_times = np.arange(times[0], times[-1] + 1e-9, 1.0 / fps)
    index = np.clip(np.searchsorted(times, frame_times), 0, len(times) - 1)
    with mujoco.Renderer(model, height=height, width=width) as renderer:
        for k in index:
            data.qpos[:] = qpos[k]
            mujoco.mj_forward(model, data)
            cam = tracking_camera(model, data) if camera == "track" else camera
            renderer.update_scene(data, camera=cam)
            # Software GL: shadows and reflections cost ~4x the frame time, so videos skip them.
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
            if decorate is not None:
                decorate(model, data, renderer.scene, int(k))
            yield renderer.render().copy()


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
) -> int:
    """Write ``render_frames`` to mp4 (or gif, by the extension); returns the frame count."""
    from tqdm import tqdm

    n = len(np.arange(times[0], times[-1] + 1e-9, 1.0 / fps))
    frames = list(
        tqdm(
            render_frames(model, times, qpos, camera, width, height, fps, decorate),
            total=n,
            desc="video",
            unit="frame",
            disable=not progress,
            leave=False,
        )
    )
    path = Path(path)
    if path.suffix.lower() == ".gif":
        iio.imwrite(path, np.stack(frames), duration=1000 / fps, loop=0)
    else:
        iio.imwrite(path, np.stack(frames), fps=fps, codec="libx264", macro_block_size=8)
    return len(frames)
