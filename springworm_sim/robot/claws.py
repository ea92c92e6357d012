"""A flexible claw: a 0.7 mm steel sheet whose five cantilevers each carry an electromagnet.

The sheet's hub is bolted to the plate; each cantilever is a pseudo-rigid link with one hinge
at the hub edge that bends out of the sheet's plane, so the claw conforms to a curved surface.
Each electromagnet is a body of its own whose only geoms are small pads (three by default): its
adhesion actuator pulls through them, and they collide only with ferromagnetic surfaces, across
the contact gap. The magnet housing (on the cantilever) touches non-magnetic surfaces instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from springworm_sim import names
from springworm_sim.params import Params
from springworm_sim.robot.inertial import joint_damping, set_inertial

SHEET_RGBA = (0.70, 0.72, 0.76, 1.0)
MAGNET_RGBA = (0.85, 0.45, 0.15, 1.0)
PAD_RADIUS = 0.0015  # m, small spheres: one to three contacts on any surface, not four
HOUSING_LIFT = 0.0005  # m, housing face above the pads: on steel only the pads touch
PRB_GAMMA, PRB_K_THETA = 0.85, 2.65  # pseudo-rigid-body cantilever constants (Howell 2001)
TAB_RANGE = math.radians(35.0)  # the sheet yields beyond this; a hard stop instead
BRACKET_DROP = 0.004  # m, connector from the plate's lower edge down to the sheet
BAND_INSET = 0.0014  # m, a gap band's spheres inside the pads: steel never reaches them


def sheet_depth(params: Params) -> float:
    """Depth (m) of the sheet's mid-plane below the backbone axis."""
    return params.backbone.plate_y / 2 + BRACKET_DROP


def standing_height(params: Params) -> float:
    """Height (m) of the backbone axis above a plane that the magnet pads touch."""
    return sheet_depth(params) + params.claws.sheet_thickness / 2 + params.claws.magnet_height


def cantilever_stiffness(params: Params) -> float:
    """Hinge stiffness (N m/rad) that gives each magnet its cantilever's compliance.

    A cantilever of length L, width w and thickness t is a pseudo-rigid link (Howell 2001):
    a hinge at gamma L from its tip with stiffness gamma K_theta E I / L, I = w t^3 / 12, so a
    force at the tip sees 3.1 E I / L^3. Our hinge sits at the hub edge, ``arm`` from the magnet,
    so it gets the stiffness that keeps that tip compliance: K (arm / (gamma L))^2.
    """
    c = params.claws
    second_moment = c.cantilever_width * c.sheet_thickness**3 / 12.0
    prb = PRB_GAMMA * PRB_K_THETA * c.sheet_modulus * second_moment / c.cantilever_length
    return prb * (magnet_arm(params) / (PRB_GAMMA * c.cantilever_length)) ** 2


def magnet_arm(params: Params) -> float:
    """Distance (m) from a cantilever's hinge at the hub edge to its magnet's centre."""
    return params.claws.magnet_radius_on_claw - params.claws.hub_radius


def tab_mass(params: Params) -> float:
    """Mass (kg) of one cantilever arm: half the sheet is arms, half the hub and connector."""
    return params.masses.sheet / (2 * names.MAGNETS_PER_CLAW)


def moving_mass(params: Params) -> float:
    """Mass (kg) of one claw's arms and magnets, the parts that move against the plate."""
    return names.MAGNETS_PER_CLAW * (params.masses.magnet + tab_mass(params))


def build_claw(
    spec: mujoco.MjSpec, plate: mujoco.MjsBody, claw: str, outward: float, params: Params
) -> None:
    """Add a claw under ``plate``, centred ``claws.offset`` beyond its outer face.

    ``outward`` is +1 for the head (claw ahead of the head plate) and -1 for the tail. The
    sheet lies in the plate's x0-z0 plane below the plate; the magnets face -y0 (the ground).
    """
    c, bb = params.claws, params.backbone
    centre = np.array([0.0, -sheet_depth(params), outward * (bb.plate_thickness + c.offset)])
    _add_hub(plate, centre, outward, params)
    for j in range(names.MAGNETS_PER_CLAW):
        arm = _arm(j, outward)
        tab = _add_tab(plate, claw, centre, arm, params)
        face = np.array([0.0, -(c.sheet_thickness + c.magnet_height) / 2, 0.0])
        magnet_pos = arm.radial * magnet_arm(params) + face
        _add_housing(tab, magnet_pos, params)
        mag = _add_magnet(tab, claw, magnet_pos, arm, params)
        _add_magnet_actuators(spec, claw, arm, mag, params)


