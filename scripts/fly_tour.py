"""Fly one sortie of the whole inspection's plan: its grade, and where the worm stood to look.

    python scripts/fly_tour.py PORT INDEX [SEED [SCENE]]   # e.g. 1 10: port 1's last sortie

Plans the article's head by its ports (``mission.campaign.plan_ports``) and flies sortie INDEX
of port PORT from its launch plate and back as ``springworm mission`` flies each
(``campaign.fly_sortie``; on SCENE, by default ``rpv``: ``springworm mission --cracks 5 --seed
1`` flies ``rpv:cracks=5,crack_seed=1`` under seed 1). Prints, for each look, the worm's centre
off its station along the worm's axis and across it (mm; a look counts the place before its
turn, so a station's later looks show how far its turns moved the worm) and the largest of
each, which ``SurveyParams.place_tolerance`` must cover; then whether the sortie completed,
entered and exited, its collisions, rim contacts and skipped looks, and its simulated time
against the plan's estimate.
"""

from __future__ import annotations

import sys

import numpy as np

from springworm_sim.mission.campaign import fly_sortie, plan_ports
from springworm_sim.params import Params

SHOWN = (
    "completed",
    "entered",
    "exited",
    "fell",
    "collisions",
    "rim_contacts",
    "looks_skipped",
    "looks_shortened",
    "sim_time_s",
    "wall_time_s",
    "return_error_mm",
)


def stance_offsets(stances: list[tuple[np.ndarray, np.ndarray, np.ndarray]]) -> np.ndarray:
    """Each look's (station, centre, axis): the centre off the station along the axis and
    across it (n, 2; m), on the head's tangent plane at the centre."""
    offsets = []
    for station, centre, axis in stances:
        normal = centre / np.linalg.norm(centre)
        ahead = axis / np.linalg.norm(axis)
        off = centre - (centre @ normal - station @ normal) * normal - station
        offsets.append((off @ ahead, off @ np.cross(normal, ahead)))
    return np.array(offsets).reshape(-1, 2)


def main(argv: list[str]) -> None:
    """Plan, fly the one sortie, print its looks' offsets and its grade."""
    port, index = int(argv[0]), int(argv[1])
    seed = int(argv[2]) if len(argv) > 2 else 0
    spec = argv[3] if len(argv) > 3 else "rpv"
    plan = next(p for p in plan_ports(spec, Params()) if p.port == port)
    tour = plan.tours[index]
    run = fly_sortie(plan.spec, Params(), tour, seed=seed, progress=True)
    stances = run.traj.info["stances"]
    offsets = stance_offsets(stances)
    for (station, _, _), (ahead, left) in zip(stances, offsets, strict=True):
        where = np.round(station, 3)
        print(f"  look at {where}: ahead {ahead * 1e3:6.1f} mm, left {left * 1e3:6.1f} mm")
    worst = np.abs(offsets).max(axis=0, initial=0.0) * 1e3
    print(
        f"port {port} sortie {index}: estimated {tour.estimated_s:.0f} s; {len(offsets)} looks, "
        f"worst {worst[0]:.0f} mm along, {worst[1]:.0f} mm across"
    )
    for key in SHOWN:
        print(f"  {key}: {run.metrics[key]}")


if __name__ == "__main__":
    main(sys.argv[1:])
