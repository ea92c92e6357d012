"""Remote-control mode: a command stream, one command a line, driving the gait primitives.

    forward N             N inchworm cycles ahead          backward N      N cycles back
    turn DEG              turn (+ left), closed on the IMU  spin            a 360 degree turn
    lateral left|right N  quarter turn, N cycles, quarter turn back
    pitch DEG             lift (+) or lower the head, tail holding; pitch 0 levels it
    magnet head|tail on|off   switch one claw's magnets (the backbone stays as it is)
    wait S                hold still S seconds

Blank lines and ``#`` comments are ignored. A bad line is refused with its number and why.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from springworm_sim.control.gaits import (
    GaitController,
    Phase,
    Program,
    crawl,
    pitch_phases,
)
from springworm_sim.params import ParamError, Params

STRIDE = 0.034  # m, the article's stride
MAX_CYCLES = 1000


def _count(lineno: int, word: str, text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise ParamError(
            f"line {lineno}: {word}: expected a whole number of cycles, got {text!r}"
        ) from None
    if not 1 <= n <= MAX_CYCLES:
        raise ParamError(f"line {lineno}: {word}: cycles must be in [1, {MAX_CYCLES}], got {n}")
    return n


def _angle(lineno: int, word: str, text: str, limit: float) -> float:
    try:
        value = float(text)
    except ValueError:
        raise ParamError(
            f"line {lineno}: {word}: expected an angle in degrees, got {text!r}"
        ) from None
    if not (math.isfinite(value) and abs(value) <= limit):
        raise ParamError(
            f"line {lineno}: {word}: angle must be in [-{limit:g}, {limit:g}] degrees, got {text}"
        )
    return math.radians(value)


def parse_commands(lines: Iterable[str], params: Params) -> Program:
    """The whole stream as a program; raises ``ParamError`` at the first bad line."""
    steps: list[GaitController] = []
    magnets = {"head": True, "tail": True}

    def add(phases: list[Phase], name: str, turn_to: float | None = None) -> None:
        # A crawl holds the heading it started on, as the automatic gaits do.
        steps.append(
            GaitController(
                params,
                phases,
                repeat=False,
                name=name,
                turn_to=turn_to,
                hold_heading=name in ("forward", "backward"),
            )
        )

    for lineno, raw in enumerate(lines, start=1):
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        word, args = words[0].lower(), words[1:]
        expected = {
            "forward": 1,
            "backward": 1,
            "turn": 1,
            "spin": 0,
            "lateral": 2,
            "pitch": 1,
            "magnet": 2,
            "wait": 1,
        }
        if word not in expected:
            raise ParamError(
                f"line {lineno}: unknown command {word!r}; allowed: {', '.join(expected)}"
            )
        if len(args) != expected[word]:
            raise ParamError(
                f"line {lineno}: {word}: expected {expected[word]} argument(s), got {len(args)}"
            )
        if not all(magnets.values()) and word not in ("magnet", "wait"):
            raise ParamError(f"line {lineno}: {word}: switch both claws' magnets on first")
        if word in ("forward", "backward"):
            n = _count(lineno, word, args[0])
            add(crawl(STRIDE, backward=word == "backward") * n, word)
        elif word in ("turn", "spin"):
            angle = 2 * math.pi if word == "spin" else _angle(lineno, word, args[0], 720.0)
            add([], word, turn_to=angle)
        elif word == "lateral":
            side = args[0].lower()
            if side not in ("left", "right"):
                raise ParamError(f"line {lineno}: lateral: expected left or right, got {side!r}")
            n = _count(lineno, word, args[1])
            quarter = math.pi / 2 if side == "left" else -math.pi / 2
            add([], "turn", turn_to=quarter)
            add(crawl(STRIDE) * n, "forward")
            add([], "turn", turn_to=-quarter)
        elif word == "pitch":
            angle = _angle(lineno, word, args[0], 40.0)
            add(pitch_phases(angle)[:1] if angle else [Phase("both", 0.0)], word)
        elif word == "magnet":
            claw, state = args[0].lower(), args[1].lower()
            if claw not in magnets or state not in ("on", "off"):
                raise ParamError(
                    f"line {lineno}: magnet: expected head|tail on|off, got {' '.join(args)!r}"
                )
            magnets[claw] = state == "on"
            add([Phase(_anchor(magnets), 0.0, keep_arc=True)], word)
        else:
            try:
                seconds = float(args[0])
            except ValueError:
                seconds = -1.0
            if not 0 < seconds <= 3600:
                raise ParamError(
                    f"line {lineno}: wait: expected seconds in (0, 3600], got {args[0]!r}"
                )
            add([Phase(_anchor(magnets), 0.0, keep_arc=True, dwell=seconds)], word)
    if not steps:
        raise ParamError("command stream: no commands")
    return Program(steps, name="remote")


def _anchor(magnets: dict[str, bool]) -> str:
    """The phase anchor that keeps exactly the claws whose magnets are on."""
    on = [claw for claw, state in magnets.items() if state]
    return "both" if len(on) == 2 else (on[0] if on else "none")
