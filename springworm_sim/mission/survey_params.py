"""The survey's limits on a sortie and its time estimate (``SurveyParams``): what the planner
weighs looks and legs by."""

from __future__ import annotations

from dataclasses import dataclass

from springworm_sim.mission.leg import TURN_STEP_DEG
from springworm_sim.params import ParamError
from springworm_sim.params.fields import check_ranges


@dataclass(frozen=True)
class SurveyParams:
    """The sorties' limits and the time estimate (SI units); all assumed."""

    tether: float = 3.0  # m of power and signal cable beyond the entry: the farthest along its
    # legs a sortie may go (assumed: the head's 2.5 m across, entered at its edge, with spare)
    max_sortie_s: float = 1800.0  # s of simulated time per sortie (assumed: the holding
    # electromagnets' coils warm up when on for long, and an operator's half-hour stint)
    look_step_deg: float = 10.0  # degrees between the headings looked along from a station
    # (assumed: a ring point every 10 degrees, and the camera's 93 degree wide view)
    stride_s: float = 4.0  # s per 34 mm stride (estimate: the crawl's 4 s cycle, 8.5 mm/s)
    turn_s_per_deg: float = 0.2  # s per degree turned (estimate: a turning cycle of up to 20
    # degrees takes about a crawl cycle's 4 s)
    look_s: float = 1.0  # s held still per look (assumed: the inspection's 1 s in view)
    place_tolerance: float = 0.02  # m a look's station may be off along and across the way
    # (measured, scripts/fly_tour.py: the pilot stops within half a 34 mm stride along, and
    # arrives up to about 25 mm to the side)
    heading_tolerance_deg: float = 3.0  # degrees a look's heading may be off (measured: the
    # gait's 2 degree steps, turns ending up to 3 degrees short)
    looks_per_point: int = 2  # covers wanted at each ring point where its looks allow: a look
    # where the worm turns all round counts as two, looks at tight stations count one each when
    # their stations are twice the place tolerance apart (measured: with one, the whole
    # inspection lost 1 to 4 points of six rings, each seen from one tight station whose looks
    # the worm, off it, could not turn to; ``mission.redundancy``)

    def __post_init__(self) -> None:
        limits = {
            "tether": (0.1, 100.0),
            "max_sortie_s": (1.0, 1e6),
            "look_step_deg": (TURN_STEP_DEG, 180.0),
            "stride_s": (0.1, 100.0),
            "turn_s_per_deg": (0.0, 10.0),
            "look_s": (0.0, 600.0),
            "place_tolerance": (0.0, 0.2),
            "heading_tolerance_deg": (0.0, 30.0),
        }
        check_ranges(self, "survey", limits)
        if self.looks_per_point not in (1, 2):
            raise ParamError(
                f"survey.looks_per_point: must be 1 or 2, got {self.looks_per_point!r}"
            )
        steps = self.look_step_deg / TURN_STEP_DEG
        if abs(steps - round(steps)) > 1e-9:
            raise ParamError(
                f"survey.look_step_deg: must be a whole multiple of the gait's "
                f"{TURN_STEP_DEG:g} degree turns, got {self.look_step_deg:g}"
            )

    def station_s(self, turns: tuple[float, ...]) -> float:
        """Time (s) of a station's looks: out to the farthest left turn and back, the same to
        the right, and the hold of each look."""
        left = max((t for t in turns if t > 0), default=0.0)
        right = max((-t for t in turns if t < 0), default=0.0)
        return 2 * (left + right) * self.turn_s_per_deg + len(turns) * self.look_s
