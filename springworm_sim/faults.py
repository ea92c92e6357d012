"""The robot faults a run may inject (``--fault KIND[:key=value,...]``, repeatable): what each
is, its options (SI units, or the unit in the name; magnets 0-4 and cables 1-4 as the model's
names number them) and how the robot could notice it.

A ``Fault`` is data; ``sim.faults`` puts it into the physics (the plant, the compiled model)
and ``control.supervisor`` watches for what the robot can sense of it. Times (``at``) are s of
simulated time from the start of the run (the settle included).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from springworm_sim import names
from springworm_sim.params import Option, OptionValue, ParamError, Params, parse_spec

LATEST = 1e5  # s: the latest time a fault may be set to happen

CLAW = Option("head", choices=names.CLAWS, meaning="which claw")
MAGNET = Option(0.0, 0, names.MAGNETS_PER_CLAW - 1, whole=True, meaning="which magnet, 0-4")
CABLE = Option(1.0, 1, names.N_CABLES, whole=True, meaning="which cable, 1-4")


def _at(default: float) -> Option:
    return Option(default, 0.0, LATEST, meaning="s of simulated time when it happens")


@dataclass(frozen=True)
class FaultKind:
    """A kind of fault: what it is, its options, and what the robot can sense of it ("" where
    nothing: it shows only in how the robot moves)."""

    meaning: str
    options: dict[str, Option]
    sensed: str = ""


FAULTS: dict[str, FaultKind] = {
    "dead-magnet": FaultKind(
        "a magnet's coil is open: its pad still seats on the steel, it pulls nothing",
        {"claw": CLAW, "index": MAGNET},
        "its coil draws no current while its claw's relay is closed",
    ),
    "weak-magnet": FaultKind(
        "a magnet pulls only a fraction of its force (a shorted turn, a cracked core)",
        {
            "claw": CLAW,
            "index": MAGNET,
            "fraction": Option(0.5, 0.0, 1.0, meaning="of the magnet's pull that is left"),
        },
    ),
    "stuck-relay": FaultKind(
        "a claw's relay sticks, open (off) or welded shut (on), at its first switch at or "
        "after `at`: relays fail as they switch",
        {
            "claw": Option("tail", choices=names.CLAWS),
            "state": Option("off", choices=("on", "off")),
            "at": _at(0.0),
        },
        "its claw's coils draw current that does not follow the command",
    ),
    "slack-cable": FaultKind(
        "a cable is longer than the spring's rest length by `length` m (stretched, or slipped "
        "on its reel): it pulls only once its reel has wound that in",
        {"cable": CABLE, "length": Option(0.003, 0.0, 0.01, meaning="m of extra cable")},
        "its reel's motor feels no load while the other cables are loaded",
    ),
    "broken-cable": FaultKind(
        "a cable snaps at `at`: from then on it pulls nothing",
        {"cable": Option(2.0, 1, names.N_CABLES, whole=True), "at": _at(5.0)},
        "its reel's motor feels no load however far it winds in",
    ),
    "reel-backlash": FaultKind(
        "play of `angle_deg` in every reel's gearbox: a reel follows its motor only once the "
        "motor has taken up the play, so each reversal loses that much",
        {"angle_deg": Option(4.0, 0.0, 30.0, meaning="degrees of play at the reel")},
    ),
    "imu-noise": FaultKind(
        "the tail IMU's orientation is off by a fresh random error every reading",
        {"angle_deg": Option(2.0, 0.0, 20.0, meaning="standard deviation about each axis")},
    ),
    "paint": FaultKind(
        "a coat on the steel: an extra air gap of `gap` m in every magnet's circuit",
        {"gap": Option(0.0003, 0.0, 0.005, meaning="m of paint")},
    ),
    "supply": FaultKind(
        "the magnets' supply sags (or runs high), or their coils run hot: every magnet's pull "
        "is scaled",
        {"scale": Option(0.8, 0.0, 1.5, meaning="factor on every magnet's pull")},
    ),
    "mass": FaultKind(
        "the worm is heavier (or lighter) than built: a tether's weight, extra wiring",
        {"scale": Option(1.1, 0.5, 2.0, meaning="factor on every body's mass and inertia")},
    ),
    "friction": FaultKind(
        "the steel is oily or rough: every contact's sliding friction is scaled",
        {"scale": Option(0.7, 0.05, 2.0, meaning="factor on the friction coefficient")},
    ),
    "push": FaultKind(
        "a push on the middle of the spring (a cable snagging, a bump): `force` N along a world "
        "axis from `at` for `duration` s",
        {
            "force": Option(2.0, 0.0, 50.0, meaning="N"),
            "at": _at(8.0),
            "duration": Option(0.2, 0.001, 60.0, meaning="s"),
            "direction": Option("x", choices=("x", "y", "z", "-x", "-y", "-z")),
        },
    ),
}
"""Every fault by name: what it is, its options and what the robot can sense of it."""


@dataclass(frozen=True)
class Fault:
    """One fault with every option's value (given or default)."""

    kind: str
    values: tuple[tuple[str, OptionValue], ...]

    def __getitem__(self, key: str) -> OptionValue:
        return dict(self.values)[key]

    def number(self, key: str) -> float:
        """A numeric option's value."""
        return float(self[key])

    def index(self, key: str) -> int:
        """A whole-number option's value (a magnet, a cable)."""
        return int(self.number(key))

    @property
    def spec(self) -> str:
        """The fault as ``KIND:key=value,...`` with every option, as the metrics name it."""
        shown = (f"{k}={v:.12g}" if isinstance(v, float) else f"{k}={v}" for k, v in self.values)
        return ":".join([self.kind, ",".join(shown)]) if self.values else self.kind


def push_force(fault: Fault) -> np.ndarray:
    """A ``push`` fault's force (N) along its world axis."""
    axis = str(fault["direction"])
    force = np.zeros(3)
    force["xyz".index(axis[-1])] = (
        -fault.number("force") if axis[0] == "-" else fault.number("force")
    )
    return force


def pushed_body(params: Params) -> str:
    """The body a ``push`` acts on: the spring's middle segment."""
    return names.segment(max(1, params.backbone.segments // 2))


def parse_fault(spec: str) -> Fault:
    """A fault from ``KIND[:key=value,...]``, checked; one clear ``ParamError`` otherwise."""
    kind, options = parse_spec(spec, "fault")
    if kind not in FAULTS:
        raise ParamError(f"--fault {spec}: unknown fault {kind!r}; allowed: {', '.join(FAULTS)}")
    known = FAULTS[kind].options
    unknown = sorted(set(options) - set(known))
    if unknown:
        raise ParamError(
            f"--fault {spec}: unknown option {unknown[0]!r}; allowed: {', '.join(known)}"
        )
    values = tuple((k, opt.read(spec, k, options, "fault")) for k, opt in known.items())
    return Fault(kind, values)


def parse_faults(specs: Iterable[str]) -> tuple[Fault, ...]:
    """Every ``--fault`` given, in order."""
    return tuple(parse_fault(spec) for spec in specs)
