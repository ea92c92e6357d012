"""What the gait controller costs a control update, away from the physics.

Run: python scripts/controller_cost.py [--gait forward] [--duration 20]. Records the observations
of a flat crawl, then replays them through a fresh controller seven times and prints the best
time a call (warm caches: inside the stepping loop a call costs more, as docs/speed.md says).
The controller runs 200 times a simulated second, so 10 us a call is 2 ms of a simulated second.
"""

from __future__ import annotations

import argparse
import time

from springworm_sim.control.gaits import build_gait
from springworm_sim.interfaces import Command, Controller, Observation
from springworm_sim.params import Params
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import build_scene

REPLAYS = 7


class Recorder:
    """A controller that keeps every call's arguments on their way through."""

    def __init__(self, controller: Controller) -> None:
        self.controller = controller
        self.calls: list[tuple[float, float, Observation]] = []
        self.name, self.direction = controller.name, controller.direction

    def __getattr__(self, name: str) -> object:
        return getattr(self.controller, name)

    def __call__(self, t: float, dt: float, obs: Observation) -> Command:
        self.calls.append((t, dt, obs))
        return self.controller(t, dt, obs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gait", default="forward")
    parser.add_argument("--duration", type=float, default=20.0, help="s of crawl recorded")
    args = parser.parse_args()
    params = Params()
    recorder = Recorder(build_gait(args.gait, params))
    rollout(build_scene("flat", params), recorder, args.duration, progress=False)
    best = float("inf")
    for _ in range(REPLAYS):
        controller = build_gait(args.gait, params)
        start = time.perf_counter()
        for t, dt, obs in recorder.calls:
            controller(t, dt, obs)
        best = min(best, (time.perf_counter() - start) / len(recorder.calls))
    print(f"{args.gait}: {best * 1e6:.1f} us a control update ({len(recorder.calls)} replayed)")


if __name__ == "__main__":
    main()
