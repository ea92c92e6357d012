"""``Params``: every group together, with the checks that span groups."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from springworm_sim.params.body import Backbone, Cables
from springworm_sim.params.claws import Claws, Masses
from springworm_sim.params.fields import ParamError
from springworm_sim.params.physics import Contact, Sim


@dataclass(frozen=True)
class Params:
    """Every parameter of the robot and the simulation."""

    backbone: Backbone = field(default_factory=Backbone)
    cables: Cables = field(default_factory=Cables)
    claws: Claws = field(default_factory=Claws)
    masses: Masses = field(default_factory=Masses)
    contact: Contact = field(default_factory=Contact)
    sim: Sim = field(default_factory=Sim)

    def __post_init__(self) -> None:
        bb, cb = self.backbone, self.cables
        if cb.hole_x > bb.plate_x / 2 or cb.hole_y > bb.plate_y / 2:
            raise ParamError(
                f"cables.hole_x/hole_y: the holes must lie on the plates "
                f"(|x| <= {bb.plate_x / 2:g} m, |y| <= {bb.plate_y / 2:g} m)"
            )
        tail = self.tail_mass
        if tail < self.masses.claw():
            raise ParamError(
                f"masses.total: {self.masses.total:g} kg leaves {tail:.3f} kg for the tail "
                f"assembly, less than one claw ({self.masses.claw():.3f} kg)"
            )
        if self.masses.head < self.masses.claw():
            raise ParamError(
                f"masses.head: {self.masses.head:g} kg is less than one claw "
                f"({self.masses.claw():.3f} kg)"
            )

    @property
    def tail_mass(self) -> float:
        """Tail plate, tail claw and electronics (kg): what the total leaves."""
        return self.masses.total - self.masses.head - self.backbone.mass


_DEFAULTS = Params()
GROUPS: dict[str, type] = {
    f.name: type(getattr(_DEFAULTS, f.name)) for f in dataclasses.fields(Params)
}
"""Each parameter group's name (as in TOML and ``--set``) and its dataclass."""
