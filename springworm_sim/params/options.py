"""An option of a ``NAME[:key=value,...]`` spec (a gait's, a fault's): its default and what it
may be, and how a value given as text is read and checked, with one clear error naming it."""

from __future__ import annotations

from dataclasses import dataclass

from springworm_sim.params.fields import ParamError

OptionValue = float | str


@dataclass(frozen=True)
class Option:
    """A spec option: its default and what it may be, a number in [lo, hi] (a whole one if
    ``whole``) or one of ``choices``. ``goal`` marks an option that says what to do (how far to
    turn, which way) rather than how: an optimiser leaves those as the task sets them. ``unit``
    and ``meaning`` are for listings."""

    default: OptionValue
    lo: float = 0.0
    hi: float = 0.0
    choices: tuple[str, ...] = ()
    whole: bool = False
    goal: bool = False
    meaning: str = ""

    def read(self, spec: str, key: str, options: dict[str, str], what: str = "gait") -> OptionValue:
        """The option's value in ``options`` (its default when not given), checked; errors
        name the ``--what`` option and the spec."""
        if key not in options:
            return self.default
        text = options[key]
        if self.choices:
            if text not in self.choices:
                allowed = " or ".join(self.choices)
                raise ParamError(f"--{what} {spec}: {key} must be {allowed}, got {text!r}")
            return text
        try:
            value = float(text)
        except ValueError:
            raise ParamError(f"--{what} {spec}: {key} must be a number, got {text!r}") from None
        if not (self.lo <= value <= self.hi):
            raise ParamError(
                f"--{what} {spec}: {key} must be in [{self.lo:g}, {self.hi:g}], got {value:g}"
            )
        if self.whole and value != int(value):
            raise ParamError(f"--{what} {spec}: {key} must be a whole number, got {value:g}")
        return value

    def describe(self) -> str:
        """``default`` and what the option may be, for a listing."""
        if self.choices:
            return f"{self.default} ({' or '.join(self.choices)})"
        return f"{self.default:g} [{self.lo:g}, {self.hi:g}]"
