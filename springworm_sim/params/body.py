"""The spring backbone and its cables: the rectangular helix, its plates, and the four cables on
their reels."""

from __future__ import annotations

import math
from dataclasses import dataclass

from springworm_sim.params.fields import ParamError, check_fields, param


@dataclass(frozen=True)
class Backbone:
    """The rectangular helix spring between the tail and head plates."""

    section_x: float = param(
        0.044,
        "m",
        "assumed",
        "wire-centre side along x0 (lateral); fits the 65 mm width with the "
        "cable holes inside the 56 mm plates",
        0.01,
        0.065,
    )
    section_y: float = param(
        0.040,
        "m",
        "assumed",
        "wire-centre side along y0 (vertical); fits the 75 mm height above the claws",
        0.01,
        0.075,
    )
    wire_diameter: float = param(
        0.003,
        "m",
        "assumed",
        "standard 3 mm spring wire: thick enough for the axial stiffness "
        "that the 17.3 mm precompression implies",
        0.0005,
        0.008,
    )
    active_coils: float = param(
        7.644,
        "1",
        "calibrated",
        "effective active coils; fitted (scripts/calibrate.py) to the "
        "article's 17.3 mm precompression with the cables as servos on tendon "
        "length; on the reel cables it gives 17.8 mm (docs/model.md: Calibration)",
        1.0,
        40.0,
    )
    free_length: float = param(
        0.1273,
        "m",
        "assumed",
        "unloaded plate-to-plate length: precompressed by 17.3 mm at rest, "
        "with plates and claws the robot is the article's 206 mm long",
        0.04,
        0.25,
    )
    youngs_modulus: float = param(
        206e9,
        "Pa",
        "article",
        "high-carbon spring steel (article: material); handbook E",
        1e9,
        400e9,
    )
    shear_modulus: float = param(
        79.3e9,
        "Pa",
        "article",
        "high-carbon spring steel (article: material); handbook G",
        1e9,
        200e9,
    )
    density: float = param(
        7850.0,
        "kg/m^3",
        "article",
        "high-carbon steel (article: material); handbook density",
        1000.0,
        20000.0,
    )
    segments: int = param(
        10,
        "1",
        "assumed",
        "rigid bodies between the plates; 10 gives the validation figures within "
        "0.1 mm of 20 (springworm validate's segment study) at a third of the "
        "cost",
        2,
        60,
    )
    damping_ratio: float = param(
        0.7,
        "1",
        "assumed",
        "damping of each joint's local mode; keeps the chain stable at the "
        "1 ms step with implicit damping, quasi-static gaits unaffected",
        0.0,
        10.0,
    )
    precompression: float = param(
        0.0173,
        "m",
        "article",
        "spring shortening at rest: the cable 1,4 displacement that holds "
        "the 283 g head parallel (article, Fig. 6c)",
        0.0,
        0.06,
    )
    plate_thickness: float = param(0.003, "m", "assumed", "aluminium end plates", 0.0005, 0.02)
    plate_density: float = param(
        2700.0,
        "kg/m^3",
        "assumed",
        "aluminium plates; only the bare bench specimen needs it",
        500.0,
        20000.0,
    )
    plate_x: float = param(
        0.056, "m", "assumed", "end plate side along x0, covers the section", 0.01, 0.065
    )
    plate_y: float = param(
        0.052, "m", "assumed", "end plate side along y0, covers the section", 0.01, 0.075
    )

    def __post_init__(self) -> None:
        check_fields(self, "backbone")
        if self.plate_x < self.section_x or self.plate_y < self.section_y:
            raise ParamError(
                "backbone.plate_x/plate_y: the plates must cover the spring section "
                f"({self.section_x:g} x {self.section_y:g} m)"
            )
        if self.free_length - self.solid_length < self.precompression + 0.04:
            raise ParamError(
                f"backbone.active_coils: solid length {self.solid_length:g} m leaves less than "
                f"the precompression plus a 40 mm stroke of the {self.free_length:g} m free length"
            )

    @property
    def rest_length(self) -> float:
        """Plate-to-plate length at rest (m): the free length less the precompression."""
        return self.free_length - self.precompression

    @property
    def solid_length(self) -> float:
        """Length with every active coil closed, the article's lower bound n1 d (m)."""
        return (self.active_coils + 2.0) * self.wire_diameter  # two closed end coils

    @property
    def plate_mass(self) -> float:
        """Mass of one bare end plate (kg)."""
        return self.plate_density * self.plate_x * self.plate_y * self.plate_thickness

    @property
    def mass(self) -> float:
        """Mass of the spring wire (m), active coils plus two closed end coils."""
        wire = (self.active_coils + 2.0) * 2.0 * (self.section_x + self.section_y)
        return self.density * math.pi * self.wire_diameter**2 / 4.0 * wire


@dataclass(frozen=True)
class Cables:
    """The four braided cables, their reels and motors."""

    hole_x: float = param(
        0.022,
        "m",
        "assumed",
        "x0 offset of the cable holes: at the section's wire corners",
        0.002,
        0.0325,
    )
    hole_y: float = param(
        0.020,
        "m",
        "assumed",
        "y0 offset of the cable holes: at the section's wire corners",
        0.002,
        0.0375,
    )
    reel_radius: float = param(
        0.002,
        "m",
        "derived",
        "85 rpm x 2 pi x 2 mm = 17.8 mm/s of cable: two 34 mm strokes a "
        "cycle give the article's 8.9 mm/s",
        0.0005,
        0.02,
    )
    motor_speed_rpm: float = param(85.0, "rpm", "article", "motor speed at top speed", 1.0, 1000.0)
    force_limit: float = param(
        40.0,
        "N",
        "assumed",
        "stall pull of a micromotor on a 2 mm reel (0.08 N m); above the "
        "about 30 N a 51 mm compression needs",
        1.0,
        500.0,
    )
    stiffness: float = param(
        20000.0,
        "N/m",
        "assumed",
        "series stiffness of the reel servo and 0.3 mm PE line",
        100.0,
        1e6,
    )
    reel_armature: float = param(
        0.01,
        "kg",
        "assumed",
        "the reel and motor's inertia seen by the cable (J / r^2): "
        "small, so the servo's own mode (sqrt(stiffness / armature) = "
        "1400 rad/s) is far above the gait's, as for the article's "
        "position-controlled motors",
        1e-4,
        10.0,
    )
    reel_damping: float = param(
        0.0,
        "N s/m",
        "assumed",
        "the motor's own damping on the reel, outside its servo's force "
        "limit: none at the 1 ms step, where a saturated reel settles; "
        "from 1.5 ms a saturated reel rings without it, and 100 (F dt / c "
        "= 0.8 mm a 2 ms step) settles it (docs/speed.md); the real "
        "motor's back-EMF is about 1900",
        0.0,
        1e4,
    )
    reel_travel: float = param(
        0.06,
        "m",
        "assumed",
        "most cable a reel can pay out past rest (its leg above the plate)",
        0.01,
        0.2,
    )
    passive_tension: float = param(
        0.3,
        "N",
        "assumed",
        "small force that keeps a passive cable taut on the bench, as in the article's FEM",
        0.0,
        5.0,
    )
    diameter: float = param(0.0003, "m", "assumed", "braided PE line (drawn only)", 0.0001, 0.002)

    def __post_init__(self) -> None:
        check_fields(self, "cables")

    @property
    def max_cable_speed(self) -> float:
        """Cable speed (m/s) at the motor speed limit."""
        return self.motor_speed_rpm * 2.0 * math.pi / 60.0 * self.reel_radius