@dataclass(frozen=True)
class _Arm:
    """Cantilever j's place in the sheet: its angle from the claw's outer edge, the unit vector
    along it, and which plate the claw is on (``outward`` +1 head, -1 tail)."""

    j: int
    alpha: float
    radial: NDArray[np.float64]
    outward: float


def _arm(j: int, outward: float) -> _Arm:
    """Cantilever j of the claw's five, spread evenly round the hub."""
    alpha = 2 * math.pi * j / names.MAGNETS_PER_CLAW
    return _Arm(j, alpha, np.array([math.sin(alpha), 0.0, outward * math.cos(alpha)]), outward)


def _add_hub(
    plate: mujoco.MjsBody, centre: NDArray[np.float64], outward: float, params: Params
) -> None:
    """Hub disc and the connector bracket up to the plate: visual, rigid with the plate."""
    c, bb = params.claws, params.backbone
    plate.add_geom(
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        pos=centre,
        quat=_Y_AXIS_QUAT,
        size=[c.hub_radius, c.sheet_thickness / 2, 0],
        rgba=SHEET_RGBA,
        contype=0,
        conaffinity=0,
        group=names.GROUP_BODY,
        mass=0,
    )
    bracket_top = np.array([0.0, -bb.plate_y / 2, outward * bb.plate_thickness / 2])
    plate.add_geom(
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        fromto=[*bracket_top, *centre],
        size=[0.003, 0, 0],
        rgba=SHEET_RGBA,
        contype=0,
        conaffinity=0,
        group=names.GROUP_BODY,
        mass=0,
    )


def _add_tab(
    plate: mujoco.MjsBody, claw: str, centre: NDArray[np.float64], arm: _Arm, params: Params
) -> mujoco.MjsBody:
    """A cantilever: a link hinged at the hub's edge that bends out of the sheet's plane
    against its pseudo-rigid stiffness, up to stops where the sheet would yield."""
    c = params.claws
    length, k_tab = magnet_arm(params), cantilever_stiffness(params)
    r_mag, h_mag, m_mag = c.magnet_diameter / 2, c.magnet_height, params.masses.magnet
    tab = plate.add_body(name=names.claw_tab(claw, arm.j), pos=centre + c.hub_radius * arm.radial)
    m_tab = tab_mass(params)
    set_inertial(tab, m_tab, [m_tab * length**2 / 12 + 1e-9] * 3, arm.radial * length / 2)
    inertia_hinge = m_mag * length**2 + m_mag * (3 * r_mag**2 + h_mag**2) / 12
    tab.add_joint(
        name=names.claw_tab_joint(claw, arm.j),
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=np.array([arm.radial[2], 0.0, -arm.radial[0]]),
        stiffness=k_tab,
        damping=joint_damping(k_tab, inertia_hinge, params.backbone.damping_ratio),
        limited=mujoco.mjtLimited.mjLIMITED_TRUE,
        range=[-TAB_RANGE, TAB_RANGE],
    )
    tab.add_geom(
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=arm.radial * length / 2,
        quat=_yaw_quat(arm.alpha, arm.outward),
        size=[c.cantilever_width / 2, c.sheet_thickness / 2, length / 2 + r_mag / 2],
        rgba=SHEET_RGBA,
        contype=0,
        conaffinity=0,
        group=names.GROUP_BODY,
        mass=0,
    )
    return tab


def _add_housing(tab: mujoco.MjsBody, magnet_pos: NDArray[np.float64], params: Params) -> None:
    """The magnet's housing on the cantilever, its face ``HOUSING_LIFT`` above the pads: it
    touches only non-magnetic surfaces."""
    c = params.claws
    tab.add_geom(
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        pos=magnet_pos + np.array([0.0, HOUSING_LIFT / 2, 0.0]),
        quat=_Y_AXIS_QUAT,
        size=[c.magnet_diameter / 2, (c.magnet_height - HOUSING_LIFT) / 2, 0],
        contype=names.INERT_BIT,
        conaffinity=0,
        group=names.GROUP_COLLISION,
        mass=0,
    )


def _add_magnet(
    tab: mujoco.MjsBody, claw: str, magnet_pos: NDArray[np.float64], arm: _Arm, params: Params
) -> mujoco.MjsBody:
    """The electromagnet, a body of its own on the cantilever: a visual cylinder and its pads."""
    r_mag, h_mag = params.claws.magnet_diameter / 2, params.claws.magnet_height
    m_mag = params.masses.magnet
    mag = tab.add_body(name=names.magnet(claw, arm.j), pos=magnet_pos)
    i_mag = m_mag * (3 * r_mag**2 + h_mag**2) / 12
    set_inertial(mag, m_mag, [i_mag, m_mag * r_mag**2 / 2, i_mag])
    mag.add_geom(
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        quat=_Y_AXIS_QUAT,
        size=[r_mag, h_mag / 2, 0],
        rgba=MAGNET_RGBA,
        contype=0,
        conaffinity=0,
        group=names.GROUP_BODY,
        mass=0,
    )
    _add_pads(mag, arm.alpha, params)
    return mag


