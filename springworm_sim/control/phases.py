"""The phase, a gait's unit of motion, and the phase lists of the gait families.

A phase names the claw that holds (its magnets switch on first, then the other claw's switch
off) and the backbone arc (l, theta, phi) to reach. A gait is a list of phases: the crawl
(inchworm, with or without a lift over an obstacle), the turn (a swing, then the other claw
follows) and the pitch (the head lifts with the tail holding).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

ANGLE_RESOLUTION = math.radians(2.0)  # article: angle control with a resolution of 2 degrees
STRIDE = 0.034  # m, the article's stride
SEEK_MIN_MAGNETS = 3  # a free claw grips only when this many of its magnets sense the surface
SEEK_MAX = math.radians(20.0)  # the most the backbone pitches towards the surface to find it
YAW_LEFT = 0.0  # phi that bends the spring towards +x0, the robot's left: a left turn
YAW_RIGHT = math.pi  # towards -x0 (cables 1 and 2 pulled): a right turn
PITCH_UP = math.pi / 2
TURN_STEP = math.radians(20.0)  # at most this much heading per turning cycle
# Off a pipe's axis a landing claw comes down rolled against the holding one: the spring must
# twist by d sin(2 psi) / 2R, d the claws' spacing, and the next phase hangs the worm on it at
# an angle. So a turn contracts the spring by about a stride (d = 106 mm against 124 at half a
# stride: less roll and less twist on the holding claw; with 30 mm the right turn on the 0.25 m
# pipe falls), and the landing claw seats four magnets before the other lets go: the claw that
# holds next grips the twist better on four than on three (docs/pipe_turn.md).
TURN_CONTRACTION = 0.035  # m
TURN_MIN_SEATED = 4


@dataclass(frozen=True)
class Phase:
    """Hold with ``anchor`` ('head', 'tail', 'both' or 'none') and move the backbone to an arc."""

    anchor: str
    contraction: float  # m the centreline is shorter than at rest
    theta: float = 0.0  # rad
    phi: float = 0.0  # rad
    cycle_end: bool = False  # the gait's cycle is complete when this phase is
    keep_arc: bool = False  # leave the backbone as it is (a magnet switch or a wait)
    dwell: float = 0.0  # s to stay once there
    seek: float = SEEK_MAX  # rad the backbone may pitch towards the surface to find it
    seat: bool = False  # both claws on: pitch towards the surface until both are seated
    # The free claw comes down until seated before its magnets go on: over an edge, magnets
    # switched on when merely in range clamp it perched on the edge.
    land_flat: bool = False
    # The free claw's seek goes on until this many of its magnets are seated.
    min_seated: int = SEEK_MIN_MAGNETS


SEAT = Phase("both", 0.0, seat=True)  # press both claws flat on a curved surface, once


def crawl(stride: float, backward: bool = False, lift: float = 0.0) -> list[Phase]:
    """Inchworm: one claw holds while the spring contracts, the other while it extends.

    With ``lift`` (rad) the spring also pitches up, so the moving claw rises over an obstacle;
    it then comes down, 2 degrees at a time, until three of its magnets are seated on steel
    (wherever that is: the gait does not know where the step is; merely in range, a claw can
    be perched on the edge).
    """
    first, second = ("tail", "head") if backward else ("head", "tail")
    if not lift:
        return [Phase(first, stride), Phase(second, 0.0, cycle_end=True)]
    # Lift first, then move: the rising claw clears an edge before it travels towards it.
    seek = lift + SEEK_MAX
    return [
        Phase(first, 0.0, lift, PITCH_UP, seek=0.0),
        Phase(first, stride, lift, PITCH_UP, seek=seek, land_flat=True),
        Phase(second, stride, lift, PITCH_UP, seek=0.0),
        Phase(second, 0.0, lift, PITCH_UP, cycle_end=True, seek=seek, land_flat=True),
    ]


def pitch_phases(angle: float) -> list[Phase]:
    """Lift the head by ``angle`` (rad) with the tail holding, then lower it."""
    # No seeking: lifting the head off the surface is the point.
    return [
        Phase("tail", 0.0, abs(angle), PITCH_UP if angle > 0 else -PITCH_UP, seek=0.0),
        Phase("tail", 0.0, 0.0, 0.0, cycle_end=True),
    ]


def turn_phases(
    angle: float, step: float, contraction: float, min_seated: int = SEEK_MIN_MAGNETS
) -> list[Phase]:
    """Turn by ``angle`` (rad, + left) in steps: the head swings with the tail holding, then the
    tail follows with the head holding; each landing claw seats ``min_seated`` magnets."""
    n = max(1, math.ceil(abs(angle) / step - 1e-9))
    theta = abs(angle) / n
    phi = YAW_LEFT if angle > 0 else YAW_RIGHT
    phases = []
    for _ in range(n):
        phases += [
            Phase("tail", contraction, theta, phi, min_seated=min_seated),
            Phase("head", contraction, 0.0, 0.0, cycle_end=True, min_seated=min_seated),
        ]
    return phases
