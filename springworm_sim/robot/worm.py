"""The whole SpringWorm as an MjSpec: plates, spring chain, cables and reels, claws, camera.

``build_worm`` gives the free robot (tail plate as the floating root) that scenes attach; with
``bench=True`` it gives the article's bench specimen instead: no claws, the tail plate clamped
and, with ``head_load``, the 283 g of claw and motors lumped at the head plate, as in the
article's FEM (without it, the bare plate).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from springworm_sim import names
from springworm_sim.params import ParamError, Params
from springworm_sim.robot import backbone, cables, claws
from springworm_sim.robot.inertial import set_inertial

MOTOR_RGBA = (0.15, 0.15, 0.17, 1.0)
PAYLOAD_RGBA = (0.35, 0.35, 0.38, 1.0)
CAMERA_TILT = math.radians(20.0)  # inspection camera looks 20 degrees below the body axis
CAMERA_FOVY_DEG = 70.0  # the inspection camera's vertical field of view
LAMP_CUTOFF_DEG = 50.0  # the head lamp's cone half-angle, wider than the camera's view

_INTEGRATORS = {
    "discrete": mujoco.mjtIntegrator.mjINT_DISCRETE,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "Euler": mujoco.mjtIntegrator.mjINT_EULER,
    "RK4": mujoco.mjtIntegrator.mjINT_RK4,
}
_CONES = {"elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC, "pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL}
_SOLVERS = {
    "Newton": mujoco.mjtSolver.mjSOL_NEWTON,
    "CG": mujoco.mjtSolver.mjSOL_CG,
    "PGS": mujoco.mjtSolver.mjSOL_PGS,
}


def apply_options(spec: mujoco.MjSpec, params: Params) -> None:
    """Set the time step, integrator and solver options from the parameters."""
    opt, ct = spec.option, params.contact
    opt.timestep = params.sim.timestep
    opt.integrator = _INTEGRATORS[params.sim.integrator]
    opt.cone = _CONES[ct.cone]
    opt.impratio = ct.impratio
    opt.solver = _SOLVERS[ct.solver]
    opt.iterations = ct.iterations
    opt.noslip_iterations = ct.noslip_iterations


def set_contact(geom: mujoco.MjsGeom, params: Params) -> None:
    """The one set of contact properties used by every colliding geom, robot and terrain."""
    ct = params.contact
    geom.friction = [ct.friction, 0.005, 0.0001]
    geom.solref = [ct.timeconst, 1.0]
    geom.solimp = [0.95, 0.99, ct.solimp_width, 0.5, 2.0]


def box_inertia(mass: float, size: tuple[float, float, float]) -> list[float]:
    """Principal inertia of a solid box with full side lengths ``size``."""
    x, y, z = size
    return [mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12]


# Body frame -> world: the backbone's z0 forward (+x), y0 up (+z), x0 to the left (+y).
LYING_QUAT = (0.5, 0.5, 0.5, 0.5)


MAX_PAYLOAD = 20.0  # kg: 30 times the robot's mass; far beyond what it can carry anywhere


def check_payload(payload: float) -> None:
    """Refuse a payload that is not a mass the model can be built with."""
    if not 0.0 <= payload <= MAX_PAYLOAD:
        raise ParamError(f"payload: must be a mass in [0, {MAX_PAYLOAD:g}] kg, got {payload!r}")


# What the head plate carries, for ``backbone.build_backbone``: mass, inertia, centre of mass.
HeadInertial = tuple[float, list[float], NDArray[np.float64]]


def build_worm(
    params: Params,
    payload: float = 0.0,
    bench: bool = False,
    head_load: bool = True,
    into: Placement | None = None,
) -> mujoco.MjSpec:
    """MjSpec of the robot alone, its tail plate frame at the world origin, lying forward; or,
    with ``into``, the robot built into a scene's world at the placement's pose (the robot's
    names as they are, no prefix)."""
    check_payload(payload)
    bb = params.backbone
    if into is None:
        spec = mujoco.MjSpec()
        spec.modelname = "springworm_bench" if bench else "springworm"
        spec.compiler.degree = False
        apply_options(spec, params)
        into = Placement(spec)
    spec = into.spec
    tail = spec.worldbody.add_body(name=names.TAIL, pos=list(into.pos), quat=list(into.quat))
    head_mass, head_inertia, head_com = (
        _clamp_tail(tail, params, head_load) if bench else _free_tail(tail, params)
    )
    backbone.add_plate(tail, bb, -1.0)
    head = backbone.build_backbone(tail, params, head_mass, np.array(head_inertia), head_com)
    backbone.add_plate(head, bb, +1.0)
    cables.add_cables(spec, params)
    _add_frame_sensors(spec)
    _add_motors(head, params)
    if not bench:
        _add_free_kit(spec, head, tail, params, payload)
    for geom in tail.find_all(mujoco.mjtObj.mjOBJ_GEOM):
        if geom.contype or geom.conaffinity:
            set_contact(geom, params)
    return spec


@dataclass(frozen=True)
class Placement:
    """Where ``build_worm`` puts the robot: a world and the tail frame O0's pose in it."""

    spec: mujoco.MjSpec
    pos: tuple[float, ...] = (0.0, 0.0, 0.0)
    quat: tuple[float, ...] = LYING_QUAT


