"""Metrics: pure functions of a recorded trajectory and the surface it was recorded on."""

from __future__ import annotations

import itertools
from collections.abc import Iterable
from typing import Any

import numpy as np

from springworm_sim.names import CLAWS
from springworm_sim.scenes.surfaces import Plane, Surface
from springworm_sim.sim.simulation import Trajectory

FALL_HEIGHT = 0.03  # m: both claws this far off the surface means the worm lost its hold
FALL_SLIP = 0.03  # m: a holding claw that slides this far has lost its hold
PHASE_COLUMNS = (
    "gait",
    "phase",
    "anchor",
    "start_s",
    "duration_s",
    *(f"{c}_advance_mm" for c in CLAWS),
    "slip_mm",
    "heading_deg",
    *(f"{c}_seated_{end}" for c in CLAWS for end in ("start", "end")),
)


def body_centre(traj: Trajectory) -> np.ndarray:
    """Midpoint of the tail and head plates (n, 3)."""
    centre: np.ndarray = (traj.tail + traj.head) / 2.0
    return centre


def heading(traj: Trajectory, surface: Surface) -> np.ndarray:
    """Unwrapped heading (rad) of the tail-to-head axis in the local tangent plane, measured
    from the surface's local forward direction about its normal (+ = to the left)."""
    axis = traj.head - traj.tail
    centre = body_centre(traj)
    left, up = surface.left(centre), surface.forward_at(centre)  # (n, 3), or (3,) where constant
    angle = np.arctan2((axis * left).sum(axis=-1), (axis * up).sum(axis=-1))
    unwrapped: np.ndarray = np.unwrap(angle)
    return unwrapped


def advance(traj: Trajectory, surface: Surface, direction: str = "forward") -> float:
    """Net advance (m) of the body centre along the intended direction on the surface."""
    centre = body_centre(traj)
    return surface.advance(centre[_gait_start(traj)], centre[-1], direction)


def _gait_start(traj: Trajectory) -> int:
    return int(np.searchsorted(traj.time, traj.start_time))


def fell(traj: Trajectory, surface: Surface) -> bool:
    """True when the worm lost its hold: both claws off the surface at once, or a holding claw
    sliding away (``FALL_SLIP``), as a worm with its magnets off does down a wall; in a gait
    phase, or in the settle before the gait, when both claws hold."""
    off = bool(np.any(both_off(surface, traj.claws.values())))
    settle = slice(0, int(np.searchsorted(traj.time, traj.start_time)))  # before the gait
    settle_slip = (
        max((_slip(traj, surface, c, settle) for c in traj.claws), default=0.0)
        if settle.stop >= 2
        else 0.0
    )
    return off or max(max_slip(traj, surface), settle_slip) > FALL_SLIP


def _phase_spans(traj: Trajectory) -> list[tuple[str, int, str, slice]]:
    """(gait, phase index, anchoring claw, recorded samples) for each logged phase with at
    least two samples, the last running to the end of the recording. The samples are a slice
    (the recording's clock only runs forward), not a mask: a whole inspection logs tens of
    thousands of phases over millions of samples."""
    log = [*traj.phase_log, (traj.time[-1] + 1.0, -1, "", "")]
    bounds = np.searchsorted(traj.time, [when for when, *_ in log])  # first sample at or after
    return [
        (gait, index, anchor, slice(int(k0), int(k1)))
        for (_, index, anchor, gait), k0, k1 in zip(log[:-1], bounds[:-1], bounds[1:], strict=True)
        if k1 - k0 >= 2
    ]


def both_off(surface: Surface, claws: Iterable[np.ndarray]) -> np.ndarray:
    """Whether both claws (positions (..., 3) each) are ``FALL_HEIGHT`` off the surface."""
    heights = np.stack([surface.height(pos) for pos in claws])
    off: np.ndarray = np.all(heights > FALL_HEIGHT, axis=0)
    return off


def holding(anchor: str, claws: Iterable[str]) -> list[str]:
    """The claws that hold in a phase anchored by ``anchor`` (none when both are off)."""
    return [c for c in claws if anchor in (c, "both")]


def drift_along(surface: Surface, start: np.ndarray, pos: np.ndarray) -> np.ndarray:
    """Distance (m) along the surface (the normal part at ``start`` taken out) from ``start``
    to each of ``pos`` (..., 3)."""
    drift = pos - start
    normal = surface.normal(start)
    along: np.ndarray = np.linalg.norm(drift - np.multiply.outer(drift @ normal, normal), axis=-1)
    return along


