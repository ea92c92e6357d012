"""The article's bench rig in simulation: the clamped spring, its cables pulled, every sample kept.

As in the article's Figures 4-7: the tail plate is clamped, the driving cables are pulled by a
prescribed displacement (slowly, quasi-static), and the passive cables are kept taut with a small
force. For each sample the four cable length changes, the driving forces, the bending angle and
the head-plate position are recorded; the theory is what the constant-curvature inverse and
forward kinematics predict from the four measured cable length changes.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray
from tqdm import tqdm

from springworm_sim import kinematics, names
from springworm_sim.params import Params, SimulationError
from springworm_sim.robot import build_worm
from springworm_sim.robot.cables import cable_runs, cable_tensions, reel_joints
from springworm_sim.sim.stability import check_stable

SPEED = 0.005  # m/s of cable: slow enough that the spring is quasi-static
SETTLE_S = 2.0  # s, cables held at the passive tension before the drive starts
SAMPLE_S = 0.01  # s between recorded samples

Array = NDArray[np.float64]
IndexArray = NDArray[np.int_]


@dataclass(frozen=True)
class BenchTest:
    """One bench experiment: which cables drive, how far, with or without gravity and load."""

    name: str
    driving: tuple[int, ...]
    gravity: bool
    head_load: bool  # the 283 g of claw and motors on the head plate, or the bare plate
    max_displacement: float
    plane: str | None  # "yaw" or "pitch": the plane the signed bending angle is measured in


TESTS = (
    BenchTest("yaw", (1, 2), False, False, 0.030, "yaw"),
    BenchTest("pitch", (1, 4), True, True, 0.040, "pitch"),
    BenchTest("pitch_unloaded", (1, 4), True, False, 0.030, "pitch"),
    BenchTest("axial_24", (2, 4), False, False, 0.030, None),
    BenchTest("axial_all", (1, 2, 3, 4), False, False, 0.030, None),
)
PITCH = next(t for t in TESTS if t.name == "pitch")


@dataclass(frozen=True)
class BenchRecord:
    """Samples of one bench test; lengths in m, forces in N, angles in rad, in frame O0."""

    test: BenchTest
    time: Array  # (n,)
    displacement: Array  # (n,) measured pull of the driving cables
    cable_deltas: Array  # (n, 4) cable length change from the straight free spring
    tension: Array  # (n, 4)
    head_pos: Array  # (n, 3)
    angle: Array  # (n,) signed bending angle in the test's plane (simulation)
    theory_angle: Array  # (n,)
    theory_pos: Array  # (n, 3)

    @property
    def driving_force(self) -> Array:
        """Sum of the driving cables' tensions (N)."""
        force: Array = self.tension[:, [i - 1 for i in self.test.driving]].sum(axis=1)
        return force


# One recorded sample: time (s), cable runs (m), tensions (N), head position (m), head quaternion.
_Sample = tuple[float, Array, Array, Array, Array]


def signed_angle(z_axis: Array, plane: str | None) -> Array:
    """Signed bending angle from the head's z-axis in O0: yaw towards -x0, pitch towards +y0."""
    if plane == "yaw":
        return np.arctan2(-z_axis[..., 0], z_axis[..., 2])
    if plane == "pitch":
        return np.arctan2(z_axis[..., 1], z_axis[..., 2])
    return np.arccos(np.clip(z_axis[..., 2], -1.0, 1.0))


