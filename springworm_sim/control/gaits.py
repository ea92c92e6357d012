"""The gaits by name: ``GAITS`` and ``build_gait("NAME[:key=value,...]")``.

A gait is a list of phases (``control.phases``) run by a ``GaitController``
(``control.controller``), whose decisions are the state machine's (``control.machine``). This
module also gives the names the rest of the package imports from it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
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
from springworm_sim.params import Option, OptionValue, ParamError, Params, parse_spec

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
    "Gait",
    "GaitController",
    "GaitFactory",
    "Option",
    "Phase",
    "Program",
    "build_gait",
    "crawl",
    "pitch_phases",
    "turn_phases",
    "yaw_about",
]

GaitFactory = Callable[[Params, dict[str, OptionValue]], "GaitController | Program"]


STRIDE_OPTION = Option(STRIDE, 0.002, 0.05)  # m
TURN_OPTIONS = {
    "contraction": Option(TURN_CONTRACTION, 0.0, 0.04),  # m
    "min_seated": Option(TURN_MIN_SEATED, 1, names.MAGNETS_PER_CLAW, whole=True),
}


def _number(values: dict[str, OptionValue], key: str) -> float:
    """A numeric option's value (``Option.read`` has checked it)."""
    return float(values[key])


def _crawl_gait(
    params: Params, values: dict[str, OptionValue], direction: str = "forward"
) -> GaitController:
    """The inchworm crawl, forward or backward, holding its start heading; it first presses
    both claws flat (``SEAT``), once."""
    backward = direction == "backward"
    return GaitController(
        params,
        [SEAT, *crawl(_number(values, "stride"), backward=backward)],
        name=direction,
        direction=direction,
        hold_heading=True,
        loop_from=1,
    )


def _closed_loop_turn(
    params: Params, values: dict[str, OptionValue], angle: float, name: str
) -> GaitController:
    """A closed-loop turn by ``angle`` rad, with the turn's options from ``values``."""
    return GaitController(
        params,
        [],
        repeat=False,
        name=name,
        turn_to=angle,
        turn_contraction=_number(values, "contraction"),
        turn_min_seated=int(_number(values, "min_seated")),
    )


def _turn(params: Params, values: dict[str, OptionValue]) -> GaitController:
    angle = math.radians(_number(values, "angle_deg"))
    return _closed_loop_turn(params, values, angle, "turn")


def _spin(params: Params, values: dict[str, OptionValue]) -> GaitController:
    return _closed_loop_turn(params, values, 2 * math.pi, "spin")


def _lateral(params: Params, values: dict[str, OptionValue]) -> GaitController | Program:
    side = str(values["direction"])
    quarter = math.pi / 2 if side == "left" else -math.pi / 2
    turn_defaults = {k: option.default for k, option in TURN_OPTIONS.items()}
    turn = _closed_loop_turn(params, turn_defaults, quarter, "turn")
    stride = _number(values, "stride")
    return Program(
        [turn, GaitController(params, crawl(stride), name="forward", hold_heading=True)],
        name="lateral",
        direction=side,
    )


def _lifted_crawl(params: Params, values: dict[str, OptionValue], name: str) -> GaitController:
    """The crawl with its moving claw lifted over an obstacle (``crawl``'s ``lift``)."""
    lift = math.radians(_number(values, "lift_deg"))
    return GaitController(params, crawl(_number(values, "stride"), lift=lift), name=name)


def _pitch(params: Params, values: dict[str, OptionValue]) -> GaitController:
    angle = math.radians(_number(values, "angle_deg"))
    return GaitController(params, pitch_phases(angle), name="pitch")


def _hold(params: Params, values: dict[str, OptionValue]) -> GaitController:
    del values
    return GaitController(params, [Phase("both", 0.0)], repeat=False, name="hold")


@dataclass(frozen=True)
class Gait:
    """A gait: what builds its controller and the options it takes."""

    factory: GaitFactory
    options: dict[str, Option]


GAITS: dict[str, Gait] = {
    "forward": Gait(_crawl_gait, {"stride": STRIDE_OPTION}),
    "backward": Gait(partial(_crawl_gait, direction="backward"), {"stride": STRIDE_OPTION}),
    "turn": Gait(_turn, {"angle_deg": Option(90.0, -720.0, 720.0, goal=True), **TURN_OPTIONS}),
    "spin": Gait(_spin, TURN_OPTIONS),
    "lateral": Gait(
        _lateral,
        {
            "direction": Option("left", choices=("left", "right"), goal=True),
            "stride": STRIDE_OPTION,
        },
    ),
    "pitch": Gait(_pitch, {"angle_deg": Option(10.0, -40.0, 40.0, goal=True)}),
    "climb-step": Gait(
        partial(_lifted_crawl, name="climb-step"),
        {"lift_deg": Option(45.0, 0.0, 60.0), "stride": STRIDE_OPTION},
    ),
    # Crossing a ditch no wider than a claw (55 mm), the crawl bridges it with a small lift: the
    # free claw goes up 15 degrees, travels, and comes down until seated. Unlifted, the claw
    # that reaches out over the gap sags, its front butts the far wall and the worm anchors on
    # one or two magnets; the lifts that cross under every seed are in docs/ditch.md.
    "cross-ditch": Gait(
        partial(_lifted_crawl, name="cross-ditch"),
        {"lift_deg": Option(15.0, 0.0, 60.0), "stride": STRIDE_OPTION},
    ),
    "hold": Gait(_hold, {}),
}
"""Every gait by name, with the options it takes (lengths in m, angles in degrees)."""


def build_gait(spec: str, params: Params) -> GaitController | Program:
    """A gait controller from ``NAME[:key=value,...]``."""
    name, options = parse_spec(spec, "gait")
    if name not in GAITS:
        raise ParamError(f"--gait {spec}: unknown gait {name!r}; allowed: {', '.join(GAITS)}")
    gait = GAITS[name]
    unknown = sorted(set(options) - set(gait.options))
    if unknown:
        allowed = ", ".join(gait.options) or "none"
        raise ParamError(f"--gait {spec}: unknown option {unknown[0]!r}; allowed: {allowed}")
    values = {key: option.read(spec, key, options) for key, option in gait.options.items()}
    return gait.factory(params, values)
