"""Robot faults in the physics: what each ``faults.Fault`` changes in the compiled model and in
the plant's commands and readings, as the hardware would have it.

The model's changes (friction, a slack cable's length) are made once on a copy of the compiled
model; the rest happen in time, through ``FaultRig``'s hooks, which the plant calls every
control period: the magnets' gains and relays, the reels' play, a snapping cable, a push, the
IMU's error. Nothing here tells the controller what is wrong: it senses what the robot would
(``control.supervisor``).
"""

from __future__ import annotations

import copy
import math
from collections.abc import Sequence

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.faults import Fault, push_force, pushed_body
from springworm_sim.params import ParamError, Params


def faulted_model(model: mujoco.MjModel, faults: Sequence[Fault]) -> mujoco.MjModel:
    """A copy of ``model`` with the faults that change the model itself: every contact's
    friction scaled, the worm's masses scaled, slack cables made longer (the rest happens in
    time, ``FaultRig``)."""
    model = copy.copy(model)
    for fault in faults:
        if fault.kind == "friction":
            scale = fault.number("scale")
            model.geom_friction[:, 0] *= scale
            model.pair_friction[:, :2] *= scale
        elif fault.kind == "mass":
            worm = model.body_rootid == model.body_rootid[model.body(names.TAIL).id]
            model.body_mass[worm] *= fault.number("scale")
            model.body_inertia[worm] *= fault.number("scale")
        elif fault.kind == "slack-cable":
            tendon = model.tendon(names.cable(fault.index("cable"))).id
            model.tendon_range[tendon, 1] += fault.number("length")
    return model


class Relay:
    """A claw's relay that sticks ``state`` at its first switch at or after ``at`` s."""

    def __init__(self, at: float, state: bool) -> None:
        self.at, self.state = at, state
        self.stuck = False
        self.last: bool | None = None

    def __call__(self, t: float, command: bool) -> bool:
        """The relay's state (closed: True) under ``command`` at time ``t``."""
        if not self.stuck and t >= self.at and self.last is not None and command != self.last:
            self.stuck = True
        self.last = command
        return self.state if self.stuck else command


class FaultRig:
    """The faults that act in time, for the plant to apply every control period."""

    def __init__(
        self, model: mujoco.MjModel, params: Params, faults: Sequence[Fault], seed: int = 0
    ) -> None:
        self.model = model
        self.gain = np.ones((len(names.CLAWS), names.MAGNETS_PER_CLAW))
        self.open_coil = np.zeros(self.gain.shape, dtype=bool)  # dead magnets: no current
        self.relays: dict[str, Relay] = {}
        self.breaks: list[tuple[float, int]] = []  # (when, tendon id)
        self.pushes: list[tuple[float, float, np.ndarray]] = []  # (from, to, world force)
        self.backlash = 0.0  # rad of play at every reel
        self.imu_sigma = 0.0  # rad
        self.paint = 0.0  # m of extra air gap on the steel
        self.rng = np.random.default_rng([seed, 7])  # the IMU's errors, by the run's seed
        self.push_body = model.body(pushed_body(params)).id
        for fault in faults:
            self._add(fault, params)
        self.reel_out = np.zeros(names.N_CABLES)  # the reels' angles behind their play

    def _add(self, fault: Fault, params: Params) -> None:
        kind = fault.kind
        if kind in ("dead-magnet", "weak-magnet"):
            left = 0.0 if kind == "dead-magnet" else fault.number("fraction")
            magnet = names.CLAWS.index(str(fault["claw"])), fault.index("index")
            self.gain[magnet] *= left
            self.open_coil[magnet] |= kind == "dead-magnet"
        elif kind == "supply":
            self.gain *= fault.number("scale")
        elif kind == "stuck-relay":
            self.relays[str(fault["claw"])] = Relay(fault.number("at"), fault["state"] == "on")
        elif kind == "broken-cable":
            tendon = self.model.tendon(names.cable(fault.index("cable"))).id
            self.breaks.append((fault.number("at"), tendon))
        elif kind == "reel-backlash":
            self.backlash += math.radians(fault.number("angle_deg"))
        elif kind == "imu-noise":
            self.imu_sigma = math.hypot(self.imu_sigma, math.radians(fault.number("angle_deg")))
        elif kind == "paint":
            if params.claws.gap_levels > 1:
                raise ParamError(
                    "--fault paint: needs the force-gap law in Python (claws.gap_levels = 1)"
                )
            self.paint += fault.number("gap")
        elif kind == "push":
            start = fault.number("at")
            self.pushes.append((start, start + fault.number("duration"), push_force(fault)))

    def relay(self, claw: str, t: float, command: bool) -> bool:
        """The claw's relay state under ``command`` (a stuck one keeps its state)."""
        relay = self.relays.get(claw)
        return command if relay is None else relay(t, command)

    def reels(self, command: np.ndarray) -> np.ndarray:
        """The reels' angles under the motors' ``command``: each follows its motor once the
        motor has taken up the play (a play operator of width ``backlash``)."""
        half = self.backlash / 2
        self.reel_out = np.clip(self.reel_out, command - half, command + half)
        return self.reel_out.copy()

    def act(self, data: mujoco.MjData) -> None:
        """Snap the cables whose time has come and apply the pushes due now."""
        t = data.time
        for when, tendon in self.breaks:
            if t >= when:
                self.model.tendon_limited[tendon] = 0
        force = sum((f for start, end, f in self.pushes if start <= t < end), np.zeros(3))
        data.xfrc_applied[self.push_body, :3] = force

    def imu(self, axes: np.ndarray) -> np.ndarray:
        """The tail's axes as the noisy IMU reads them: rotated by a fresh small random
        rotation, ``imu_sigma`` about each axis."""
        if not self.imu_sigma:
            return axes
        rotvec = self.rng.normal(0.0, self.imu_sigma, 3)
        quat = np.zeros(4)
        mujoco.mju_axisAngle2Quat(
            quat, rotvec / (np.linalg.norm(rotvec) or 1.0), np.linalg.norm(rotvec)
        )
        turn = np.zeros(9)
        mujoco.mju_quat2Mat(turn, quat)
        noisy: np.ndarray = turn.reshape(3, 3) @ axes
        return noisy
