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
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from springworm_sim.control.controller import GaitController, Program
from springworm_sim.control.phases import STRIDE, Phase, crawl, pitch_phases
from springworm_sim.params import ParamError, Params

__all__ = ["COMMANDS", "MAX_CYCLES", "STRIDE", "parse_commands"]

MAX_CYCLES = 1000


@dataclass(frozen=True)
class _Line:
    """A command line: its number in the stream, its command word and the arguments."""

    number: int
    word: str
    args: tuple[str, ...]

    def error(self, why: str) -> ParamError:
        """The one-line error that refuses this line."""
        return ParamError(f"line {self.number}: {self.word}: {why}")


@dataclass
class _Stream:
    """The program being parsed: its steps so far, and which claws' magnets are on."""

    params: Params
    steps: list[GaitController] = field(default_factory=list)
    magnets: dict[str, bool] = field(default_factory=lambda: {"head": True, "tail": True})

    def add(self, phases: list[Phase], name: str, turn_to: float | None = None) -> None:
        """A step that runs ``phases`` once (or turns by ``turn_to`` rad, closed on the IMU)."""
        # A crawl holds the heading it started on, as the automatic gaits do.
        self.steps.append(
            GaitController(
                self.params,
                phases,
                repeat=False,
                name=name,
                turn_to=turn_to,
                hold_heading=name in ("forward", "backward"),
            )
        )

    def keep(self, name: str, dwell: float = 0.0) -> None:
        """A step that keeps the backbone as it is and holds with the claws whose magnets are
        on, for ``dwell`` s."""
        on = [claw for claw, state in self.magnets.items() if state]
        anchor = "both" if len(on) == 2 else (on[0] if on else "none")
        self.add([Phase(anchor, 0.0, keep_arc=True, dwell=dwell)], name)


def _cycles(line: _Line, text: str) -> int:
    """A number of cycles, 1 to ``MAX_CYCLES``."""
    try:
        n = int(text)
    except ValueError:
        raise line.error(f"expected a whole number of cycles, got {text!r}") from None
    if not 1 <= n <= MAX_CYCLES:
        raise line.error(f"cycles must be in [1, {MAX_CYCLES}], got {n}")
    return n


def _radians(line: _Line, text: str, limit: float) -> float:
    """An angle given in degrees, within +-``limit``, in rad."""
    try:
        value = float(text)
    except ValueError:
        raise line.error(f"expected an angle in degrees, got {text!r}") from None
    if not (math.isfinite(value) and abs(value) <= limit):
        raise line.error(f"angle must be in [-{limit:g}, {limit:g}] degrees, got {text}")
    return math.radians(value)


def _crawl(stream: _Stream, line: _Line) -> None:
    n = _cycles(line, line.args[0])
    stream.add(crawl(STRIDE, backward=line.word == "backward") * n, line.word)


def _turn(stream: _Stream, line: _Line) -> None:
    stream.add([], "turn", turn_to=_radians(line, line.args[0], 720.0))


def _spin(stream: _Stream, line: _Line) -> None:
    stream.add([], "spin", turn_to=2 * math.pi)


def _lateral(stream: _Stream, line: _Line) -> None:
    side = line.args[0].lower()
    if side not in ("left", "right"):
        raise line.error(f"expected left or right, got {side!r}")
    n = _cycles(line, line.args[1])
    quarter = math.pi / 2 if side == "left" else -math.pi / 2
    stream.add([], "turn", turn_to=quarter)
    stream.add(crawl(STRIDE) * n, "forward")
    stream.add([], "turn", turn_to=-quarter)


def _pitch(stream: _Stream, line: _Line) -> None:
    angle = _radians(line, line.args[0], 40.0)
    stream.add(pitch_phases(angle)[:1] if angle else [Phase("both", 0.0)], "pitch")


def _magnet(stream: _Stream, line: _Line) -> None:
    claw, state = line.args[0].lower(), line.args[1].lower()
    if claw not in stream.magnets or state not in ("on", "off"):
        raise line.error(f"expected head|tail on|off, got {' '.join(line.args)!r}")
    stream.magnets[claw] = state == "on"
    stream.keep("magnet")


def _wait(stream: _Stream, line: _Line) -> None:
    try:
        seconds = float(line.args[0])
    except ValueError:
        seconds = -1.0
    if not 0 < seconds <= 3600:
        raise line.error(f"expected seconds in (0, 3600], got {line.args[0]!r}")
    stream.keep("wait", dwell=seconds)


COMMANDS: dict[str, tuple[int, Callable[[_Stream, _Line], None]]] = {
    "forward": (1, _crawl),
    "backward": (1, _crawl),
    "turn": (1, _turn),
    "spin": (0, _spin),
    "lateral": (2, _lateral),
    "pitch": (1, _pitch),
    "magnet": (2, _magnet),
    "wait": (1, _wait),
}
"""Every command: how many arguments it takes, and what adds its steps to the stream."""
_WITH_MAGNETS_OFF = ("magnet", "wait")  # the commands allowed while a claw's magnets are off


def parse_commands(lines: Iterable[str], params: Params) -> Program:
    """The whole stream as a program; raises ``ParamError`` at the first bad line."""
    stream = _Stream(params)
    for number, raw in enumerate(lines, start=1):
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        line = _Line(number, words[0].lower(), tuple(words[1:]))
        if line.word not in COMMANDS:
            raise ParamError(
                f"line {number}: unknown command {line.word!r}; allowed: {', '.join(COMMANDS)}"
            )
        count, add_steps = COMMANDS[line.word]
        if len(line.args) != count:
            raise line.error(f"expected {count} argument(s), got {len(line.args)}")
        if not all(stream.magnets.values()) and line.word not in _WITH_MAGNETS_OFF:
            raise line.error("switch both claws' magnets on first")
        add_steps(stream, line)
    if not stream.steps:
        raise ParamError("command stream: no commands")
    return Program(stream.steps, name="remote")