def _slip(traj: Trajectory, surface: Surface, claw: str, span: slice) -> float:
    """Largest drift (m) of ``claw`` along the surface from where it was at the span's start."""
    pos = traj.claws[claw][span]
    return float(np.max(drift_along(surface, pos[0], pos)))


def max_slip(traj: Trajectory, surface: Surface) -> float:
    """Largest drift (m) of a holding claw, along the surface, over one phase it held alone."""
    return max(
        (
            _slip(traj, surface, claw, span)
            for _, _, anchor, span in _phase_spans(traj)
            for claw in holding(anchor, traj.claws)
        ),
        default=0.0,
    )


def phases(traj: Trajectory, surface: Surface, direction: str = "forward") -> list[dict[str, Any]]:
    """One row per gait phase (lengths in mm, angles in degrees): the gait (in a command stream,
    the command), which claw held, how far each claw moved along the intended direction, the
    holding claws' largest slide, the heading at the phase's end, and each claw's seated magnets
    at its start and end: what tells a gait that lands a claw on too few magnets from one whose
    holding claw slides. Rounded to the recording's resolution (ms, 0.01 mm and 0.01 degree),
    for a table a person reads."""
    head = heading(traj, surface)
    rows = []
    for gait, index, anchor, span in _phase_spans(traj):
        k0, k1 = span.start, span.stop - 1
        row = {
            "gait": gait,
            "phase": index,
            "anchor": anchor,
            "start_s": round(float(traj.time[k0]), 3),
            "duration_s": round(float(traj.time[k1] - traj.time[k0]), 3),
        }
        for claw, pos in traj.claws.items():
            row[f"{claw}_advance_mm"] = round(surface.advance(pos[k0], pos[k1], direction) * 1e3, 2)
        slip = max(
            (_slip(traj, surface, c, span) for c in holding(anchor, traj.claws)), default=0.0
        )
        row["slip_mm"] = round(slip * 1e3, 2)
        row["heading_deg"] = round(float(np.degrees(head[k1] - head[_gait_start(traj)])), 2)
        for claw, seated in traj.seated.items():
            row[f"{claw}_seated_start"] = int(seated[k0])
            row[f"{claw}_seated_end"] = int(seated[k1])
        rows.append(row)
    return rows


def stride(traj: Trajectory, surface: Surface, direction: str = "forward") -> float | None:
    """Mean advance (m) per complete gait cycle, between consecutive cycle completions."""
    if len(traj.cycle_log) < 2:
        return None
    centre = body_centre(traj)
    idx = np.searchsorted(traj.time, traj.cycle_log)
    idx = idx[idx < len(traj.time)]
    steps = [surface.advance(centre[a], centre[b], direction) for a, b in itertools.pairwise(idx)]
    return float(np.mean(steps)) if steps else None


def crossed(traj: Trajectory, surface: Surface, crossing: float | None) -> bool | None:
    """Both claws beyond the obstacle's far edge (along the start's forward direction) at the
    end; None where the scene has no obstacle."""
    if crossing is None:
        return None
    if not isinstance(surface, Plane):
        raise TypeError(f"an obstacle's crossing is measured on a plane, not a {surface}")
    ahead = [
        (traj.claws[c][-1] - surface.origin) @ surface.forward_at(traj.claws[c][-1]) - crossing
        for c in traj.claws
    ]
    return bool(min(ahead) > 0 and not fell(traj, surface))


def summarise(
    traj: Trajectory, surface: Surface, direction: str = "forward", crossing: float | None = None
) -> dict[str, Any]:
    """The rollout metrics (lengths in mm, angles in degrees)."""
    start = _gait_start(traj)
    moving = traj.time[-1] - traj.time[start]
    dist = advance(traj, surface, direction)
    head = heading(traj, surface)
    sim_time = float(traj.time[-1])
    return {
        "sim_time_s": sim_time,
        "wall_time_s": traj.wall_time_s,
        "real_time_factor": sim_time / traj.wall_time_s if traj.wall_time_s > 0 else None,
        "distance_mm": dist * 1e3,
        "mean_speed_mm_s": dist / moving * 1e3 if moving > 0 else 0.0,
        "stride_mm": None if (s := stride(traj, surface, direction)) is None else s * 1e3,
        "cycles": traj.cycles,
        "heading_change_deg": float(np.degrees(head[-1] - head[start])),
        "fell": fell(traj, surface),
        "crossed": crossed(traj, surface, crossing),
        "max_slip_mm": max_slip(traj, surface) * 1e3,
        "faults": traj.info.get("faults", []),
        # what the fault supervisor noticed (control.supervisor); None where none watched
        "faults_detected": traj.info.get("faults_detected"),
    }
