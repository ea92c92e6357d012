"""The spring backbone: stiffness from the rectangular-helix spring formulas, and its MjSpec chain.

The spring is a chain of ``segments`` rigid bodies between the tail and head plates, joined by
``segments + 1`` elastic elements of equal length. Each element is a pivot at its midpoint with
pitch, yaw and twist hinges and an axial slide, whose stiffness is the spring's over the
element's share of the coils. Four corner sites on every body carry the cables.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
from numpy.typing import NDArray

from springworm_sim import kinematics, names
from springworm_sim.params import Backbone, Cables, Params

SPRING_RGBA = (0.62, 0.64, 0.68, 1.0)
PLATE_RGBA = (0.78, 0.78, 0.80, 1.0)
CABLE_RGBA = (0.95, 0.95, 0.85, 1.0)
MIN_PIECE = 1e-4  # m, helix pieces shorter than this (a cut at a corner) are not drawn


@dataclass(frozen=True)
class SpringStiffness:
    """Whole-spring stiffness: axial (N/m) and rotational (N m/rad) about x0, y0 and z0."""

    axial: float
    pitch: float
    yaw: float
    twist: float


def spring_stiffness(bb: Backbone) -> SpringStiffness:
    """Stiffness of a close-coiled rectangular helix from the energy of its straight bars.

    Each coil is four bars: two of length 2b (section_y) at x = +-a and two of length 2a at
    y = +-b. An axial load P twists each bar by P times its distance from the axis and bends it
    by P times the distance along it; a moment about x0 bends the bars along y0 and twists those
    along x0; a moment about z0 bends every bar in the coil plane (Castigliano, per coil, times
    the active coils). Round wire: I = pi d^4 / 64, J = 2 I.
    """
    a, b, n = bb.section_x / 2.0, bb.section_y / 2.0, bb.active_coils
    inertia = math.pi * bb.wire_diameter**4 / 64.0
    ei, gj = bb.youngs_modulus * inertia, bb.shear_modulus * 2.0 * inertia
    axial_compliance = 4 * a * b * (a + b) / gj + 4 * (a**3 + b**3) / (3 * ei)
    return SpringStiffness(
        axial=1.0 / (n * axial_compliance),
        pitch=1.0 / (4 * n * (b / ei + a / gj)),
        yaw=1.0 / (4 * n * (a / ei + b / gj)),
        twist=ei / (4 * n * (a + b)),
    )


def corner_offsets(cables: Cables) -> NDArray[np.float64]:
    """Cable hole positions (x_i, y_i) in the section, cables 1..4, as in ``kinematics``."""
    return kinematics.cable_offsets(cables.hole_x, cables.hole_y)


def ring_inertia(mass: float, a: float, b: float, length: float) -> NDArray[np.float64]:
    """Principal inertia of wire mass spread over a rectangular loop (half sides a, b) and a
    length along z0, about its centre."""
    m_y = mass * b / (2 * (a + b))  # each of the two bars along y
    m_x = mass * a / (2 * (a + b))  # each of the two bars along x
    spread = mass * length**2 / 12.0
    ixx = 2 * (m_y * b**2 / 3 + m_x * b**2) + spread
    iyy = 2 * (m_x * a**2 / 3 + m_y * a**2) + spread
    izz = 2 * (m_y * (a**2 + b**2 / 3) + m_x * (b**2 + a**2 / 3))
    return np.array([ixx, iyy, izz])


def helix_pieces(
    bb: Backbone, n_elements: int
) -> list[tuple[int, NDArray[np.float64], NDArray[np.float64]]]:
    """Straight pieces of the rectangular helix at rest, as (node, start, end) in node frames.

    Nodes are 0 (tail plate) .. n_elements (head plate) at z = k h; node k owns the span
    z in [(k - 1/2) h, (k + 1/2) h], so each piece rides on the body it belongs to.
    """
    a, b = bb.section_x / 2.0, bb.section_y / 2.0
    length, coils = bb.rest_length, bb.active_coils + 2.0
    h = length / n_elements
    corners = np.array([[a, b], [-a, b], [-a, -b], [a, -b]])
    quarters = math.ceil(coils * 4)
    points = []
    for q in range(quarters + 1):
        frac = min(q, coils * 4) - (q - 1)  # 1 except on a last, partial quarter turn
        xy = (
            corners[q % 4]
            if frac >= 1
            else corners[(q - 1) % 4] + frac * (corners[q % 4] - corners[(q - 1) % 4])
        )
        points.append(np.array([xy[0], xy[1], length * min(q / 4.0, coils) / coils]))
    cuts = [(k + 0.5) * h for k in range(n_elements)]
    pieces = []
    for p0, p1 in itertools.pairwise(points):
        zs = [z for z in cuts if min(p0[2], p1[2]) < z < max(p0[2], p1[2])]
        ts = [0.0] + [(z - p0[2]) / (p1[2] - p0[2]) for z in zs] + [1.0]
        for t0, t1 in itertools.pairwise(ts):
            q0, q1 = p0 + t0 * (p1 - p0), p0 + t1 * (p1 - p0)
            if np.linalg.norm(q1 - q0) < MIN_PIECE:
                continue
            node = min(n_elements, max(0, round(((q0[2] + q1[2]) / 2) / h)))
            shift = np.array([0.0, 0.0, node * h])
            pieces.append((node, q0 - shift, q1 - shift))
    return pieces


def set_inertial(
    body: mujoco.MjsBody,
    mass: float,
    inertia: Sequence[float] | NDArray[np.float64],
    com: Sequence[float] | NDArray[np.float64] = (0.0, 0.0, 0.0),
) -> None:
    """Give a body its own mass, principal inertia and centre of mass; its geoms add none.

    The centre of mass is always set: ``MjSpec.to_xml`` (MuJoCo 4.0.1) drops the <inertial>
    of a body whose ``ipos`` was never assigned, and the written file would lose its mass.
    """
    body.mass, body.inertia, body.ipos = mass, list(inertia), list(com)
    body.explicitinertial = True


def joint_damping(stiffness: float, inertia: float, ratio: float) -> float:
    """Damping that gives a joint's local mode (stiffness on one body's inertia) this ratio."""
    return 2.0 * ratio * math.sqrt(stiffness * inertia)


def _add_corner_sites(body: mujoco.MjsBody, name: str, offsets: NDArray[np.float64]) -> None:
    for i, (x, y) in enumerate(offsets, start=1):
        body.add_site(
            name=names.corner_site(name, i),
            pos=[x, y, 0.0],
            size=[0.0015, 0, 0],
            rgba=[0.9, 0.3, 0.2, 1.0],
            group=names.GROUP_COLLISION,
        )


def _add_element_joints(
    body: mujoco.MjsBody,
    k: int,
    h: float,
    joint_k: SpringStiffness,
    inertia: NDArray[np.float64],
    mass: float,
    bb: Backbone,
) -> None:
    """Pitch, yaw and twist hinges at the element's midpoint, then the axial slide.

    The slide's ``springref`` is the element's share of the precompression: the model's rest
    pose is the assembled, precompressed spring and the free length is where the slide is at
    rest. Damping is ``damping_ratio`` of each joint's local mode (critical = 2 sqrt(k I)).
    """
    pivot = [0.0, 0.0, -h / 2.0]
    zeta = bb.damping_ratio
    hinge = mujoco.mjtJoint.mjJNT_HINGE
    for dof, axis, k_rot, i_rot in (
        ("pitch", [1, 0, 0], joint_k.pitch, inertia[0]),
        ("yaw", [0, 1, 0], joint_k.yaw, inertia[1]),
        ("twist", [0, 0, 1], joint_k.twist, inertia[2]),
    ):
        body.add_joint(
            name=names.backbone_joint(k, dof),
            type=hinge,
            axis=axis,
            pos=pivot,
            stiffness=k_rot,
            damping=joint_damping(k_rot, i_rot, zeta),
        )
    body.add_joint(
        name=names.backbone_joint(k, "axial"),
        type=mujoco.mjtJoint.mjJNT_SLIDE,
        axis=[0, 0, 1],
        stiffness=joint_k.axial,
        springref=bb.precompression / (bb.segments + 1),
        damping=joint_damping(joint_k.axial, mass, zeta),
    )


def build_backbone(
    tail: mujoco.MjsBody,
    params: Params,
    head_mass: float,
    head_inertia: NDArray[np.float64],
    head_com: NDArray[np.float64],
) -> mujoco.MjsBody:
    """Add the spring chain and the head plate below the tail plate body; return the head body.

    The tail body's frame is O0 (the tail plate's inner face); the head body's frame is O1.
    ``head_mass``, ``head_inertia`` and ``head_com`` describe everything rigid on the head plate.
    """
    bb = params.backbone
    n_el = bb.segments + 1
    h = bb.rest_length / n_el
    a, b = bb.section_x / 2.0, bb.section_y / 2.0
    whole = spring_stiffness(bb)
    # Elements in series: each has n_el times the whole spring's stiffness.
    joint_k = SpringStiffness(
        *(n_el * v for v in (whole.axial, whole.pitch, whole.yaw, whole.twist))
    )
    m_node = bb.mass / n_el
    offsets = corner_offsets(params.cables)
    pieces = helix_pieces(bb, n_el)

    def dress(body: mujoco.MjsBody, node: int) -> None:
        for owner, p0, p1 in pieces:
            if owner == node:
                body.add_geom(
                    type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                    fromto=[*p0, *p1],
                    size=[bb.wire_diameter / 2, 0, 0],
                    rgba=SPRING_RGBA,
                    contype=0,
                    conaffinity=0,
                    group=names.GROUP_SPRING,
                    mass=0,
                )

    _add_corner_sites(tail, names.TAIL, offsets)
    tail.add_site(
        name=names.TAIL_ORIGIN, pos=[0, 0, 0], size=[0.002, 0, 0], group=names.GROUP_COLLISION
    )
    dress(tail, 0)
    parent = tail
    for k in range(1, n_el + 1):
        is_head = k == n_el
        name = names.HEAD if is_head else names.segment(k)
        body = parent.add_body(name=name, pos=[0, 0, h])
        if is_head:
            set_inertial(body, head_mass + m_node / 2, head_inertia, head_com)
        else:
            set_inertial(body, m_node, ring_inertia(m_node, a, b, h))
            # A thin box on the wire outline: the belly and flanks touch the terrain.
            body.add_geom(
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[a + bb.wire_diameter / 2, b + bb.wire_diameter / 2, bb.wire_diameter / 2],
                contype=names.BODY_BIT,
                conaffinity=0,
                group=names.GROUP_COLLISION,
                rgba=[0.5, 0.5, 0.9, 0.3],
            )
        ring = ring_inertia(m_node, a, b, h)
        _add_element_joints(body, k, h, joint_k, ring, m_node, bb)
        _add_corner_sites(body, name, offsets)
        dress(body, k)
        parent = body
    head = parent
    head.add_site(
        name=names.HEAD_ORIGIN, pos=[0, 0, 0], size=[0.002, 0, 0], group=names.GROUP_COLLISION
    )
    return head


def add_plate(body: mujoco.MjsBody, bb: Backbone, outward: float) -> None:
    """End plate box on the side of its inner face given by ``outward`` (+1 head, -1 tail)."""
    t = bb.plate_thickness
    body.add_geom(
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=[0, 0, outward * t / 2],
        size=[bb.plate_x / 2, bb.plate_y / 2, t / 2],
        rgba=PLATE_RGBA,
        contype=names.BODY_BIT,
        conaffinity=0,
        group=names.GROUP_BODY,
        mass=0,
    )


# The taut cable's row: stiffer than the reel servo (200 kN/m against 20 kN/m at a 1 ms step;
# at longer steps MuJoCo stretches the 2 ms time constant to two steps, about 89 kN/m at 1.5
# ms; at least 8x, as tests/test_model.py checks), so the servo sets the cable's compliance.
CABLE_LIMIT_SOLREF = (0.002, 1.0)
CABLE_LIMIT_SOLIMP = (0.99, 0.999, 1e-4, 0.5, 2.0)
REEL_END_MASS = 1e-9  # kg: the cable's end on the reel carries no mass of its own (armature)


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
    bb, cb = params.backbone, params.cables
    n_el = bb.segments + 1
    bodies = [names.TAIL] + [names.segment(k) for k in range(1, n_el)] + [names.HEAD]
    r = cb.reel_radius
    head = spec.body(names.HEAD)
    for i, (x, y) in enumerate(corner_offsets(cb), start=1):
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
        act = spec.add_actuator(
            name=names.reel(i), target=names.reel_joint(i), trntype=mujoco.mjtTrn.mjTRN_JOINT
        )
        act.set_to_position(kp=cb.stiffness * r**2, dampratio=1.0)
        act.gear[0] = -1.0 / r
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = [-cb.force_limit * r, cb.force_limit * r]
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.ctrlrange = [-bb.rest_length / r, (cb.reel_travel - 0.002) / r]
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