def _clamp_tail(tail: mujoco.MjsBody, params: Params, head_load: bool) -> HeadInertial:
    """The article's FEM: 283 g lumped on the head plate (the bare plate without
    ``head_load``); the tail plate is clamped (no joint to the world)."""
    bb = params.backbone
    t = bb.plate_thickness
    head_mass = params.masses.head if head_load else bb.plate_mass
    head_com = np.array([0.0, 0.0, t / 2])
    head_inertia = box_inertia(head_mass, (bb.plate_x, bb.plate_y, t))
    set_inertial(tail, 0.01, box_inertia(0.01, (bb.plate_x, bb.plate_y, t)))
    return head_mass, head_inertia, head_com


def _free_tail(tail: mujoco.MjsBody, params: Params) -> HeadInertial:
    """The free robot, its tail plate the floating root: each plate carries its kit less the
    claw parts that move against it, and the tail half an element of wire."""
    bb = params.backbone
    t = bb.plate_thickness
    n_el = bb.segments + 1
    spring_end = bb.mass / n_el / 2  # each plate carries half an element of wire
    tail.add_freejoint(name=names.ROOT_JOINT)
    head_mass = params.masses.head - claws.moving_mass(params)
    head_com = np.array([0.0, 0.0, t + 0.01])
    head_inertia = box_inertia(head_mass, (bb.plate_x, bb.plate_y, 0.03))
    tail_mass = params.tail_mass - claws.moving_mass(params) + spring_end
    set_inertial(
        tail,
        tail_mass,
        box_inertia(tail_mass, (bb.plate_x, bb.plate_y, 0.03)),
        (0.0, 0.0, -(t + 0.01)),
    )
    return head_mass, head_inertia, head_com


