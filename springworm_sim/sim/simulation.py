"""The simulated robot: step the physics in control periods, sense what the robot senses,
and record a trajectory.

``runner.rollout`` drives it with a controller; rendering never happens here:
``render.render_video`` replays a recorded trajectory afterwards.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.faults import Fault
from springworm_sim.interfaces import Controller, Observation
from springworm_sim.params import ParamError, Params
from springworm_sim.robot.cables import cable_tensions
from springworm_sim.scenes import Scene
from springworm_sim.sim.faults import FaultRig, faulted_model
from springworm_sim.sim.stability import check_stable

RECORD_S = 0.01  # s between recorded samples (100 Hz)
SEATED_GAP = 1e-4  # m: a magnet this close to the steel is seated (flat on it, as a gauge tells)
SENSE_RANGE = 0.002  # m: a Hall sensor in a magnet senses steel this close
SENSED = (SENSE_RANGE, SEATED_GAP)  # the gaps under which a magnet counts as each
CONTROL_S = 0.005  # s between controller updates (200 Hz, a microcontroller's loop)
SETTLE_S = 0.5  # s with both claws on before the gait starts

# One recorded sample: time, qpos, the plates' sites, the magnets' positions, each claw's
# magnets on, each claw's seated magnets.
Record = tuple[float, np.ndarray, np.ndarray, np.ndarray, tuple[bool, ...], tuple[int, ...]]


@dataclass
class Trajectory:
    """What a rollout recorded, in world coordinates (m, s)."""

    time: np.ndarray  # (n,)
    qpos: np.ndarray  # (n, nq), for replay
    tail: np.ndarray  # (n, 3) O0, centre of the tail plate's inner face
    head: np.ndarray  # (n, 3) O1
    claws: dict[str, np.ndarray]  # claw -> (n, 3) mean position of its magnets
    magnets_on: dict[str, np.ndarray]  # claw -> (n,) bool command
    seated: dict[str, np.ndarray]  # claw -> (n,) magnets seated, as last sensed
    phase_log: list[tuple[float, int, str, str]]  # (time, phase index, anchoring claw, gait)
    cycle_log: list[float]  # when each gait cycle completed
    cycles: int
    start_time: float  # when the gait started (after the settle)
    wall_time_s: float
    qpos0: np.ndarray  # (nq,) the start, after the seed's perturbation
    qpos_final: np.ndarray  # (nq,) the state after the last step
    controls: np.ndarray  # (n_updates, nu) data.ctrl after each controller update, for replay
    control_every: int  # physics steps per controller update
    info: dict[str, Any] = field(default_factory=dict)


def _claw_ids(
    lookup: Callable[[str], Any], name: Callable[[str, int], str], claw: str
) -> np.ndarray:
    """Ids of a claw's magnets 0..4 in a compiled scene: ``lookup`` is ``model.actuator`` or
    ``model.body``, ``name`` the magnet's name."""
    return np.array([lookup(name(claw, j)).id for j in range(names.MAGNETS_PER_CLAW)])


def worm_geoms(model: mujoco.MjModel) -> np.ndarray:
    """Which geoms are the worm's: those on the bodies under its free root, the tail plate."""
    root = model.body_rootid[model.body(names.TAIL).id]
    worm: np.ndarray = model.body_rootid[model.geom_bodyid] == root
    return worm


def _pad_slots(model: mujoco.MjModel, magnet_bodies: dict[str, np.ndarray]) -> np.ndarray:
    """Each geom's magnet slot, claw index * 5 + magnet index, or -1 if not a magnet's pad."""
    pad_slot = np.full(model.ngeom, -1)
    for k, claw in enumerate(names.CLAWS):
        for j, body in enumerate(magnet_bodies[claw]):
            pad_slot[model.geom_bodyid == body] = k * names.MAGNETS_PER_CLAW + j
    return pad_slot


def _magnet_actuators(
    model: mujoco.MjModel, claw: str, params: Params
) -> tuple[np.ndarray, np.ndarray]:
    """Ids of every actuator of a claw's magnets, each magnet's own and its inner gap bands'
    at each pad, which the plant switches together; and which magnet (0-4) each drives."""
    c = params.claws
    bands = [
        (model.actuator(names.magnet_band(claw, j, k, p)).id, j)
        for j in range(names.MAGNETS_PER_CLAW)
        for k in range(c.gap_levels - 1)
        for p in range(c.pads_per_magnet)
    ]
    own = _claw_ids(model.actuator, names.magnet_actuator, claw)
    band_ids = np.array([b for b, _ in bands], dtype=own.dtype)
    of = np.array([j for _, j in bands], dtype=int)
    return np.concatenate([own, band_ids]), np.concatenate([np.arange(len(own)), of])


