"""Robot and simulation parameters: frozen dataclasses in SI units, each value with its source.

Every field carries metadata (unit, allowed range, source and reason), so that validation, the
README's parameter table and the error messages all come from one place. A source is one of:

- ``article``: a number the article gives;
- ``derived``: computed from article numbers with a stated formula;
- ``assumed``: the article is silent (its Table 1 is missing); chosen to fit the robot's size;
- ``calibrated``: an assumed value then fitted so the simulation reproduces an article figure.

Parameters load from TOML (``load_params``), take dotted overrides (``with_overrides``), and save
back to TOML (``save_params``). Any bad input raises ``ParamError`` whose message is one line that
names the field or file and what is allowed.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import tomli_w
from numpy.typing import ArrayLike

GRAVITY = 9.81  # m/s^2, standard gravity used for every weight below


class ParamError(ValueError):
    """A parameter, override or parameter file is invalid; the message is one line."""


class SimulationError(RuntimeError):
    """The physics diverged (MuJoCo reset the state); the message is one line."""


def param(
    default: Any,
    unit: str,
    source: str,
    why: str,
    lo: float | None = None,
    hi: float | None = None,
    choices: tuple[str, ...] | None = None,
) -> Any:
    """A dataclass field with its unit, allowed range or choices, source and reason."""
    if source not in ("article", "derived", "assumed", "calibrated"):
        raise AssertionError(f"unknown source {source!r}")
    meta = {"unit": unit, "source": source, "why": why, "lo": lo, "hi": hi, "choices": choices}
    return field(default=default, metadata=meta)


def _check_fields(obj: Any, group: str) -> None:
    """Check every field of a parameter group against its type and range metadata."""
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        name = f"{group}.{f.name}"
        meta = f.metadata
        if f.type in ("int", int):
            if isinstance(value, bool) or not isinstance(value, int):
                raise ParamError(f"{name}: expected an integer, got {value!r}")
        elif f.type in ("float", float):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ParamError(f"{name}: expected a number, got {value!r}")
            if not math.isfinite(value):
                raise ParamError(f"{name}: expected a finite number, got {value!r}")
            object.__setattr__(obj, f.name, float(value))
        elif f.type in ("str", str) and not isinstance(value, str):
            raise ParamError(f"{name}: expected a string, got {value!r}")
        choices = meta.get("choices")
        if choices is not None and value not in choices:
            raise ParamError(f"{name}: must be one of {', '.join(choices)}, got {value!r}")
        lo, hi = meta.get("lo"), meta.get("hi")
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            unit = "" if meta["unit"] == "1" else f" {meta['unit']}"  # "1": a pure number
            span = f"[{_bound(lo, '-inf')}, {_bound(hi, 'inf')}]"
            raise ParamError(f"{name}: must be in {span}{unit}, got {value!r}")


def _bound(x: float | None, unbounded: str) -> str:
    """A range's end as the error message writes it (``unbounded`` where there is none)."""
    return unbounded if x is None else f"{x:g}"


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
        "article's 17.3 mm precompression under the earlier servo cables; "
        "on the reel cables it gives 17.8 mm (README: Validation)",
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
        _check_fields(self, "backbone")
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
        _check_fields(self, "cables")

    @property
    def max_cable_speed(self) -> float:
        """Cable speed (m/s) at the motor speed limit."""
        return self.motor_speed_rpm * 2.0 * math.pi / 60.0 * self.reel_radius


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
        _check_fields(self, "claws")

    def pull_fraction(self, gap: ArrayLike, curvature: ArrayLike) -> np.ndarray:
        """Fraction of ``magnet_force`` a magnet pulls ``gap`` m off a surface of mean-gap
        curvature ``curvature`` (1/m; 0 flat, 1/R a sphere, 1/(2R) a cylinder)."""
        return self.pull_at(np.maximum(np.asarray(gap, float), 0.0) + self.face_gap(curvature))

    def face_gap(self, curvature: ArrayLike) -> np.ndarray:
        """Mean air gap (m) a flat face of radius r adds on a surface of mean-gap curvature
        ``curvature``: r^2 curvature / 4."""
        gap: np.ndarray = (self.magnet_diameter / 2) ** 2 * np.asarray(curvature, float) / 4
        return gap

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
        _check_fields(self, "masses")

    def claw(self) -> float:
        """Mass of one claw (kg): sheet plus five magnets."""
        return self.sheet + 5 * self.magnet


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
        _check_fields(self, "contact")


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
        _check_fields(self, "sim")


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


