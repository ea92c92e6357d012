"""The mission pictures in docs/mission.md: the route's overview and a head-camera frame of a weld.

Runs the mission (``--scene``, by default the shorter one from 17 degrees), then renders from the
recording: ``docs/mission_overview.png`` (the planned route in yellow, the worm's track in
cyan, from the overview camera with a render-only light: the vessel is dark) and
``docs/mission_weld.png`` (the head camera, lit by the head lamp only, at the moment it looks
most squarely at a weld, the weld marked). Usage: ``python scripts/mission_figures.py``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import mujoco
import numpy as np

from springworm_sim.mission.inspection import seen
from springworm_sim.mission.route import plan_route
from springworm_sim.mission.run import HEAD_CAMERA, run_mission, surface_point, weld_marker
from springworm_sim.params import Params
from springworm_sim.scenes import build_scene
from springworm_sim.sim.metrics import body_centre
from springworm_sim.sim.render import Decorate, render_frames, save_png

ROUTE_RGBA, TRACK_RGBA = (1.0, 0.85, 0.0, 1.0), (0.0, 0.9, 1.0, 1.0)


def dots(points: np.ndarray, rgba: tuple[float, ...], radius: float = 0.006) -> Decorate:
    """A decoration drawing small glowing spheres at ``points``."""

    def decorate(
        model: mujoco.MjModel, data: mujoco.MjData, vscene: mujoco.MjvScene, k: int
    ) -> None:
        for p in points:
            if vscene.ngeom >= vscene.maxgeom:
                return
            geom = vscene.geoms[vscene.ngeom]
            mujoco.mjv_initGeom(
                geom,
                mujoco.mjtGeom.mjGEOM_SPHERE,
                np.array([radius, 0, 0]),
                p,
                np.eye(3).ravel(),
                np.array(rgba, np.float32),
            )
            geom.emission = 1.0
            vscene.ngeom += 1

    return decorate


def _raised(points: np.ndarray, height: float) -> np.ndarray:
    """Points on the head moved ``height`` out along its normal (so the dots show)."""
    return points * (1 + height / np.linalg.norm(points, axis=1, keepdims=True))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene", default="rpv:start_deg=17")
    parser.add_argument("--out", type=Path, default=Path("docs"))
    args = parser.parse_args()
    scene = build_scene(args.scene, Params())
    route = plan_route(scene.vessel)
    traj, views = run_mission(scene, route)
    model = scene.spec.compile()

    planned = _raised(route.centreline(0.02), 0.004)
    track = _raised(surface_point(scene, body_centre(traj))[::200], 0.008)
    route_dots, track_dots = dots(planned, ROUTE_RGBA), dots(track, TRACK_RGBA, 0.005)
    model.vis.headlight.ambient[:] = 0.35
    model.vis.headlight.diffuse[:] = 0.6
    last = len(traj.time) - 1

    def both(m, d, vscene, k):
        route_dots(m, d, vscene, k)
        track_dots(m, d, vscene, k)

    overview = next(
        render_frames(
            model, traj.time[last:], traj.qpos[last:], "overview", 1280, 960, decorate=both
        )
    )
    save_png(overview, args.out / "mission_overview.png")

    dark = scene.spec.compile()
    visible, off_axis = seen(views.positions, views.frames, scene.vessel)
    score = np.where(visible, off_axis, np.inf).min(axis=1)
    best = int(np.argmin(score))
    mark = weld_marker(scene, views)
    frame = next(
        render_frames(
            dark,
            traj.time[best : best + 1],
            traj.qpos[best : best + 1],
            HEAD_CAMERA,
            1280,
            960,
            decorate=lambda m, d, v, k: mark(m, d, v, best + k),
        )
    )
    save_png(frame, args.out / "mission_weld.png")
    print(
        args.out / "mission_overview.png",
        args.out / "mission_weld.png",
        f"(weld frame at t = {traj.time[best]:.1f} s)",
    )


if __name__ == "__main__":
    main()
