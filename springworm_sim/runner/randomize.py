"""Domain randomisation for the environments: each episode's robot and steel drawn within
stated ranges (``randomize=True``, or a ranges file), as faults of the same kinds that
``--fault`` injects (``faults``), so that one mechanism puts both into the physics.

The ranges are what a real SpringWorm and real steel plausibly vary by, not the parameters'
validation bounds; docs/robustness.md gives the reason for each.
"""

from __future__ import annotations

import dataclasses
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from springworm_sim import names
from springworm_sim.faults import FAULTS, Fault, parse_fault
from springworm_sim.params import ParamError

Range = tuple[float, float]


@dataclass(frozen=True)
class Ranges:
    """Each episode draws a value uniformly in each range (lo == hi: fixed)."""

    friction_scale: Range = (0.7, 1.3)  # dry to slightly oily steel about the model's 0.6
    magnet_scale: Range = (0.8, 1.1)  # the pull goes as the current squared: supply, coil heat
    cable_slack: Range = (0.0, 0.001)  # m on each cable: cut and crimped to a millimetre
    mass_scale: Range = (0.95, 1.10)  # the build's 670 g; a tether's weight on it
    imu_noise_deg: Range = (0.0, 1.0)  # a MEMS IMU's attitude error after fusion

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            lo, hi = getattr(self, f.name)
            kind, key = KINDS[f.name]
            option = FAULTS[kind].options[key]
            if not option.lo <= lo <= hi <= option.hi:
                raise ParamError(
                    f"randomize {f.name}: must be [lo, hi] with {option.lo:g} <= lo <= hi <= "
                    f"{option.hi:g}, got [{lo:g}, {hi:g}]"
                )

    def draw(self, rng: np.random.Generator) -> tuple[Fault, ...]:
        """One episode's variations, as faults."""

        def value(name: str) -> float:
            lo, hi = getattr(self, name)
            return float(rng.uniform(lo, hi))

        specs = [
            f"friction:scale={value('friction_scale')!r}",
            f"supply:scale={value('magnet_scale')!r}",
            f"mass:scale={value('mass_scale')!r}",
            f"imu-noise:angle_deg={value('imu_noise_deg')!r}",
            *(
                f"slack-cable:cable={i},length={value('cable_slack')!r}"
                for i in range(1, names.N_CABLES + 1)
            ),
        ]
        return tuple(parse_fault(spec) for spec in specs)


KINDS = {
    "friction_scale": ("friction", "scale"),
    "magnet_scale": ("supply", "scale"),
    "cable_slack": ("slack-cable", "length"),
    "mass_scale": ("mass", "scale"),
    "imu_noise_deg": ("imu-noise", "angle_deg"),
}
"""Which fault each range draws, and its option."""


def load_ranges(path: str | Path) -> Ranges:
    """Ranges from a TOML file's ``[randomize]`` table (``name = [lo, hi]``; missing names
    keep their defaults), or one clear error."""
    try:
        table = tomllib.loads(Path(path).read_text()).get("randomize", {})
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ParamError(f"randomize {path}: cannot read it: {exc}") from None
    fields = {f.name for f in dataclasses.fields(Ranges)}
    values: dict[str, Range] = {}
    for key, value in table.items():
        if key not in fields:
            raise ParamError(
                f"randomize {path}: unknown range {key!r}; allowed: {', '.join(fields)}"
            )
        if not (
            isinstance(value, list)
            and len(value) == 2
            and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
        ):
            raise ParamError(f"randomize {path}: {key} must be [lo, hi], got {value!r}")
        values[key] = (float(value[0]), float(value[1]))
    return Ranges(**values)


def ranges_from(randomize: bool | str | Path | Ranges) -> Ranges | None:
    """What an environment's ``randomize`` asks for: none, the default ranges, a file's, or
    the ranges given."""
    if isinstance(randomize, Ranges):
        return randomize
    if isinstance(randomize, bool):
        return Ranges() if randomize else None
    return load_ranges(randomize)