def _curvature(model: mujoco.MjModel) -> np.ndarray:
    """Each geom's curvature (1/m) as a magnet's flat face sees it; 0 where none is stored."""
    curvature: np.ndarray = (
        model.geom_user[:, names.CURVATURE_USER] if model.nuser_geom else np.zeros(model.ngeom)
    )
    return curvature


class Plant:
    """The robot's hardware interface in a compiled scene: reels, magnets and what to record.

    Where the model carries the magnets' force-gap law (``claws.gap_levels`` > 1: each magnet's
    nested gap bands, ``robot.claws``) the plant only switches a claw's magnets on or off, as a
    relay does; with one band (the default) it sets each magnet's pull from its gap every
    control period, the law in Python. ``rig`` puts the run's faults into the commands and
    readings (``sim.faults``). With ``monitor`` it also reads what the drivers measure, each
    coil's current and each cable's tension, for a supervisor; without, those cost nothing."""

    def __init__(
        self,
        model: mujoco.MjModel,
        params: Params,
        rig: FaultRig | None = None,
        monitor: bool = False,
    ) -> None:
        self.rig = rig
        self.monitor = monitor
        self.reels = np.array(
            [model.actuator(names.reel(i)).id for i in range(1, names.N_CABLES + 1)]
        )
        actuators = {c: _magnet_actuators(model, c, params) for c in names.CLAWS}
        self.magnets = {c: ids for c, (ids, _) in actuators.items()}
        self.magnet_of = {c: of for c, (_, of) in actuators.items()}  # each one's magnet, 0-4
        shape = (len(names.CLAWS), names.MAGNETS_PER_CLAW)
        gain = rig.gain if rig is not None else np.ones(shape)
        self.gain = {c: gain[k][self.magnet_of[c]] for k, c in enumerate(names.CLAWS)}
        # a dead magnet's coil is open: it draws no current (a weak one draws its rated current)
        open_coil = rig.open_coil if rig is not None else np.zeros(shape, dtype=bool)
        self.coil = (~open_coil).astype(float).ravel()
        self.tensions = cable_tensions(model)
        self.magnet_bodies = {c: _claw_ids(model.body, names.magnet, c) for c in names.CLAWS}
        self.magnet_ids = np.concatenate([self.magnet_bodies[c] for c in names.CLAWS])
        self.tail = model.body(names.TAIL).id
        pad_slot = _pad_slots(model, self.magnet_bodies)
        # The same slots with every other geom in one spare slot past the magnets, so that
        # sense takes the nearest pad of each magnet over all contacts without a filter.
        self._slot = np.where(pad_slot >= 0, pad_slot, pad_slot.max() + 1)
        self.gap = np.full((len(names.CLAWS), names.MAGNETS_PER_CLAW), np.inf)  # m, nearest pad
        self.pull = np.ones_like(self.gap)  # each magnet's pull when on, a fraction of its force
        # the law in Python (one band), or in the model
        self.claws = params.claws if params.claws.gap_levels == 1 else None
        # The air gap (m) a flat magnet face adds on each geom, from its curvature (see
        # Claws.pull_fraction); none on a pad, so that a contact's sum over its two geoms gives it.
        # Paint on the steel adds its thickness to every geom's air gap but the pads'.
        paint = rig.paint if rig is not None else 0.0
        steel_gap = params.claws.face_gap(_curvature(model)) + paint
        self.face_gap = np.where(pad_slot >= 0, 0.0, steel_gap)
        self.on = {claw: True for claw in names.CLAWS}  # as commanded
        self.closed = dict(self.on)  # each claw's relay as it is
        self.sites = np.array([model.site(s).id for s in (names.TAIL_ORIGIN, names.HEAD_ORIGIN)])

    def sense(self, data: mujoco.MjData) -> Observation:
        """What the robot senses: the tail IMU's orientation and how many magnets of each claw
        sense steel within range (a pad within ``SENSE_RANGE``, as a Hall sensor in it would
        tell) and how many are seated (within ``SEATED_GAP``)."""
        n = self.gap.size
        contact = data.contact
        slot = self._slot[contact.geom].min(axis=1)  # a contact touches at most one pad
        gap = np.full(n + 1, np.inf)  # each magnet's nearest pad to steel (m), then the rest
        np.minimum.at(gap, slot, contact.dist)
        self.gap = gap[:n].reshape(self.gap.shape)
        if self.claws is not None:  # the force-gap law in Python, at the air gap of each magnet
            air = np.full(n + 1, np.inf)
            faces = self.face_gap[contact.geom].sum(axis=1)
            np.minimum.at(air, slot, np.maximum(contact.dist, 0.0) + faces)
            self.pull = self.claws.pull_at(air[:n]).reshape(self.gap.shape)
        gaps = gap[:n].tolist()
        touching, seated = ([g <= limit for g in gaps] for limit in SENSED)
        m = names.MAGNETS_PER_CLAW
        head, tail = names.CLAWS
        axes = data.xmat[self.tail].reshape(3, 3).copy()
        return Observation(
            axes if self.rig is None else self.rig.imu(axes),
            {head: sum(touching[:m]), tail: sum(touching[m:])},
            data.site_xpos[self.sites],  # a copy, as fancy indexing makes
            {head: sum(seated[:m]), tail: sum(seated[m:])},
            *(self._drivers(data) if self.monitor else (None, None)),
        )

    def _drivers(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """What the drivers measure: each coil's current (1 on, 0 with its relay or coil open)
        and each cable's tension (N)."""
        m = names.MAGNETS_PER_CLAW
        relays = np.repeat([float(self.closed[c]) for c in names.CLAWS], m)
        return relays * self.coil, self.tensions(data)

    def claw_positions(self, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """Each claw's position (world, m): the mean of its magnets, as the metrics take it."""
        return dict(zip(names.CLAWS, self.claw_means(data.xpos[self.magnet_ids]), strict=True))

    @staticmethod
    def claw_means(magnets: np.ndarray) -> np.ndarray:
        """(..., 2, 3) claw positions from (..., 10, 3) magnet positions, claw by claw."""
        per_claw = magnets.reshape(*magnets.shape[:-2], len(names.CLAWS), names.MAGNETS_PER_CLAW, 3)
        means: np.ndarray = per_claw.mean(axis=-2)
        return means

    def apply(
        self, data: mujoco.MjData, reel_angles: np.ndarray, head_on: bool, tail_on: bool
    ) -> None:
        self.on = {"head": head_on, "tail": tail_on}
        rig = self.rig
        if rig is not None:
            self.closed = {c: rig.relay(c, data.time, on) for c, on in self.on.items()}
            reel_angles = rig.reels(reel_angles)
            rig.act(data)
        else:
            self.closed = self.on
        data.ctrl[self.reels] = reel_angles
        for k, claw in enumerate(names.CLAWS):
            # every band of every magnet of the claw, or each magnet at its pull (one band:
            # one actuator a magnet, in magnet order)
            pull = 1.0 if self.claws is None else self.pull[k]
            data.ctrl[self.magnets[claw]] = float(self.closed[claw]) * pull * self.gain[claw]


def start_qpos(model: mujoco.MjModel, seed: int) -> np.ndarray:
    """The scene's start pose perturbed as a person placing the robot would: +-0.5 mm and
    +-0.5 deg, drawn from ``seed`` (seed 0: the pose as built). Every backend starts here."""
    qpos: np.ndarray = model.qpos0.copy()
    rng = np.random.default_rng(seed)
    adr = model.joint(names.ROOT_JOINT).qposadr[0]
    qpos[adr : adr + 2] += rng.uniform(-5e-4, 5e-4, 2) * (seed != 0)
    yaw = rng.uniform(-1, 1) * np.radians(0.5) * (seed != 0)
    turn = np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])
    quat = qpos[adr + 3 : adr + 7].copy()
    mujoco.mju_mulQuat(qpos[adr + 3 : adr + 7], turn, quat)
    return qpos


