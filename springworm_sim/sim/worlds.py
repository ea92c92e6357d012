"""N worlds of one scene stepped together on MuJoCo Warp (``pip install -e ".[warp]"``): the
batched backend for sweeps and learners, on a GPU or, slowly, on Warp's CPU device.

It is the plant of ``sim.simulation`` for a batch: every control period the robot's hardware
interface runs on the device, not in a Python loop over worlds. Warp kernels (``sim.kernels``)
do what ``Plant.sense`` and ``Plant.apply`` do for one world: the first reduces the contacts of
every world to each magnet's nearest pad (the sensed gap) and its air gap (the contact's gap
plus the air a flat face adds on a curved surface), by an atomic minimum per (world, magnet);
the others hold each reel's target to its travel and to 85 rpm from the last target (as
``runner.env.SpringWormEnv`` does) and set each magnet's control to its claw's switch times the
force-gap law at its air gap (``Claws.pull_at``, or the switch alone where the model's nested
gap bands carry the law). On CUDA one control period (the kernels and its physics steps) is
captured once as a CUDA graph and replayed.

MJWarp computes in float32 where C MuJoCo computes in float64, so the worlds track C's for a
while and then drift apart as any two chaotic contact simulations do (the tests bound it).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields
from typing import Any

import mujoco_warp as mjw
import numpy as np
import warp as wp

from springworm_sim import names
from springworm_sim.params import ParamError, SimulationError
from springworm_sim.scenes import Scene
from springworm_sim.sim import kernels
from springworm_sim.sim.simulation import (
    CONTROL_S,
    SEATED_GAP,
    SENSE_RANGE,
    SETTLE_S,
    Plant,
    start_qpos,
)

wp.config.log_level = wp.LOG_WARNING  # no line for each kernel module Warp loads

NCONMAX = 128  # contacts a world may hold: the flat crawl has about 30, a pipe or sphere more
NJMAX = 256  # constraint rows a world may hold (about 90 on the flat crawl; MJWarp needs >= 256)
MAGNETS = len(names.CLAWS) * names.MAGNETS_PER_CLAW
# Overflows that make a world's step wrong (too many contacts or rows for the buffers); the
# solver's iteration limits are not among them, as C MuJoCo does not flag those either.
FATAL = mjw.OverflowType.NEFC | mjw.OverflowType.BROADPHASE | mjw.OverflowType.NARROWPHASE


def _device_array(values: Any, dtype: Any, device: str) -> Any:
    return wp.array(np.ascontiguousarray(values), dtype=dtype, device=device)


@dataclass(frozen=True)
class BatchObservation:
    """What every world's robot senses after a control period, on the host (first axis: world):
    the ``SpringWormGymEnv`` observation's parts, batched."""

    time: np.ndarray  # (n,) s, the settle included
    tail_axes: np.ndarray  # (n, 3, 3) columns x0, y0, z0 of the tail plate
    gaps: np.ndarray  # (n, 2, 5) m, each magnet's nearest pad to steel (inf: none)
    plates: np.ndarray  # (n, 2, 3) O0 and O1, the tail and head plates' centres
    claw_positions: np.ndarray  # (n, 2, 3) head, tail claws: the mean of their magnets
    reel_angles: np.ndarray  # (n, 4) rad, the reels' encoders
    reel_targets: np.ndarray  # (n, 4) rad, the commands as held to the reels' limits
    cable_lengths: np.ndarray  # (n, 4) m
    cable_tension: np.ndarray  # (n, 4) N

    @property
    def magnets_in_range(self) -> np.ndarray:
        return self.gaps <= SENSE_RANGE

    @property
    def magnets_seated(self) -> np.ndarray:
        return self.gaps <= SEATED_GAP


def warp_device(device: str | None) -> str:
    """The Warp device to run on: ``device`` if given (e.g. "cpu", "cuda:0"), else Warp's
    default (the first GPU where there is one)."""
    wp.init()
    try:
        return str(wp.get_device(device))
    except (RuntimeError, ValueError) as err:
        raise ParamError(f"device: {device!r} is not a Warp device here ({err})") from err