def bench_model(params: Params, test: BenchTest) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Compiled bench specimen at its free length (springs relaxed), gravity on or off."""
    model = build_worm(params, bench=True, head_load=test.head_load).compile()
    if not test.gravity:
        model.opt.gravity[:] = 0.0
    data = mujoco.MjData(model)
    data.qpos[:] = model.qpos_spring  # slides at springref: the unloaded free length
    mujoco.mj_forward(model, data)
    return model, data


def run_bench_test(params: Params, test: BenchTest) -> BenchRecord:
    """Settle under the passive tension, then pull the driving cables at ``SPEED``."""
    model, data = bench_model(params, test)
    drive = np.array([i - 1 for i in test.driving], dtype=int)
    _settle_on_weights(model, data, params, drive)
    start, samples = _pull(model, data, params, test, drive)
    return _record(params, test, drive, start, samples)


def _settle_on_weights(
    model: mujoco.MjModel, data: mujoco.MjData, params: Params, drive: IndexArray
) -> None:
    """Settle the spring for ``SETTLE_S`` with a weight on every cable, then give the driving
    cables back their servos and motor damping.

    The rig hangs a weight on every cable while the spring settles, and on the passive ones
    while the others are driven: a constant reel torque, open loop (a servo chasing the
    measured length would be a feedback loop as fast as the reel, unstable at 2 ms), on a
    cable end free of its motor (no motor damping); the servo's damping stays.
    """
    cb = params.cables
    n_settle = round(SETTLE_S / model.opt.timestep)
    servo = model.actuator_gainprm[:4].copy(), model.actuator_biasprm[:4].copy()
    reels = np.array([reel.dofadr[0] for reel in reel_joints(model)])
    motor = model.dof_damping[reels].copy()
    model.actuator_gainprm[:4, 0], model.actuator_biasprm[:4, :2] = 1.0, 0.0
    model.dof_damping[reels] = 0.0
    data.ctrl[:4] = -cb.passive_tension * cb.reel_radius
    for _ in range(n_settle):
        mujoco.mj_step(model, data)
    model.actuator_gainprm[drive], model.actuator_biasprm[drive] = (
        servo[0][drive],
        servo[1][drive],
    )
    model.dof_damping[reels[drive]] = motor[drive]


def _pull(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    params: Params,
    test: BenchTest,
    drive: IndexArray,
) -> tuple[Array, list[_Sample]]:
    """Pull the driving cables in at ``SPEED`` up to the test's displacement, sampling every
    ``SAMPLE_S``; return their runs at the start and the samples."""
    bb, r = params.backbone, params.cables.reel_radius
    dt = model.opt.timestep
    n_drive = round(test.max_displacement / SPEED / dt)
    every = max(1, round(SAMPLE_S / dt))
    runs, tensions = cable_runs(model), cable_tensions(model)
    start = runs(data)[drive]
    samples: list[_Sample] = []
    for step in range(n_drive + 1):
        s = SPEED * step * dt
        data.ctrl[drive] = (start - s - bb.rest_length) / r
        mujoco.mj_step(model, data)
        if step % every == 0:
            samples.append(
                (
                    data.time,
                    runs(data),
                    tensions(data),
                    data.sensor(names.HEAD_POS_SENSOR).data.copy(),
                    data.sensor(names.HEAD_QUAT_SENSOR).data.copy(),
                )
            )
            check_stable(model, data, f"bench test {test.name}, {bb.segments} segments")
    return start, samples


def _record(
    params: Params, test: BenchTest, drive: IndexArray, start: Array, samples: list[_Sample]
) -> BenchRecord:
    """The samples as a record, with the theory: the constant-curvature arc of the four
    measured cable length changes, and its head pose."""
    bb, cb = params.backbone, params.cables
    time = np.array([row[0] for row in samples])
    lengths = np.array([row[1] for row in samples])
    quats = np.array([row[4] for row in samples])
    z_axes = np.array([_quat_z_axis(q) for q in quats])
    deltas = lengths - bb.free_length  # cables run face to face: straight free length = l0
    try:
        l, theta, phi = kinematics.cable_deltas_to_arc(
            deltas, a=cb.hole_x, b=cb.hole_y, l0=bb.free_length, tol=0.01
        )
    except ValueError as exc:  # the simulated cables no longer describe an arc
        raise SimulationError(f"bench test {test.name}: {exc}") from exc
    pose = kinematics.arc_to_head_pose(l, theta, phi)
    theory_angle = signed_angle(pose[:, :3, 2], test.plane)
    return BenchRecord(
        test=test,
        time=time,
        displacement=np.mean(start - lengths[:, drive], 1),
        cable_deltas=deltas,
        tension=np.array([row[2] for row in samples]),
        head_pos=np.array([row[3] for row in samples]),
        angle=signed_angle(z_axes, test.plane),
        theory_angle=theory_angle,
        theory_pos=pose[:, :3, 3],
    )


def _quat_z_axis(quat: Array) -> Array:
    """The z-axis of the rotation that the unit quaternion ``quat`` describes."""
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, quat)
    return mat.reshape(3, 3)[:, 2]


def run_all(params: Params, progress: bool = True) -> dict[str, BenchRecord]:
    """Every bench test, by name."""
    tests = tqdm(TESTS, desc="bench tests", unit="test", disable=not progress, leave=False)
    return {test.name: run_bench_test(params, test) for test in tests}
