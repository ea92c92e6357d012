"""The claws and the masses: the electromagnets, their force law and relays, the claw's
geometry, and how the article's 670 g is distributed."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from springworm_sim.params.fields import check_fields, param


@dataclass(frozen=True)
class Claws:
    """The two flexible claws: a steel sheet with five cantilevers, one magnet on each."""

    sheet_thickness: float = param(0.0007, "m", "article", "0.7 mm stainless sheet", 0.0001, 0.005)
    sheet_modulus: float = param(
        193e9, "Pa", "article", "stainless steel (article: material); handbook E", 1e9, 400e9
    )
    hub_radius: float = param(0.010, "m", "assumed", "bolted centre of the sheet", 0.002, 0.03)
    cantilever_length: float = param(
        0.030,
        "m",
        "assumed",
        "circumferential arm from hub to magnet; soft enough to wrap a 300 mm cylinder",
        0.005,
        0.08,
    )
    cantilever_width: float = param(
        0.0045,
        "m",
        "assumed",
        "arm width: narrow enough that the magnets pull all ten onto the "
        "article's 300 mm cylinder (Fig. 1d; at 5 mm one stays 0.9 mm "
        "off), wide enough for the 20 mm step under every seed (at 4 mm "
        "4 of 12 seeds lose it)",
        0.001,
        0.03,
    )
    magnet_radius_on_claw: float = param(
        0.0237,
        "m",
        "assumed",
        "distance of each magnet centre from the claw centre: "
        "the claws span the robot's 65 mm width",
        0.005,
        0.05,
    )
    magnet_diameter: float = param(0.020, "m", "article", "2 cm micro-electromagnets", 0.005, 0.05)
    magnet_height: float = param(0.010, "m", "assumed", "electromagnet body height", 0.002, 0.03)
    magnet_force: float = param(
        12.8,
        "N",
        "calibrated",
        "pull of one magnet seated on flat steel: the article's 0.5 kg wall "
        "climb falls at 11.8 N; 12.8 N holds it and gives the article's 16 "
        "N on its 500 mm sphere within 10 % (17.3 N, pulled along the "
        "surface at the end plate; docs/claw.md)",
        0.0,
        100.0,
    )
    air_gap_scale: float = param(
        0.0005,
        "m",
        "assumed",
        "air gap g0 at which a magnet's pull falls to a quarter: "
        "F = magnet_force / (1 + g / g0)^2, the magnetic circuit of a pot "
        "magnet whose iron runs near saturation (docs/claw.md): 51 % at "
        "0.2 mm, 11 % at 1 mm",
        1e-6,
        0.01,
    )
    pads_per_magnet: int = param(
        3,
        "1",
        "assumed",
        "contact pads on each magnet's face: 3 seat the face flat on "
        "steel; 1 (at the centre) is the cheaper trade-off",
        1,
        3,
    )
    contact_gap: float = param(
        0.004,
        "m",
        "assumed",
        "range across which a magnet is simulated to pull (beyond it the "
        "force-gap law is under 1.3 % of contact)",
        0.0,
        0.02,
    )
    gap_levels: int = param(
        1,
        "1",
        "assumed",
        "nested air gaps per magnet that carry the force-gap law in the "
        "model, one adhesion actuator each (8: within a factor 1.34 of the "
        "law, and plain MuJoCo pulls as the rollouts do); 1 keeps the law "
        "in Python, where the validated figures hold (docs/claw.md)",
        1,
        24,
    )
    relay_delay: float = param(
        0.012,
        "s",
        "article",
        "relay response < 12 ms; the magnet force follows a first-order lag "
        "that completes 95 % of a switch in this time",
        0.0,
        0.2,
    )
    offset: float = param(
        0.0123,
        "m",
        "assumed",
        "claw centre beyond the plate's outer face; with the claw radius and "
        "plates the robot is 206 mm long",
        0.0,
        0.06,
    )

    def __post_init__(self) -> None:
        check_fields(self, "claws")

    def pull_fraction(self, gap: ArrayLike, curvature: ArrayLike) -> np.ndarray:
        """Fraction of ``magnet_force`` a magnet pulls ``gap`` m off a surface of mean-gap
        curvature ``curvature`` (1/m; 0 flat, 1/R a sphere, 1/(2R) a cylinder)."""
        return self.pull_at(np.maximum(np.asarray(gap, float), 0.0) + self.face_gap(curvature))

    def face_gap(self, curvature: ArrayLike) -> np.ndarray:
        """Mean air gap (m) a flat face of radius r adds on a surface of mean-gap curvature
        ``curvature``: r^2 curvature / 4."""
        gap: np.ndarray = (self.magnet_diameter / 2) ** 2 * np.asarray(curvature, float) / 4
        return gap

    def gap_bands(self) -> tuple[np.ndarray, np.ndarray]:
        """The force-gap law as nested gaps: the outer edge of each band (m, increasing, the
        last ``contact_gap``) and each band's share of ``magnet_force``. A magnet whose nearest
        pad is within band k's edge pulls the shares of bands k and beyond, so the pull steps
        down from the seated force as the gap widens.

        The edges are spaced evenly in log(1 + g / g0), a factor q apart, and each band pulls
        the law's geometric mean over it, so the steps stay within a factor q of the law;
        the first band pulls the seated force, exactly the law at contact.
        """
        n = self.gap_levels
        top = 1.0 + self.contact_gap / self.air_gap_scale
        q = top ** (1.0 / (n - 0.5))
        edge = np.sqrt(q) * q ** np.arange(n)  # 1 + g / g0 at each band's outer edge
        level = np.concatenate([[1.0], 1.0 / (edge[:-1] * edge[1:])])  # pull within each band
        share = level - np.concatenate([level[1:], [0.0]])
        return self.air_gap_scale * (edge - 1.0), share

    def stepped_pull_at(self, air: ArrayLike) -> np.ndarray:
        """Fraction of ``magnet_force`` that the model's nested gaps pull across ``air`` (m):
        the stepped law that ``gap_bands`` builds, for comparing with ``pull_at``."""
        edges, share = self.gap_bands()
        inside = np.asarray(air, float)[..., None] < edges
        pull: np.ndarray = (inside * share).sum(axis=-1)
        return pull

    def pull_at(self, air: ArrayLike) -> np.ndarray:
        """Fraction of ``magnet_force`` across a total air gap ``air`` (m, >= 0; inf: none)."""
        pull: np.ndarray = 1.0 / (1.0 + np.asarray(air, float) / self.air_gap_scale) ** 2
        return pull


@dataclass(frozen=True)
class Masses:
    """How the article's 670 g is distributed."""

    total: float = param(0.670, "kg", "article", "robot mass", 0.1, 5.0)
    head: float = param(
        0.283,
        "kg",
        "article",
        "head claw and motors, lumped at the head plate in the article's FEM",
        0.05,
        2.0,
    )
    magnet: float = param(0.012, "kg", "assumed", "one 2 cm electromagnet", 0.001, 0.1)
    sheet: float = param(0.010, "kg", "assumed", "one claw sheet with its connector", 0.001, 0.1)

    def __post_init__(self) -> None:
        check_fields(self, "masses")

    def claw(self) -> float:
        """Mass of one claw (kg): sheet plus five magnets."""
        return self.sheet + 5 * self.magnet
