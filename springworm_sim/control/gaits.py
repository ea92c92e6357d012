"""The gaits by name: ``GAITS`` and ``build_gait("NAME[:key=value,...]")``.

A gait is a list of phases (``control.phases``) run by a ``GaitController``
(``control.controller``), whose decisions are the state machine's (``control.machine``). This
module also gives the names the rest of the package imports from it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import partial

from springworm_sim import names
from springworm_sim.control.controller import GaitController, Program
from springworm_sim.control.machine import SETTLE_S, yaw_about
from springworm_sim.control.phases import (
    ANGLE_RESOLUTION,
    PITCH_UP,
    SEAT,
    SEEK_MAX,
    SEEK_MIN_MAGNETS,
    STRIDE,
    TURN_CONTRACTION,
    TURN_MIN_SEATED,
    TURN_STEP,
    YAW_LEFT,
    YAW_RIGHT,
    Phase,
    crawl,
    pitch_phases,
    turn_phases,
)
from springworm_sim.control.seek import DRAW_IN, OTHER_CLAW
from springworm_sim.params import ParamError, Params, parse_spec

__all__ = [
    "ANGLE_RESOLUTION",
    "DRAW_IN",
    "GAITS",
    "OTHER_CLAW",
    "PITCH_UP",
    "SEAT",
    "SEEK_MAX",
    "SEEK_MIN_MAGNETS",
    "SETTLE_S",
    "TURN_CONTRACTION",
    "TURN_MIN_SEATED",
    "TURN_STEP",
    "YAW_LEFT",
    "YAW_RIGHT",
    "GaitController",
    "GaitFactory",
    "Phase",
    "Program",
    "build_gait",
    "crawl",
    "pitch_phases",
    "turn_phases",
    "yaw_about",
]

GaitFactory = Callable[[Params, str, dict[str, str]], "GaitController | Program"]


def _bounded_option(
    spec: str, options: dict[str, str], key: str, default: float, lo: float, hi: float
) -> float:
    """The gait option ``key`` as a number in [lo, hi] (``default`` when not given)."""
    if key not in options:
        return default
    try:
        value = float(options[key])
    except ValueError:
        raise ParamError(f"--gait {spec}: {key} must be a number, got {options[key]!r}") from None
    if not (lo <= value <= hi):
        raise ParamError(f"--gait {spec}: {key} must be in [{lo:g}, {hi:g}], got {value:g}")
    return value


def _stride(spec: str, options: dict[str, str]) -> float:
    """The ``stride`` option (m): the article's 34 mm unless given."""
    return _bounded_option(spec, options, "stride", STRIDE, 0.002, 0.05)


def _crawl_gait(
    params: Params, spec: str, opts: dict[str, str], direction: str = "forward"
) -> GaitController:
    """The inchworm crawl, forward or backward, holding its start heading; it first presses
    both claws flat (``SEAT``), once."""
    backward = direction == "backward"
    return GaitController(
        params,
        [SEAT, *crawl(_stride(spec, opts), backward=backward)],
        name=direction,
        direction=direction,
        hold_heading=True,
        loop_from=1,
    )


def _closed_loop_turn(
    params: Params, spec: str, opts: dict[str, str], angle: float, name: str
) -> GaitController:
    """A closed-loop turn by ``angle`` rad, with the turn's options from ``opts``."""
    contraction = _bounded_option(spec, opts, "contraction", TURN_CONTRACTION, 0.0, 0.04)
    seated = _bounded_option(spec, opts, "min_seated", TURN_MIN_SEATED, 1, names.MAGNETS_PER_CLAW)
    if seated != int(seated):
        raise ParamError(f"--gait {spec}: min_seated must be a whole number, got {seated:g}")
    return GaitController(
        params,
        [],
        repeat=False,
        name=name,
        turn_to=angle,
        turn_contraction=contraction,
        turn_min_seated=int(seated),
    )


def _turn(params: Params, spec: str, opts: dict[str, str]) -> GaitController:
    angle = math.radians(_bounded_option(spec, opts, "angle_deg", 90.0, -720.0, 720.0))
    return _closed_loop_turn(params, spec, opts, angle, "turn")


def _spin(params: Params, spec: str, opts: dict[str, str]) -> GaitController:
    return _closed_loop_turn(params, spec, opts, 2 * math.pi, "spin")


def _lateral(params: Params, spec: str, opts: dict[str, str]) -> GaitController | Program:
    side = opts.get("direction", "left")
    if side not in ("left", "right"):
        raise ParamError(f"--gait {spec}: direction must be left or right, got {side!r}")
    stride = _stride(spec, opts)
    quarter = math.pi / 2 if side == "left" else -math.pi / 2
    turn = _closed_loop_turn(params, spec, {}, quarter, "turn")
    return Program(
        [turn, GaitController(params, crawl(stride), name="forward", hold_heading=True)],
        name="lateral",
        direction=side,
    )


def _lifted_crawl(
    params: Params, spec: str, opts: dict[str, str], default_lift_deg: float = 45.0
) -> GaitController:
    """The crawl with its moving claw lifted over an obstacle (``crawl``'s ``lift``)."""
    lift = math.radians(_bounded_option(spec, opts, "lift_deg", default_lift_deg, 0.0, 60.0))
    stride = _stride(spec, opts)
    return GaitController(params, crawl(stride, lift=lift), name=spec.split(":")[0])


# Crossing a ditch no wider than a claw (55 mm), the crawl bridges it with a small lift: the
# free claw goes up 15 degrees, travels, and comes down until seated. Unlifted, the claw that
# reaches out over the gap sags, its front butts the far wall and the worm anchors on one or two
# magnets; the lifts that cross under every seed are in docs/ditch.md.
_bridging_crawl = partial(_lifted_crawl, default_lift_deg=15.0)


def _pitch(params: Params, spec: str, opts: dict[str, str]) -> GaitController:
    angle = math.radians(_bounded_option(spec, opts, "angle_deg", 10.0, -40.0, 40.0))
    return GaitController(params, pitch_phases(angle), name="pitch")


def _hold(params: Params, spec: str, opts: dict[str, str]) -> GaitController:
    del opts
    return GaitController(params, [Phase("both", 0.0)], repeat=False, name="hold")


GAITS: dict[str, tuple[GaitFactory, tuple[str, ...]]] = {
    "forward": (_crawl_gait, ("stride",)),
    "backward": (partial(_crawl_gait, direction="backward"), ("stride",)),
    "turn": (_turn, ("angle_deg", "contraction", "min_seated")),
    "spin": (_spin, ("contraction", "min_seated")),
    "lateral": (_lateral, ("direction", "stride")),
    "pitch": (_pitch, ("angle_deg",)),
    "climb-step": (_lifted_crawl, ("lift_deg", "stride")),
    "cross-ditch": (_bridging_crawl, ("lift_deg", "stride")),
    "hold": (_hold, ()),
}
"""Every gait by name, with the options it takes."""


def build_gait(spec: str, params: Params) -> GaitController | Program:
    """A gait controller from ``NAME[:key=value,...]``."""
    name, options = parse_spec(spec, "gait")
    if name not in GAITS:
        raise ParamError(f"--gait {spec}: unknown gait {name!r}; allowed: {', '.join(GAITS)}")
    factory, keys = GAITS[name]
    unknown = sorted(set(options) - set(keys))
    if unknown:
        allowed = ", ".join(keys) or "none"
        raise ParamError(f"--gait {spec}: unknown option {unknown[0]!r}; allowed: {allowed}")
    return factory(params, spec, options)