def _pad_positions(alpha: float, params: Params) -> list[list[float]]:
    """Where the pads' centres sit on magnet j's face (its body frame), ``alpha`` its arm's
    angle: spread round the face, or one at its centre."""
    c = params.claws
    h_mag, n_pads = c.magnet_height, c.pads_per_magnet
    reach = 0.55 * c.magnet_diameter / 2 * (n_pads > 1)
    return [
        [
            reach * math.cos(2 * math.pi * p / n_pads + alpha),
            -h_mag / 2 + PAD_RADIUS,
            reach * math.sin(2 * math.pi * p / n_pads + alpha),
        ]
        for p in range(n_pads)
    ]


def _add_pads(mag: mujoco.MjsBody, alpha: float, params: Params) -> None:
    """The pads on the magnet's face that touch steel, across the contact gap, and that its
    adhesion pulls through."""
    for pad in _pad_positions(alpha, params):
        mag.add_geom(
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            pos=pad,
            size=[PAD_RADIUS, 0, 0],
            contype=names.FERRO_BIT,
            conaffinity=0,
            gap=params.claws.contact_gap,
            group=names.GROUP_COLLISION,
            mass=0,
            rgba=[0.2, 0.2, 0.2, 1],
        )


def _add_magnet_actuators(
    spec: mujoco.MjSpec, claw: str, arm: _Arm, mag: mujoco.MjsBody, params: Params
) -> None:
    """Magnet j's actuators, switched on (1) or off (0) together: the outermost band's over the
    pads, and, for each inner band, one at each pad (``_add_band``), so that each pad pulls its
    share of the force-gap law at its own gap, without any code outside the model."""
    edges, share = params.claws.gap_bands()
    _adhesion(spec, names.magnet_actuator(claw, arm.j), mag.name, share[-1], params)
    pads = _pad_positions(arm.alpha, params)
    for k, edge in enumerate(edges[:-1]):
        for p, pad in enumerate(pads):
            band = _add_band(mag, names.magnet_band(claw, arm.j, k, p), pad, edge)
            _adhesion(spec, band.name, band.name, share[k] / len(pads), params)


def _add_band(mag: mujoco.MjsBody, name: str, pad: list[float], edge: float) -> mujoco.MjsBody:
    """A band at one pad of the magnet: a body with a sphere ``BAND_INSET`` inside the pad that
    detects steel out to ``edge`` from the pad but is too far in ever to touch it, so that its
    adhesion pulls only while that pad is within ``edge``."""
    band = mag.add_body(name=name)
    band.add_geom(
        name=name,
        type=mujoco.mjtGeom.mjGEOM_SPHERE,
        pos=pad,
        size=[PAD_RADIUS - BAND_INSET, 0, 0],
        contype=names.BAND_BIT,
        conaffinity=0,
        gap=edge + BAND_INSET,
        group=names.GROUP_COLLISION,
        mass=0,
    )
    return band


def _adhesion(spec: mujoco.MjSpec, name: str, body: str, share: float, params: Params) -> None:
    """An adhesion actuator on ``body`` pulling ``share`` of the magnet's force when on (1)."""
    c = params.claws
    act = spec.add_actuator(name=name, target=body, trntype=mujoco.mjtTrn.mjTRN_BODY)
    act.set_to_adhesion(gain=c.magnet_force * share)
    act.ctrlrange = [0.0, 1.0]
    if c.relay_delay > 0:
        # Relay and coil as a first-order lag: 95 % of a switch within the relay delay.
        act.dyntype = mujoco.mjtDyn.mjDYN_FILTEREXACT
        act.dynprm[0] = c.relay_delay / 3.0


def _quat_about(axis: NDArray[np.float64], angle: float) -> list[float]:
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return [math.cos(angle / 2), *(math.sin(angle / 2) * axis)]


def _yaw_quat(alpha: float, outward: float) -> list[float]:
    """Rotation about y0 that points a box's z-axis along the arm at angle ``alpha``."""
    heading = alpha if outward > 0 else math.pi - alpha
    return _quat_about(np.array([0.0, 1.0, 0.0]), heading)


_Y_AXIS_QUAT = _quat_about(np.array([1.0, 0.0, 0.0]), -math.pi / 2)  # cylinder axis z -> y
