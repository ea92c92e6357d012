"""How fast a video frame paints under MuJoCo's default tessellation and the frame-sized one
that videos use (`sim.render.SLICES_PER_640`), and how much the picture changes.

    MUJOCO_GL=egl python scripts/render_speed.py [--frames 40]

Paints the flat scene's start from the tracking camera at 640x480 as a video frame is painted
(no shadows or reflections), the two settings interleaved twice, and prints the frames a second
and the pixels that differ between the two pictures.
"""

from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np

from springworm_sim.params import Params
from springworm_sim.scenes import build_scene
from springworm_sim.sim.render import SLICES_PER_640, tracking_camera, use_offscreen_gl


def paint(
    model: mujoco.MjModel, data: mujoco.MjData, slices: int, frames: int
) -> tuple[float, np.ndarray]:
    """Frames a second painting ``frames`` frames with ``slices`` slices (half as many stacks),
    and the last picture."""
    model.vis.quality.numslices, model.vis.quality.numstacks = slices, slices // 2
    with mujoco.Renderer(model, height=480, width=640) as renderer:
        camera = tracking_camera(model, data)
        image = np.zeros((480, 640, 3), np.uint8)
        start = 0.0
        for k in range(frames + 1):  # the first paints untimed: it builds the context's meshes
            if k == 1:
                start = time.perf_counter()
            renderer.update_scene(data, camera=camera)
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
            image = renderer.render()
        return frames / (time.perf_counter() - start), image


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=40, help="frames timed per pass")
    args = parser.parse_args()
    use_offscreen_gl()
    model = build_scene("flat", Params()).spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    default = model.vis.quality.numslices
    rates: dict[int, list[float]] = {default: [], SLICES_PER_640: []}
    images = {}
    for _ in range(2):
        for slices in rates:
            rate, images[slices] = paint(model, data, slices, args.frames)
            rates[slices].append(rate)
    for slices, passes in rates.items():
        print(f"{slices} slices: {', '.join(f'{r:.1f}' for r in passes)} frames/s")
    diff = np.abs(images[default].astype(int) - images[SLICES_PER_640]).max(axis=2)
    print(
        f"pixels differing by more than 8 of 255 levels: {(diff > 8).sum()} "
        f"({100 * (diff > 8).mean():.2f} %), mean difference {diff.mean():.3f}"
    )


if __name__ == "__main__":
    main()