class Worlds:
    """``n`` worlds of ``scene`` on MuJoCo Warp, each started from its seed's pose and settled
    as a rollout starts (by ``reset``, which ``seeds`` calls at once); ``step`` runs one control
    period (5 ms) of every world under its command. Observations and states come back to the
    host as numpy arrays. ``graph=False`` launches each kernel instead of replaying a period's
    CUDA graph (the same results; for debugging and the tests)."""

    def __init__(
        self,
        scene: Scene,
        n: int,
        seeds: Sequence[int] | None = None,
        device: str | None = None,
        nconmax: int = NCONMAX,
        njmax: int = NJMAX,
        graph: bool = True,
    ) -> None:
        if n < 1:
            raise ParamError(f"worlds: must be an integer >= 1, got {n}")
        self.scene, self.n = scene, n
        self.device = warp_device(device)
        self.model = model = scene.spec.compile()
        plant = Plant(model, scene.params)
        self.plant = plant
        self.dt = model.opt.timestep
        self.control_every = max(1, round(CONTROL_S / self.dt))
        self.period = self.control_every * self.dt
        cables = scene.params.cables
        self.max_turn = cables.max_cable_speed / cables.reel_radius * self.period * (1 + 1e-9)
        self._radius = cables.reel_radius
        self._tendons = np.array(
            [model.tendon(names.cable(i)).id for i in range(1, names.N_CABLES + 1)]
        )
        with wp.ScopedDevice(self.device):
            self._m = mjw.put_model(model)
            self._d = mjw.make_data(model, nworld=n, nconmax=nconmax, njmax=njmax)
            self._device_plant()
        self._graph: Any = None
        self._starts: tuple[dict[str, np.ndarray], np.ndarray, np.ndarray, BatchObservation] | None
        self._starts = None  # keep_starts's
        # Restarted worlds' kept observations (but the clock), until the next period
        self._pending: tuple[np.ndarray, dict[str, np.ndarray]] | None = None
        self._capture = graph  # on CUDA: a control period as one graph (False: kernel launches)
        self.steps = np.zeros(n, dtype=np.int64)  # physics steps since each world's start
        self.seeds = np.zeros(n, dtype=np.int64)
        if seeds is not None:
            self.reset(seeds)

    def _device_plant(self) -> None:
        """The plant's tables and state on the device: each geom's magnet slot and face gap,
        each world's sensed gaps, commands and last reel targets, and the kernels' arguments."""
        model, plant, n, dev, ctrl = self.model, self.plant, self.n, self.device, self._d.ctrl
        low, high = model.actuator_ctrlrange[plant.reels].T
        magnets = np.concatenate([plant.magnets[c] for c in names.CLAWS])
        slots = np.concatenate(
            [_magnet_slots(plant, claw, k) for k, claw in enumerate(names.CLAWS)]
        )
        law = (int(plant.claws is not None), float(self.scene.params.claws.air_gap_scale))
        self._slot = _device_array(plant._slot, int, dev)
        self._face = _device_array(plant.face_gap, float, dev)
        self._gap = wp.zeros((n, MAGNETS + 1), dtype=float, device=dev)
        self._air = wp.zeros((n, MAGNETS + 1), dtype=float, device=dev)
        self._target = wp.zeros((n, names.N_CABLES), dtype=float, device=dev)
        self._last = wp.zeros((n, names.N_CABLES), dtype=float, device=dev)
        self._on = wp.zeros((n, len(names.CLAWS)), dtype=float, device=dev)
        self._reel_args = (
            _device_array(low, float, dev),
            _device_array(high, float, dev),
            float(self.max_turn),
            _device_array(plant.reels, int, dev),
            ctrl,
        )
        self._magnet_args = (
            _device_array(magnets, int, dev),
            _device_array(slots, int, dev),
            *law,
            ctrl,
        )

    # -- one control period on the device -----------------------------------------------------

    def _sense(self) -> None:
        d = self._d
        self._gap.fill_(np.inf)
        self._air.fill_(np.inf)
        c = d.contact
        wp.launch(
            kernels.sense_kernel,
            dim=d.naconmax,
            inputs=[d.nacon, c.worldid, c.geom, c.dist, self._slot, self._face],
            outputs=[self._gap, self._air],
        )

    def _command(self) -> None:
        wp.launch(
            kernels.reel_kernel,
            dim=(self.n, names.N_CABLES),
            inputs=[self._target, self._last, *self._reel_args[:4]],
            outputs=[self._reel_args[4]],
        )
        actuators = self._magnet_args[0]
        wp.launch(
            kernels.magnet_kernel,
            dim=(self.n, actuators.shape[0]),
            inputs=[self._on, self._air, *self._magnet_args[:4]],
            outputs=[self._magnet_args[4]],
        )

    def _period(self) -> None:
        """Command from the last sense, ``control_every`` physics steps, sense."""
        self._command()
        for _ in range(self.control_every):
            mjw.step(self._m, self._d)
        self._sense()

    def _run_period(self) -> None:
        self._pending = None
        with wp.ScopedDevice(self.device):
            if not (wp.get_device().is_cuda and self._capture):
                self._period()
            elif self._graph is None:  # the first period compiles, then one is captured
                self._period()
                with wp.ScopedCapture() as capture:
                    self._period()
                self._graph = capture.graph  # recorded, not run
            else:
                wp.capture_launch(self._graph)
        self.steps += self.control_every

    # -- the interface ------------------------------------------------------------------------

    def step(self, reel_targets: np.ndarray, magnets_on: np.ndarray) -> None:
        """One control period of every world: ``reel_targets`` (n, 4) rad paid out from rest,
        held to the reels' travel and 85 rpm on the device, and ``magnets_on`` (n, 2) head and
        tail claw switches."""
        self._commands(reel_targets, magnets_on)
        self._run_period()

    def reset(self, seeds: Sequence[int] | np.ndarray, mask: np.ndarray | None = None) -> None:
        """Start the worlds in ``mask`` (all by default) again from ``seeds`` (one per world, as
        a rollout's seed perturbs its start) and settle them as a rollout does (``SETTLE_S``
        with both claws on, the reels at rest); the other worlds are left as they were."""
        mask = np.ones(self.n, bool) if mask is None else np.asarray(mask, bool)
        seeds = np.broadcast_to(np.asarray(seeds, np.int64), (self.n,))
        if np.any(seeds < 0):
            raise ParamError(f"seeds: must be integers >= 0, got {seeds.min()}")
        kept = None if mask.all() else self._save()
        start = np.array([start_qpos(self.model, int(s)) for s in seeds[mask]])
        self._rows("qpos", mask, start)
        for name in ("qvel", "qacc_warmstart", "act", "ctrl", "time", "overflow"):
            self._rows(name, mask, 0)
        for array in (self._last, self._target):
            _assign_rows(array, mask, 0.0)
        self.seeds[mask], self.steps[mask] = seeds[mask], 0
        with wp.ScopedDevice(self.device):
            mjw.forward(self._m, self._d)
            self._sense()
        for _ in range(round(SETTLE_S / self.period)):
            self.step(np.zeros((self.n, 4)), np.ones((self.n, 2)))
        self.steps[~mask] -= round(SETTLE_S / self.period) * self.control_every
        if kept is not None:
            self._restore(kept, ~mask)
        self.check()

    def keep_starts(self) -> None:
        """Keep every world's state and observation as they are now (after a reset: the settled
        starts of its seeds), for ``restart``."""
        self._starts = (self._save(), self.seeds.copy(), self.steps.copy(), self.observe())

    def restart(self, mask: np.ndarray, pick: np.ndarray) -> None:
        """Put the worlds in ``mask`` back in kept starts (``pick``: which kept world's, one for
        each world in the mask) without stepping: a reset in no time, where ``reset`` steps the
        whole batch through a settle. They observe their kept start until they next step."""
        if self._starts is None:
            raise RuntimeError("restart: no starts kept (call keep_starts after a reset)")
        kept, seeds, steps, obs = self._starts
        mask, pick = np.asarray(mask, bool), np.asarray(pick, np.int64)
        arrays = self._arrays()
        for k, values in kept.items():
            _assign_rows(arrays[k], mask, values[pick])
        self.seeds[mask], self.steps[mask] = seeds[pick], steps[pick]
        rows = {f.name: getattr(obs, f.name)[pick] for f in fields(obs) if f.name != "time"}
        self._pending = (mask, rows)

    def _commands(self, reel_targets: np.ndarray, magnets_on: np.ndarray) -> None:
        """Every world's commands to the device, for the next command kernels."""
        self._target.assign(np.broadcast_to(np.asarray(reel_targets, float), (self.n, 4)))
        self._on.assign(np.broadcast_to(np.asarray(magnets_on, float), (self.n, 2)))

    def set_state(self, qpos: np.ndarray, qvel: np.ndarray | None = None) -> None:
        """Put every world in the state (n, nq) and (n, nv) (at rest if no ``qvel``) and sense
        there, as ``mj_forward`` and ``Plant.sense`` would: to start from a C MuJoCo state."""
        mask, self._pending = np.ones(self.n, bool), None
        self._rows("qpos", mask, np.asarray(qpos, float))
        self._rows("qvel", mask, 0.0 if qvel is None else np.asarray(qvel, float))
        with wp.ScopedDevice(self.device):
            mjw.forward(self._m, self._d)
            self._sense()

    def controls(self, reel_targets: np.ndarray, magnets_on: np.ndarray) -> np.ndarray:
        """The (n, nu) controls the device's plant sets for these commands from the last sense
        (the reel limits included), without stepping: what ``step`` applies."""
        self._commands(reel_targets, magnets_on)
        with wp.ScopedDevice(self.device):
            self._command()
        ctrl: np.ndarray = self._d.ctrl.numpy().astype(np.float64)
        return ctrl

    # The state of a world: what MJWarp carries from step to step, and the plant's.
    _STATE = ("qpos", "qvel", "qacc_warmstart", "act", "ctrl", "time", "overflow")

    def _arrays(self) -> dict[str, Any]:
        d = self._d
        own = {"_gap": self._gap, "_air": self._air, "_last": self._last}
        return {**{k: getattr(d, k) for k in self._STATE}, **own}

    def _save(self) -> dict[str, np.ndarray]:
        return {k: a.numpy().copy() for k, a in self._arrays().items() if a.size}

    def _restore(self, kept: dict[str, np.ndarray], mask: np.ndarray) -> None:
        arrays = self._arrays()
        for k, values in kept.items():
            _assign_rows(arrays[k], mask, values[mask])

    def _rows(self, name: str, mask: np.ndarray, values: Any) -> None:
        array = getattr(self._d, name)
        if array.size:
            _assign_rows(array, mask, values)

    def check(self) -> None:
        """Raise ``SimulationError`` naming the worlds whose state is no longer finite or whose
        contacts or constraint rows overflowed MJWarp's buffers (their steps are wrong)."""
        bad_state = ~np.isfinite(self._d.qpos.numpy()).all(axis=1)
        overflow = (self._d.overflow.numpy() & int(FATAL)) != 0
        for what, bad in (("diverged", bad_state), ("overflowed nconmax or njmax", overflow)):
            if bad.any():
                worlds = ", ".join(map(str, np.flatnonzero(bad)[:10]))
                raise SimulationError(
                    f"{self.scene.name} on MuJoCo Warp: world(s) {worlds} {what} "
                    f"(timestep {self.dt:g} s); try a smaller sim.timestep"
                    + (" or larger nconmax/njmax" if what.startswith("over") else "")
                )

    def qpos(self) -> np.ndarray:
        """(n, nq) every world's joint positions."""
        qpos: np.ndarray = self._d.qpos.numpy().astype(np.float64)
        return qpos

    def observe(self) -> BatchObservation:
        """What every world's robot senses now, on the host."""
        d, plant = self._d, self.plant
        xpos = d.xpos.numpy()
        actuator = d.actuator_length.numpy()[:, plant.reels]
        obs = BatchObservation(
            time=self.steps * self.dt,
            tail_axes=d.xmat.numpy()[:, plant.tail].astype(np.float64),
            gaps=self._gap.numpy()[:, :MAGNETS].reshape(self.n, 2, -1).astype(np.float64),
            plates=d.site_xpos.numpy()[:, plant.sites].astype(np.float64),
            claw_positions=plant.claw_means(xpos[:, plant.magnet_ids]).astype(np.float64),
            reel_angles=actuator.astype(np.float64),
            reel_targets=self._last.numpy().astype(np.float64),
            cable_lengths=d.ten_length.numpy()[:, self._tendons].astype(np.float64),
            cable_tension=-d.actuator_force.numpy()[:, plant.reels].astype(np.float64)
            / self._radius,
        )
        if self._pending is not None:  # restarted worlds see their kept start
            mask, rows = self._pending
            for name, values in rows.items():
                getattr(obs, name)[mask] = values
        return obs


def _magnet_slots(plant: Plant, claw: str, k: int) -> np.ndarray:
    """The magnet slot (claw index * 5 + magnet) of each of a claw's magnet actuators, in
    ``Plant.magnets`` order: each magnet's own, then its gap bands', magnet by magnet."""
    own = k * names.MAGNETS_PER_CLAW + np.arange(names.MAGNETS_PER_CLAW)
    bands = len(plant.magnets[claw]) - names.MAGNETS_PER_CLAW
    per_magnet = bands // names.MAGNETS_PER_CLAW
    band_slots = np.repeat(own, per_magnet)
    return np.concatenate([own, band_slots])


def _assign_rows(array: Any, mask: np.ndarray, values: Any) -> None:
    """Set the rows of a Warp array where ``mask`` holds (values broadcast to those rows)."""
    host = array.numpy()
    host[mask] = values
    array.assign(host)


__all__ = ["BatchObservation", "Worlds", "warp_device"]
