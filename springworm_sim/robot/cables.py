"""The cable drive: four tendons through the backbone's corner sites, each wound on a reel
driven by a position servo, and readers of each cable's run and tension in a compiled model.

A cable pulls when taut and goes slack, never pushes: its fixed length is a one-sided limit.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import mujoco
import numpy as np
from numpy.typing import NDArray

from springworm_sim import kinematics, names
from springworm_sim.params import Cables, Params
from springworm_sim.robot.inertial import set_inertial

CABLE_RGBA = (0.95, 0.95, 0.85, 1.0)
# The taut cable's row: stiffer than the reel servo (200 kN/m against 20 kN/m at a 1 ms step;
# at longer steps MuJoCo stretches the 2 ms time constant to two steps, about 89 kN/m at 1.5
# ms; at least 8x, as tests/robot/test_cables.py checks), so the servo sets the cable's compliance.
CABLE_LIMIT_SOLREF = (0.002, 1.0)
CABLE_LIMIT_SOLIMP = (0.99, 0.999, 1e-4, 0.5, 2.0)
REEL_END_MASS = 1e-9  # kg: the cable's end on the reel carries no mass of its own (armature)


def corner_offsets(cables: Cables) -> NDArray[np.float64]:
    """Cable hole positions (x_i, y_i) in the section, cables 1..4, as in ``kinematics``."""
    return kinematics.cable_offsets(cables.hole_x, cables.hole_y)


def add_cables(spec: mujoco.MjSpec, params: Params) -> None:
    """Four spatial tendons through every corner site, each ending on a reel driven by a
    position servo; a cable pulls when taut and goes slack, never pushes.

    Each reel is a slide on the head plate along its normal, carrying the cable's end
    ``reel_travel`` above the hole at rest: winding in moves it out by s = reel angle x r.
    The tendon runs tail to head and up to the reel; its length limit (the cable's fixed
    length) is a one-sided constraint, so the taut cable pulls. The servo acts on the reel's
    own joint: its stiffness sits on one degree of freedom, not across the chain, which keeps
    the discrete integrator's solve as cheap as the chain alone (a servo on tendon length
    couples every joint the cable crosses and cost 2x the step time). Control: the reel angle
    paid out from rest (rad), so a taut cable's backbone run is rest_length + ctrl r.
    """
    n_el = params.backbone.segments + 1
    bodies = [names.TAIL] + [names.segment(k) for k in range(1, n_el)] + [names.HEAD]
    head = spec.body(names.HEAD)
    for i, (x, y) in enumerate(corner_offsets(params.cables), start=1):
        _add_reel(head, i, x, y, params.cables)
        _add_tendon(spec, i, bodies, params)
        _add_reel_servo(spec, i, params)
        _add_cable_sensors(spec, i)


def _add_reel(head: mujoco.MjsBody, i: int, x: float, y: float, cb: Cables) -> None:
    """Cable i's end on its reel: a massless slide ``reel_travel`` above its hole at (x, y)."""
    drum = head.add_body(name=names.reel_body(i), pos=[x, y, cb.reel_travel])
    set_inertial(drum, REEL_END_MASS, [1e-12] * 3)
    drum.add_joint(
        name=names.reel_joint(i),
        type=mujoco.mjtJoint.mjJNT_SLIDE,
        axis=[0, 0, 1],
        armature=cb.reel_armature,
        damping=cb.reel_damping,
    )
    drum.add_site(name=names.reel_site(i), size=[0.001, 0, 0], group=names.GROUP_COLLISION)


