"""The tail claw through the wall climb's first release of the head, under the Python law or
the model's gap bands: each magnet's nearest-pad gap and the pull the tail's actuators apply.

    python scripts/claw_bands.py [--gap-levels 8] [--magnet-force 12.8] [--start 2.6 --end 3.1]

The 0.5 kg wall climb (docs/claw.md, "The force law in the model: gap bands"): under the bands the
tail's upper magnets leave the steel within 0.2 s of the head letting go; under the Python law
(``--gap-levels 1``) they stay.
"""

from __future__ import annotations

import argparse

import numpy as np

from springworm_sim.control.gaits import build_gait
from springworm_sim.params import Params, with_overrides
from springworm_sim.scenes import build_scene
from springworm_sim.sim.simulation import Simulation


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gap-levels", type=int, default=8, help="claws.gap_levels")
    parser.add_argument("--magnet-force", type=float, default=12.8, help="claws.magnet_force, N")
    parser.add_argument("--start", type=float, default=2.6, help="first time shown, s")
    parser.add_argument("--end", type=float, default=3.1, help="last time shown, s")
    args = parser.parse_args()
    params = with_overrides(
        Params(),
        [f"claws.gap_levels={args.gap_levels}", f"claws.magnet_force={args.magnet_force}"],
    )
    sim = Simulation(build_scene("wall", params, payload=0.5))
    gait = build_gait("forward", params)
    sim.settle()
    data, plant = sim.data, sim.plant
    tail = plant.magnets["tail"]
    period = sim.control_every * sim.model.opt.timestep
    print("time s  head tail  tail pull N  tail magnets' gaps, mm (inf: beyond 4 mm)")
    for k in range(round(args.end / period)):
        command = gait(data.time, period, sim.sense())
        sim.apply(command.reel_angles, command.head_on, command.tail_on)
        sim.advance(sim.control_every)
        if data.time >= args.start and k % 4 == 0:
            pulling = data.moment_rownnz[tail] > 0  # the actuators that find steel
            pull = float(data.actuator_force[tail][pulling].sum())
            gaps = np.round(plant.gap[1] * 1000, 2).tolist()
            on = "".join("on   " if plant.on[c] else "off  " for c in ("head", "tail"))
            print(f"{data.time:6.2f}  {on} {pull:9.1f}    {gaps}")


if __name__ == "__main__":
    main()
