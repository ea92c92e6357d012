"""Fly one sortie of the whole inspection's plan and print its grade.

    python scripts/fly_tour.py PORT INDEX [SEED [SCENE]]   # e.g. 1 10: port 1's last sortie

Plans the article's head by its ports (``mission.campaign.plan_ports``), flies sortie INDEX of
port PORT from its launch plate and back, as ``springworm mission`` flies each (on SCENE, by
default ``rpv``; ``springworm mission --cracks 5 --seed 1`` flies ``rpv:cracks=5,crack_seed=1``
under seed 1), and prints whether it completed, entered and exited, its collisions, rim
contacts and skipped looks, and its simulated time against the plan's estimate.
"""

from __future__ import annotations

import sys

from springworm_sim.mission.campaign import plan_ports
from springworm_sim.mission.run import MissionParams, fly, reactor_scene
from springworm_sim.params import Params
from springworm_sim.scenes import build_scene

SHOWN = (
    "completed",
    "entered",
    "exited",
    "fell",
    "collisions",
    "rim_contacts",
    "looks_skipped",
    "sim_time_s",
    "wall_time_s",
    "return_error_mm",
)


def main(argv: list[str]) -> None:
    """Plan, fly the one sortie, print."""
    port, index = int(argv[0]), int(argv[1])
    seed = int(argv[2]) if len(argv) > 2 else 0
    spec = argv[3] if len(argv) > 3 else "rpv"
    plan = next(p for p in plan_ports(spec, Params()) if p.port == port)
    tour = plan.tours[index]
    scene = reactor_scene(build_scene(plan.spec, Params()))
    limit = MissionParams(max_duration=2 * tour.estimated_s)
    metrics = fly(scene, tour, limit, progress=True, seed=seed).metrics
    print(f"port {port} sortie {index}: estimated {tour.estimated_s:.0f} s")
    for key in SHOWN:
        print(f"  {key}: {metrics[key]}")


if __name__ == "__main__":
    main(sys.argv[1:])