def _add_free_kit(
    spec: mujoco.MjSpec, head: mujoco.MjsBody, tail: mujoco.MjsBody, params: Params, payload: float
) -> None:
    """What the free robot has and the bench specimen has not: the claws, the camera and lamp,
    the tail box and a payload."""
    for claw, body, outward in ((names.HEAD, head, 1.0), (names.TAIL, tail, -1.0)):
        claws.build_claw(spec, body, claw, outward, params)
    _add_camera_and_lamp(head, params)
    _add_tail_box(tail, params)
    if payload > 0:
        segment = spec.body(names.segment((params.backbone.segments + 1) // 2))
        _add_payload(segment, params, payload)


def _add_frame_sensors(spec: mujoco.MjSpec) -> None:
    """Head pose in the tail frame (what the backbone does) and an IMU on each plate."""
    site = mujoco.mjtObj.mjOBJ_SITE
    spec.add_sensor(
        name=names.HEAD_POS_SENSOR,
        type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
        objtype=site,
        objname=names.HEAD_ORIGIN,
        reftype=site,
        refname=names.TAIL_ORIGIN,
    )
    spec.add_sensor(
        name=names.HEAD_QUAT_SENSOR,
        type=mujoco.mjtSensor.mjSENS_FRAMEQUAT,
        objtype=site,
        objname=names.HEAD_ORIGIN,
        reftype=site,
        refname=names.TAIL_ORIGIN,
    )
    for plate in (names.TAIL_ORIGIN, names.HEAD_ORIGIN):
        body = plate.split("_")[0]
        spec.add_sensor(
            name=f"{body}_accel",
            type=mujoco.mjtSensor.mjSENS_ACCELEROMETER,
            objtype=site,
            objname=plate,
        )
        spec.add_sensor(
            name=f"{body}_gyro", type=mujoco.mjtSensor.mjSENS_GYRO, objtype=site, objname=plate
        )


def _add_motors(head: mujoco.MjsBody, params: Params) -> None:
    """Four micromotors with their reels on the head plate's outer face (visual)."""
    bb = params.backbone
    t = bb.plate_thickness
    for sx, sy in ((-1, 1), (-1, -1), (1, -1), (1, 1)):
        x, y = sx * bb.section_x * 0.3, sy * bb.section_y * 0.3
        head.add_geom(
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,
            pos=[x, y, t + 0.0125],
            size=[0.0055, 0.0125, 0],
            rgba=MOTOR_RGBA,
            contype=0,
            conaffinity=0,
            group=names.GROUP_BODY,
            mass=0,
        )
        head.add_geom(
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,
            pos=[x, y, t + 0.028],
            size=[params.cables.reel_radius + 0.002, 0.003, 0],
            rgba=backbone.PLATE_RGBA,
            contype=0,
            conaffinity=0,
            group=names.GROUP_BODY,
            mass=0,
        )


def _add_camera_and_lamp(head: mujoco.MjsBody, params: Params) -> None:
    """Inspection camera and head lamp on top of the head plate, looking ahead and down."""
    bb = params.backbone
    pos = [0.0, bb.plate_y / 2 + 0.002, bb.plate_thickness + 0.012]
    c, s = math.cos(CAMERA_TILT), math.sin(CAMERA_TILT)
    head.add_geom(
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=pos,
        size=[0.008, 0.006, 0.008],
        rgba=MOTOR_RGBA,
        contype=0,
        conaffinity=0,
        group=names.GROUP_BODY,
        mass=0,
    )
    head.add_camera(
        name=names.HEAD_CAMERA,
        pos=[pos[0], pos[1], pos[2] + 0.009],
        xyaxes=[-1, 0, 0, 0, c, s],
        fovy=CAMERA_FOVY_DEG,
    )
    head.add_light(
        name=names.HEAD_LAMP,
        pos=[pos[0], pos[1] + 0.004, pos[2] + 0.009],
        dir=[0.0, -s, c],
        cutoff=LAMP_CUTOFF_DEG,
        exponent=4.0,
        castshadow=False,
        diffuse=[0.9, 0.9, 0.85],
        attenuation=[1.0, 0.0, 0.0],
    )


def _add_tail_box(tail: mujoco.MjsBody, params: Params) -> None:
    """Cable holder and relay board behind the tail plate (visual; its mass is the tail's)."""
    bb = params.backbone
    tail.add_geom(
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=[0.0, 0.004, -(bb.plate_thickness + 0.01)],
        size=[bb.section_x * 0.35, bb.section_y * 0.3, 0.01],
        rgba=MOTOR_RGBA,
        contype=0,
        conaffinity=0,
        group=names.GROUP_BODY,
        mass=0,
    )


def _add_payload(segment: mujoco.MjsBody, params: Params, mass: float) -> None:
    """A steel block strapped on top of the middle of the spring, as the article's test
    weights ride on the robot's body: both claws share it."""
    bb = params.backbone
    side = (mass / 7850.0) ** (1 / 3)
    body = segment.add_body(
        name=names.PAYLOAD, pos=[0.0, bb.section_y / 2 + bb.wire_diameter + side / 2, 0.0]
    )
    set_inertial(body, mass, box_inertia(mass, (side, side, side)))
    body.add_geom(
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[side / 2] * 3,
        rgba=PAYLOAD_RGBA,
        contype=names.BODY_BIT,
        conaffinity=0,
        group=names.GROUP_BODY,
        mass=0,
    )