GROUPS: dict[str, type] = {f.name: f.default_factory for f in dataclasses.fields(Params)}  # type: ignore[misc]


def to_dict(params: Params) -> dict[str, dict[str, Any]]:
    """Plain nested dict of every parameter (JSON and TOML friendly)."""
    return dataclasses.asdict(params)


def from_dict(data: dict[str, Any], base: Params | None = None, origin: str = "") -> Params:
    """Build parameters from a nested dict, keeping ``base`` values for keys not given."""
    base = base or Params()
    where = f"{origin}: " if origin else ""
    groups = {}
    for group, values in data.items():
        if group not in GROUPS:
            raise ParamError(
                f"{where}unknown parameter group {group!r}; allowed: {', '.join(GROUPS)}"
            )
        if not isinstance(values, dict):
            raise ParamError(f"{where}{group}: expected a table of values")
        allowed = {f.name for f in dataclasses.fields(GROUPS[group])}
        for key in values:
            if key not in allowed:
                raise ParamError(
                    f"{where}unknown parameter {group}.{key}; allowed: {', '.join(sorted(allowed))}"
                )
        try:
            groups[group] = dataclasses.replace(getattr(base, group), **values)
        except ParamError as exc:  # a value's own check: say which file it came from
            raise ParamError(f"{where}{exc}") from None
    return dataclasses.replace(base, **groups)


def load_params(path: str | Path) -> Params:
    """Read a TOML parameter file; keys it leaves out keep their defaults."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ParamError(f"{path}: parameter file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ParamError(f"{path}: cannot read parameter file ({exc})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ParamError(f"{path}: not valid TOML ({exc})") from None
    return from_dict(data, origin=str(path))


def params_toml(params: Params) -> str:
    """Every parameter as TOML text, which ``load_params`` reads back identically."""
    return tomli_w.dumps(to_dict(params))


def save_params(params: Params, path: str | Path) -> None:
    """Write ``params_toml`` to a file (its folder made if missing)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(params_toml(params))


def _parse_value(text: str, kind: Any) -> Any:
    """Parse an override's text as the field's type (bad text is left for validation)."""
    if kind in ("int", int):
        try:
            return int(text)
        except ValueError:
            return text
    if kind in ("float", float):
        try:
            return float(text)
        except ValueError:
            return text
    return text


def with_overrides(params: Params, overrides: list[str]) -> Params:
    """Apply ``group.field=value`` overrides, one value at a time."""
    for item in overrides:
        key, sep, text = item.partition("=")
        group, dot, name = key.strip().partition(".")
        if not sep or not dot:
            raise ParamError(
                f"--set {item!r}: expected GROUP.FIELD=VALUE, e.g. backbone.segments=8"
            )
        if group not in GROUPS:
            raise ParamError(
                f"--set {item!r}: unknown parameter group {group!r}; allowed: {', '.join(GROUPS)}"
            )
        kinds = {f.name: f.type for f in dataclasses.fields(GROUPS[group])}
        if name not in kinds:
            raise ParamError(
                f"--set {item!r}: unknown parameter {group}.{name}; "
                f"allowed: {', '.join(sorted(kinds))}"
            )
        params = from_dict({group: {name: _parse_value(text.strip(), kinds[name])}}, params)
    return params


def describe() -> Iterator[tuple[str, Any, str, str, str]]:
    """Every default parameter as (dotted name, value, unit, source, why), for the docs."""
    defaults = Params()
    for group in GROUPS:
        obj = getattr(defaults, group)
        for f in dataclasses.fields(obj):
            m = f.metadata
            yield f"{group}.{f.name}", getattr(obj, f.name), m["unit"], m["source"], m["why"]


def parse_spec(spec: str, what: str) -> tuple[str, dict[str, str]]:
    """``NAME[:key=value,...]`` as (name, options)."""
    name, _, rest = spec.partition(":")
    options: dict[str, str] = {}
    for item in filter(None, rest.split(",")):
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ParamError(f"--{what} {spec}: expected key=value, got {item!r}")
        options[key.strip()] = value.strip()
    return name.strip(), options
