"""The simulation's physics options: contacts and their solver, and time stepping."""

from __future__ import annotations

from dataclasses import dataclass

from springworm_sim.params.fields import check_fields, param


@dataclass(frozen=True)
class Contact:
    """Contact, friction and constraint-solver settings, the same in every scene."""

    friction: float = param(0.6, "1", "assumed", "dry steel on steel, static", 0.0, 3.0)
    timeconst: float = param(
        0.004,
        "s",
        "assumed",
        "contact stiffness (solref): stiff enough that 1.5 mm pads sink "
        "well under their own size, resolved by the 1 ms step; a longer "
        "step needs three steps of it (docs/speed.md)",
        0.0005,
        0.1,
    )
    solimp_width: float = param(
        0.0002,
        "m",
        "assumed",
        "penetration over which the contact impedance builds (solimp)",
        1e-6,
        0.01,
    )
    cone: str = param(
        "elliptic",
        "-",
        "assumed",
        "elliptic cones with impratio stop creep",
        choices=("elliptic", "pyramidal"),
    )
    impratio: float = param(
        10.0, "1", "assumed", "stiff friction: a held claw does not creep", 1.0, 100.0
    )
    solver: str = param(
        "Newton",
        "-",
        "assumed",
        "fast convergence for a small chain",
        choices=("Newton", "CG", "PGS"),
    )
    iterations: int = param(50, "1", "assumed", "solver iterations", 1, 1000)
    noslip_iterations: int = param(0, "1", "assumed", "extra no-slip passes", 0, 100)

    def __post_init__(self) -> None:
        check_fields(self, "contact")


@dataclass(frozen=True)
class Sim:
    """Time stepping."""

    timestep: float = param(
        0.001,
        "s",
        "assumed",
        "1 ms: every figure holds under 12 seeds; at 1.5 ms the step and the 3 kg "
        "control fail under 3 of 12, at 2 ms the 3 kg control hangs on "
        "(docs/speed.md)",
        1e-5,
        0.01,
    )
    integrator: str = param(
        "discrete",
        "-",
        "assumed",
        "MuJoCo 4's position-implicit integrator: the stiff spring joints and "
        "reel servos are stable at any segment count",
        choices=("discrete", "implicitfast", "implicit", "Euler", "RK4"),
    )

    def __post_init__(self) -> None:
        check_fields(self, "sim")