def _add_tendon(spec: mujoco.MjSpec, i: int, bodies: Sequence[str], params: Params) -> None:
    """Cable i from the tail through every body's corner site to its reel, its fixed length
    a one-sided limit."""
    bb, cb = params.backbone, params.cables
    # Drawn in the hidden collision group: the leg out to the reel slide is a model
    # artefact (it pokes out of the head as the reel winds), not where the cable goes.
    tendon = spec.add_tendon(
        name=names.cable(i),
        width=max(cb.diameter, 0.0006),
        rgba=CABLE_RGBA,
        group=names.GROUP_COLLISION,
        limited=mujoco.mjtLimited.mjLIMITED_TRUE,
        range=[0.0, bb.rest_length + cb.reel_travel],
        solref_limit=list(CABLE_LIMIT_SOLREF),
        solimp_limit=list(CABLE_LIMIT_SOLIMP),
    )
    for body in bodies:
        tendon.wrap_site(names.corner_site(body, i))
    tendon.wrap_site(names.reel_site(i))


def _add_reel_servo(spec: mujoco.MjSpec, i: int, params: Params) -> None:
    """Reel i's position servo on its slide: control is the reel angle paid out (rad)."""
    bb, cb = params.backbone, params.cables
    r = cb.reel_radius
    act = spec.add_actuator(
        name=names.reel(i), target=names.reel_joint(i), trntype=mujoco.mjtTrn.mjTRN_JOINT
    )
    act.set_to_position(kp=cb.stiffness * r**2, dampratio=1.0)
    act.gear[0] = -1.0 / r
    act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
    act.forcerange = [-cb.force_limit * r, cb.force_limit * r]
    act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
    act.ctrlrange = [-bb.rest_length / r, (cb.reel_travel - 0.002) / r]


def _add_cable_sensors(spec: mujoco.MjSpec, i: int) -> None:
    """Cable i's tendon length and its reel servo's force."""
    spec.add_sensor(
        name=names.cable_length_sensor(i),
        type=mujoco.mjtSensor.mjSENS_TENDONPOS,
        objtype=mujoco.mjtObj.mjOBJ_TENDON,
        objname=names.cable(i),
    )
    spec.add_sensor(
        name=names.reel_torque_sensor(i),
        type=mujoco.mjtSensor.mjSENS_ACTUATORFRC,
        objtype=mujoco.mjtObj.mjOBJ_ACTUATOR,
        objname=names.reel(i),
    )


def reel_joints(model: mujoco.MjModel) -> list[Any]:
    """The reel slides of cables 1..4 in a compiled model (MuJoCo's joint views, untyped)."""
    return [model.joint(names.reel_joint(i)) for i in range(1, names.N_CABLES + 1)]


def cable_runs(model: mujoco.MjModel) -> Callable[[mujoco.MjData], NDArray[np.float64]]:
    """A reader of each cable's run along the backbone (m), cables 1..4: its tendon less the
    leg up to the reel, which is the reel's travel plus what it has wound in (its encoder).
    The indices are looked up once, so the reader can run every sample of a loop."""
    reels = reel_joints(model)
    tendons = np.array([model.tendon(names.cable(i)).id for i in range(1, names.N_CABLES + 1)])
    wound = np.array([reel.qposadr[0] for reel in reels])
    travel = np.array([model.body_pos[reel.bodyid[0], 2] for reel in reels])
    return lambda data: data.ten_length[tendons] - travel - data.qpos[wound]


def cable_tensions(model: mujoco.MjModel) -> Callable[[mujoco.MjData], NDArray[np.float64]]:
    """A reader of each cable's tension (N), cables 1..4, as a gauge on the line reads it: the
    force in its taut-length row, 0 when slack. Not the reel servo's force, which the motor's
    damping (``cables.reel_damping``) shares while the reel turns."""
    cable = np.full(model.ntendon, -1)
    cable[[model.tendon(names.cable(i)).id for i in range(1, names.N_CABLES + 1)]] = np.arange(
        names.N_CABLES
    )

    def read(data: mujoco.MjData) -> NDArray[np.float64]:
        rows = np.flatnonzero(data.efc_type == mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON)
        out = np.zeros(names.N_CABLES)
        out[cable[data.efc_id[rows]]] = data.efc_force[rows]
        return out

    return read
