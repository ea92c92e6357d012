"""The spring backbone: stiffness from the rectangular-helix spring formulas, and its MjSpec chain.

The spring is a chain of ``segments`` rigid bodies between the tail and head plates, joined by
``segments + 1`` elastic elements of equal length. Each element is a pivot at its midpoint with
pitch, yaw and twist hinges and an axial slide, whose stiffness is the spring's over the
element's share of the coils. Four corner sites on every body carry the cables; the cable drive
is ``robot.cables``, whose readers ``cable_runs`` and ``cable_tensions`` import from here too.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from springworm_sim import names
from springworm_sim.params import Backbone, Params
from springworm_sim.robot.cables import corner_offsets
from springworm_sim.robot.inertial import joint_damping, set_inertial

SPRING_RGBA = (0.62, 0.64, 0.68, 1.0)
PLATE_RGBA = (0.78, 0.78, 0.80, 1.0)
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


def element_stiffness(bb: Backbone) -> SpringStiffness:
    """Stiffness of each of the chain's ``segments + 1`` elastic elements: in series, each is
    ``segments + 1`` times as stiff as the whole spring."""
    n_el = bb.segments + 1
    whole = spring_stiffness(bb)
    return SpringStiffness(*(n_el * v for v in (whole.axial, whole.pitch, whole.yaw, whole.twist)))


@dataclass(frozen=True)
class _Chain:
    """What the chain's nodes share: the element's length, stiffness and wire mass, a segment's
    inertia, the cable holes, and the helix pieces, each on the node it rides on."""

    bb: Backbone
    h: float
    joint_k: SpringStiffness
    m_node: float
    ring: NDArray[np.float64]
    offsets: NDArray[np.float64]
    pieces: list[tuple[int, NDArray[np.float64], NDArray[np.float64]]]


def _chain(params: Params) -> _Chain:
    """The chain's layout from the backbone and cable parameters."""
    bb = params.backbone
    n_el = bb.segments + 1
    h = bb.rest_length / n_el
    m_node = bb.mass / n_el
    ring = ring_inertia(m_node, bb.section_x / 2.0, bb.section_y / 2.0, h)
    offsets = corner_offsets(params.cables)
    return _Chain(bb, h, element_stiffness(bb), m_node, ring, offsets, helix_pieces(bb, n_el))


def _add_corner_sites(body: mujoco.MjsBody, name: str, offsets: NDArray[np.float64]) -> None:
    """The sites of the four cable holes in a body, cables 1..4, which the tendons run through."""
    for i, (x, y) in enumerate(offsets, start=1):
        body.add_site(
            name=names.corner_site(name, i),
            pos=[x, y, 0.0],
            size=[0.0015, 0, 0],
            rgba=[0.9, 0.3, 0.2, 1.0],
            group=names.GROUP_COLLISION,
        )


def _add_origin_site(body: mujoco.MjsBody, name: str) -> None:
    """A plate's frame origin (O0 or O1), which the head pose sensors read."""
    body.add_site(name=name, pos=[0, 0, 0], size=[0.002, 0, 0], group=names.GROUP_COLLISION)


def _dress(body: mujoco.MjsBody, chain: _Chain, node: int) -> None:
    """Draw the helix pieces that ride on ``node`` (visual, massless)."""
    for owner, p0, p1 in chain.pieces:
        if owner == node:
            body.add_geom(
                type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                fromto=[*p0, *p1],
                size=[chain.bb.wire_diameter / 2, 0, 0],
                rgba=SPRING_RGBA,
                contype=0,
                conaffinity=0,
                group=names.GROUP_SPRING,
                mass=0,
            )


def _add_element_joints(body: mujoco.MjsBody, k: int, chain: _Chain) -> None:
    """Pitch, yaw and twist hinges at the element's midpoint, then the axial slide.

    The slide's ``springref`` is the element's share of the precompression: the model's rest
    pose is the assembled, precompressed spring and the free length is where the slide is at
    rest. Damping is ``damping_ratio`` of each joint's local mode (critical = 2 sqrt(k I)).
    """
    bb, joint_k, inertia = chain.bb, chain.joint_k, chain.ring
    pivot = [0.0, 0.0, -chain.h / 2.0]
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
        damping=joint_damping(joint_k.axial, chain.m_node, zeta),
    )


def _add_belly(body: mujoco.MjsBody, bb: Backbone) -> None:
    """A thin box on a segment's wire outline: the belly and flanks touch the terrain."""
    a, b, r = bb.section_x / 2.0, bb.section_y / 2.0, bb.wire_diameter / 2
    body.add_geom(
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[a + r, b + r, r],
        contype=names.BODY_BIT,
        conaffinity=0,
        group=names.GROUP_COLLISION,
        rgba=[0.5, 0.5, 0.9, 0.3],
    )


def _add_node(
    parent: mujoco.MjsBody,
    k: int,
    chain: _Chain,
    inertial: tuple[float, NDArray[np.float64], NDArray[np.float64]] | None = None,
) -> mujoco.MjsBody:
    """Node k of the chain, one element beyond ``parent``: a wire segment, or the head plate
    with its own ``inertial`` (mass, inertia, centre of mass)."""
    name = names.segment(k) if inertial is None else names.HEAD
    body = parent.add_body(name=name, pos=[0, 0, chain.h])
    if inertial is None:
        set_inertial(body, chain.m_node, chain.ring)
        _add_belly(body, chain.bb)
    else:
        set_inertial(body, *inertial)
    _add_element_joints(body, k, chain)
    _add_corner_sites(body, name, chain.offsets)
    _dress(body, chain, k)
    return body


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
    chain = _chain(params)
    n_el = chain.bb.segments + 1
    _add_corner_sites(tail, names.TAIL, chain.offsets)
    _add_origin_site(tail, names.TAIL_ORIGIN)
    _dress(tail, chain, 0)
    parent = tail
    for k in range(1, n_el):
        parent = _add_node(parent, k, chain)
    head = _add_node(parent, n_el, chain, (head_mass + chain.m_node / 2, head_inertia, head_com))
    _add_origin_site(head, names.HEAD_ORIGIN)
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
