"""Every name the model defines (bodies, sites, tendons, actuators, sensors) and contact bits.

Builders, controllers and metrics all take names from here, so a rename happens in one place.
A scene holds the robot under these same names (no prefix, no '/'), as PyMJCF needs them.
"""

from __future__ import annotations

N_CABLES = 4
CLAWS = ("head", "tail")
MAGNETS_PER_CLAW = 5

TAIL = "tail"
HEAD = "head"
TAIL_ORIGIN = "tail_origin"  # site at O0, centre of the tail plate's inner face
HEAD_ORIGIN = "head_origin"  # site at O1, centre of the head plate's inner face
HEAD_CAMERA = "head_camera"
HEAD_LAMP = "head_lamp"
OVERVIEW_CAMERA = "overview"  # the rpv scene's fixed camera above the route (a world camera)
PAYLOAD = "payload"
ROOT_JOINT = "root"
HOME_KEY = "home"  # a scene's keyframe: the worm at its start, every magnet on
HEAD_POS_SENSOR = "head_pos"  # framepos of O1 relative to O0, in the tail frame
HEAD_QUAT_SENSOR = "head_quat"  # framequat of the head plate relative to the tail plate

# Contact bits: a geom pair collides when (contype1 & conaffinity2) or (contype2 & conaffinity1).
BODY_BIT = 1  # robot collision geoms; every surface has it in conaffinity
FERRO_BIT = 2  # magnet pads; only ferromagnetic surfaces have it in conaffinity
INERT_BIT = 4  # magnet housings; only non-magnetic surfaces have it in conaffinity
BAND_BIT = 8  # the magnets' nested gaps; flat steel has it, curved steel meets them in pairs
STEEL_CONAFFINITY = BODY_BIT | FERRO_BIT
INERT_CONAFFINITY = BODY_BIT | INERT_BIT

CURVATURE_USER = 0  # index in a surface geom's user data: the curvature its magnets see (1/m)

# Geom groups, for rendering: 0 robot body, 1 spring visual, 2 scene, 3 collision-only.
GROUP_BODY, GROUP_SPRING, GROUP_SCENE, GROUP_COLLISION = 0, 1, 2, 3


def segment(k: int) -> str:
    """Backbone segment body k (1-based, tail to head)."""
    return f"seg{k}"


def backbone_joint(k: int, dof: str) -> str:
    """Joint of the k-th spring element (1-based); dof is pitch, yaw, twist or axial."""
    return f"j{k}_{dof}"


def corner_site(body: str, cable: int) -> str:
    """Site on ``body`` through which cable ``cable`` (1..4) runs."""
    return f"{body}_c{cable}"


def cable(i: int) -> str:
    """Spatial tendon of cable i (1..4)."""
    return f"cable{i}"


def reel(i: int) -> str:
    """Reel actuator of cable i: position servo on reel angle (cable paid out / radius)."""
    return f"reel{i}"


def reel_body(i: int) -> str:
    """Body of reel i: the cable's wound end, sliding along the head plate's normal."""
    return f"reel{i}_drum"


def reel_joint(i: int) -> str:
    """Slide of reel i: cable wound in (m), i.e. reel angle times reel radius."""
    return f"reel{i}_wind"


def reel_site(i: int) -> str:
    """Where cable i ends on its reel."""
    return f"reel{i}_end"


def cable_length_sensor(i: int) -> str:
    """Length of cable i's tendon: the backbone run plus its leg up to the reel."""
    return f"cable{i}_length"


def reel_torque_sensor(i: int) -> str:
    """Torque of reel i (N m; negative = pulling): cable tension = -torque / reel radius."""
    return f"reel{i}_torque"


def claw_tab(claw: str, j: int) -> str:
    """Cantilever body j (0..4) of a claw."""
    return f"{claw}_tab{j}"


def claw_tab_joint(claw: str, j: int) -> str:
    return f"{claw}_tab{j}_bend"


def magnet(claw: str, j: int) -> str:
    """Electromagnet body j (0..4) of a claw; its geoms are the pads the magnet pulls through."""
    return f"{claw}_magnet{j}"


def magnet_actuator(claw: str, j: int) -> str:
    """Magnet j's adhesion actuator over its pads: the pull of the outermost gap band."""
    return f"{claw}_magnet{j}"


def magnet_band(claw: str, j: int, k: int, p: int) -> str:
    """Band k (0 innermost) of magnet j's nested gaps at its pad p: a body on the magnet, its
    sphere and its actuator."""
    return f"{claw}_magnet{j}_band{k}_pad{p}"