class Simulation:
    """A compiled scene stepped under the plant's commands and recorded as it goes: the one
    stepping loop that rollouts and the environment (``runner.env``) share."""

    def __init__(
        self,
        scene: Scene,
        seed: int = 0,
        model: mujoco.MjModel | None = None,
        label: str = "",
        faults: Sequence[Fault] = (),
        monitor: bool = False,
    ) -> None:
        if seed < 0:
            raise ParamError(f"seed: must be an integer >= 0, got {seed}")
        self.label = label or scene.name  # names the run in a divergence error
        self.model = model if model is not None else scene.spec.compile()
        rig = None
        if faults:  # on a copy: a model given may be shared with other runs
            self.model = faulted_model(self.model, faults)
            rig = FaultRig(self.model, scene.params, faults, seed)
        self.faults = tuple(faults)
        self.data = data = mujoco.MjData(self.model)
        data.qpos[:] = start_qpos(self.model, seed)
        mujoco.mj_forward(self.model, data)
        self.qpos0 = data.qpos.copy()
        self.plant = Plant(self.model, scene.params, rig, monitor)
        dt = self.model.opt.timestep
        self.record_every = max(1, round(RECORD_S / dt))
        self.control_every = max(1, round(CONTROL_S / dt))
        self.steps = 0
        self.rows: list[Record] = []
        self.controls: list[np.ndarray] = []
        self.obs = self.plant.sense(data)

    def settle(self) -> None:
        """Both claws on and the reels at rest for ``SETTLE_S``, as a person sets the robot
        down: how every rollout and episode starts."""
        while self.data.time < SETTLE_S:
            self.sense()
            self.apply(np.zeros(names.N_CABLES), True, True)
            self.advance(self.control_every)

    def sense(self) -> Observation:
        """What the robot senses now (and each magnet's pull, for the next command)."""
        self.obs = self.plant.sense(self.data)
        return self.obs

    def apply(self, reel_angles: np.ndarray, head_on: bool, tail_on: bool) -> None:
        """Command the reels and magnets until the next command (one control period)."""
        self.plant.apply(self.data, reel_angles, head_on, tail_on)
        self.controls.append(self.data.ctrl.copy())

    def advance(self, n: int) -> None:
        """``n`` physics steps, the state recorded before every ``record_every``-th is taken,
        so that a record holds the state the plant last sensed; the steps between two records
        go to MuJoCo in one call, out of Python's way."""
        end = self.steps + n
        while self.steps < end:
            since = self.steps % self.record_every  # steps since the last recorded one
            if since == 0:
                self.record()
            k = min(end - self.steps, self.record_every - since)
            mujoco.mj_step(self.model, self.data, nstep=k)
            self.steps += k

    def record(self) -> None:
        """Record the state now (``advance`` does every ``RECORD_S``; an episode records its
        final state too, which comes after the last sample)."""
        data, plant = self.data, self.plant
        check_stable(self.model, data, f"rollout {self.label}")
        self.rows.append(
            (
                data.time,
                data.qpos.copy(),
                data.site_xpos[plant.sites],
                data.xpos[plant.magnet_ids],
                tuple(plant.on.values()),
                tuple(self.obs.magnets_seated.values()),
            )
        )

    def trajectory(
        self,
        wall_time_s: float,
        controller: Controller | None = None,
        phase_log: list[tuple[float, int, str, str]] | None = None,
    ) -> Trajectory:
        """What was recorded, with the controller's phase and cycle logs (without one, the
        ``phase_log`` given, if any)."""
        rows, data = self.rows, self.data
        plates = np.array([r[2] for r in rows])  # (n, 2, 3): O0 and O1
        claws = self.plant.claw_means(np.array([r[3] for r in rows]))  # (n, 2, 3)
        on, seated = np.array([r[4] for r in rows]), np.array([r[5] for r in rows])
        warnings = {int(i): int(w.number) for i, w in enumerate(data.warning) if w.number}
        return Trajectory(
            time=np.array([r[0] for r in rows]),
            qpos=np.array([r[1] for r in rows]),
            tail=plates[:, 0],
            head=plates[:, 1],
            claws=dict(zip(names.CLAWS, claws.transpose(1, 0, 2), strict=True)),
            magnets_on=dict(zip(names.CLAWS, on.T, strict=True)),
            seated=dict(zip(names.CLAWS, seated.T, strict=True)),
            phase_log=list(controller.phase_log) if controller else list(phase_log or []),
            cycle_log=list(controller.cycle_log) if controller else [],
            cycles=controller.cycles if controller else 0,
            start_time=SETTLE_S,
            wall_time_s=wall_time_s,
            qpos0=self.qpos0,
            qpos_final=data.qpos.copy(),
            controls=np.array(self.controls),
            control_every=self.control_every,
            info={
                "warnings": warnings,
                "timestep": self.model.opt.timestep,
                "faults": [fault.spec for fault in self.faults],
            },
        )
