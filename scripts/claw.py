"""The claw against the article's adsorption observations, and a plot of its force law.

Run: python scripts/claw.py [--params FILE] [--plot docs/force_law.png]. Prints the pull-off
forces (along the surface at the end plate, the reading of the article's 16 N, and straight off)
on the 500 mm sphere, the RPV head and flat steel, and how far each magnet ends up from the
300 mm cylinder of Fig. 1d, under the parameters given and under a short-reach law (g0 0.1 mm)
for comparison; the plot shows a magnet's pull against the air gap beside what its cantilever
takes to bend that far. About 40 s on one core. docs/claw.md explains the figures.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from springworm_sim.params import Params, load_params, with_overrides
from springworm_sim.robot.claws import cantilever_stiffness, magnet_arm
from springworm_sim.sim.claw_rig import gaps_on_cylinder, pull_off_force

SHORT_REACH = ["claws.air_gap_scale=0.0001"]  # the law fitted before to a normal 16 N
SURFACES = (("500 mm sphere", 0.25), ("RPV head (R 2178 mm)", 2.178), ("flat steel", None))


def report(params: Params, label: str) -> None:
    """Print one claw's pull-off forces and Fig. 1d gaps as Markdown rows."""
    for name, radius in SURFACES:
        drag = pull_off_force(params, radius)
        normal = pull_off_force(params, radius, load="normal")
        print(f"| {label} | {name} | {drag:.1f} | {normal:.1f} |")
    gaps = gaps_on_cylinder(params, force_law=True) * 1e3
    print(
        f"| {label} | Fig. 1d: magnets within 0.25 mm | {int((gaps < 0.25).sum())} of 10 | "
        f"furthest {gaps.max():.2f} mm |"
    )


def plot(params: Params, path: Path) -> None:
    """A magnet's pull against the gap, under this law and the short-reach one, and the force
    its cantilever needs to bend down from a start 1 mm off (pull-in where the pull is above)."""
    gap = np.linspace(0.0, 2e-3, 201)
    k_tip = cantilever_stiffness(params) / magnet_arm(params) ** 2
    short = with_overrides(params, SHORT_REACH)
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for claws, style in ((params.claws, "-"), (short.claws, "--")):
        pull = claws.magnet_force * claws.pull_fraction(gap, 0.0)
        ax.plot(
            gap * 1e3,
            pull,
            style,
            color="tab:blue",
            label=f"magnet pull, g0 {claws.air_gap_scale * 1e3:.1f} mm",
        )
    start = 1e-3
    ax.plot(
        gap[gap <= start] * 1e3,
        k_tip * (start - gap[gap <= start]),
        color="tab:red",
        label=f"cantilever from 1 mm off ({k_tip / 1e3:.1f} kN/m at the magnet)",
    )
    ax.set(
        xlabel="air gap (mm)",
        ylabel="force (N)",
        ylim=(0, params.claws.magnet_force * 1.05),
        title="A claw magnet's pull against the gap",
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--params", help="TOML parameter file (defaults otherwise)")
    parser.add_argument("--plot", type=Path, help="write the force-law plot here (PNG)")
    args = parser.parse_args()
    params = load_params(args.params) if args.params else Params()
    print("| law | surface | along the surface at the plate N | straight off N |")
    print("|---|---|---|---|")
    report(params, "this claw")
    report(with_overrides(params, SHORT_REACH), "g0 0.1 mm")
    if args.plot:
        plot(params, args.plot)
        print(f"wrote {args.plot}")


if __name__ == "__main__":
    main()
