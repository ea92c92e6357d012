"""How far from its stations the worm really stands when it looks: the survey's tolerances.

    python scripts/look_poses.py PORT INDEX [SEED]     # e.g. 1 1: port 1's second sortie

Flies sortie INDEX of port PORT of the whole inspection's plan (as ``scripts/fly_tour.py``)
and prints, for the looks at each station, the worm's centre off the station along its axis
and across it (mm), and the largest of each: what ``SurveyParams.place_tolerance`` must
cover. A look counts the worm's place before its turn, so one station's later looks also
show how far its turns moved it.
"""

from __future__ import annotations

import sys

import numpy as np

from springworm_sim.mission.campaign import plan_ports
from springworm_sim.mission.run import MissionParams, reactor_scene, run_mission
from springworm_sim.params import Params
from springworm_sim.scenes import build_scene


def main(argv: list[str]) -> None:
    """Plan, fly the one sortie, print each look's offsets."""
    port, index = int(argv[0]), int(argv[1])
    seed = int(argv[2]) if len(argv) > 2 else 0
    plan = next(p for p in plan_ports("rpv", Params()) if p.port == port)
    tour = plan.tours[index]
    scene = reactor_scene(build_scene(plan.spec, Params()))
    traj, _ = run_mission(scene, tour, MissionParams(max_duration=2 * tour.estimated_s), True, seed)
    offsets = []
    for station, centre, axis in traj.info["stances"]:
        normal = centre / np.linalg.norm(centre)
        ahead = axis / np.linalg.norm(axis)
        off = centre - (centre @ normal - station @ normal) * normal - station
        offsets.append((off @ ahead, off @ np.cross(normal, ahead)))
        print(
            f"  look at {np.round(station, 3)}: ahead {offsets[-1][0] * 1e3:6.1f} mm, "
            f"left {offsets[-1][1] * 1e3:6.1f} mm"
        )
    worst = np.abs(np.array(offsets)).max(axis=0) * 1e3
    print(
        f"port {port} sortie {index}: {len(offsets)} looks, worst {worst[0]:.0f} mm along, "
        f"{worst[1]:.0f} mm across; skipped {traj.info['looks_skipped']}, "
        f"shortened {traj.info['looks_shortened']}"
    )


if __name__ == "__main__":
    main(sys.argv[1:])
