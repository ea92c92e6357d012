"""Constant-curvature kinematics of the 4-cable spring-worm backbone (Webster & Jones 2010).

The worm's spring backbone is modelled as one circular arc driven by four cables. This module
maps between the three descriptions the simulation needs: cable length changes (what the reels
produce), arc parameters (what the controller reasons in) and the head pose (what the article's
figures report). It is pure numpy so it can be tested and reused without MuJoCo.

Conventions
-----------
* Base frame O0 sits at the centre of the tail plate with z0 along the straight backbone.
* Arc parameters: centreline length ``l``, bending angle ``theta`` in [0, pi] and bending-plane
  direction ``phi`` in [0, 2*pi) measured from x0 towards y0. ``l0`` is the rest length from
  which cable changes are measured.
* Cable i (i = 1..4) runs through holes at (x_i, y_i): cable 1 (-a, +b), cable 2 (-a, -b),
  cable 3 (+a, -b), cable 4 (+a, +b). Cables 1 and 2 drive yaw (bending towards -x, phi = pi),
  cables 1 and 4 drive pitch (bending towards +y, phi = pi/2); 1-3 and 2-4 are opposite corners.
* Cable length change: dl_i = (l - l0) - theta * (x_i cos phi + y_i sin phi); negative means the
  cable is shortened (pulled in). Arrays of cable values have a trailing axis of size 4 in the
  order 1, 2, 3, 4.
* Compatibility: dl_1 + dl_3 = dl_2 + dl_4 (= 2 (l - l0)); only three cable changes are free.
* Inverse: l = l0 + sum(dl)/4, theta cos phi = (dl1 + dl2 - dl3 - dl4)/(4a) and
  theta sin phi = (dl2 + dl3 - dl1 - dl4)/(4b). This contains the article's quadrant rule: if
  dl1 + dl2 < dl3 + dl4 then phi lies in [pi/2, 3*pi/2].
* Head pose: p = (cos phi (1 - cos theta), sin phi (1 - cos theta), sin theta) / kappa with
  kappa = theta / l, p = (0, 0, l) at theta = 0, and R = Rz(phi) Ry(theta) Rz(-phi), returned as
  a 4x4 homogeneous transform of the head plate in O0.
* Reels: cable i is wound on a reel of radius r whose angle counts cable paid out, dl = r dpsi.

All functions broadcast over leading dimensions and accept scalars. Angles ``phi`` given to the
forward functions may lie outside [0, 2*pi); returned ``phi`` always lies in [0, 2*pi), and is 0
wherever theta == 0. Invalid input raises ``ValueError`` naming the offending argument.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

CORNER_SIGNS: NDArray[np.float64] = np.array([[-1, 1], [-1, -1], [1, -1], [1, 1]], float)
"""Signs (sx_i, sy_i) of the hole positions (x_i, y_i) = (sx_i a, sy_i b) for cables 1..4."""

_ANGLE_SLACK = 1e-9
"""Round-off (rad) tolerated above theta = pi in recovered arcs before it counts as an error."""

_TWO_PI = 2.0 * np.pi


def _finite(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a float array, rejecting NaN/inf so errors surface at the boundary."""
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (no NaN or inf)")
    return arr


def _positive(name: str, value: float) -> float:
    """Return ``value`` as a float after checking it is a finite number > 0."""
    v = float(_finite(name, value))
    if not v > 0.0:
        raise ValueError(f"{name} must be > 0, got {v}")
    return v


def _non_negative(name: str, value: float) -> float:
    """Return ``value`` as a float after checking it is a finite number >= 0."""
    v = float(_finite(name, value))
    if v < 0.0:
        raise ValueError(f"{name} must be >= 0, got {v}")
    return v


def _check_theta(theta: ArrayLike) -> NDArray[np.float64]:
    """Validate bending angles: finite and inside [0, pi], the range of the arc model."""
    th = _finite("theta", theta)
    if np.any((th < 0.0) | (th > np.pi)):
        raise ValueError(
            f"theta must lie in [0, pi], got values in [{th.min():.6g}, {th.max():.6g}]"
        )
    return th


def _check_arc_length(l: ArrayLike) -> NDArray[np.float64]:
    """Validate centreline lengths: finite and > 0 (a zero-length arc has no pose)."""
    length = _finite("l", l)
    if np.any(length <= 0.0):
        raise ValueError(f"l must be > 0, got minimum {length.min():.6g}")
    return length


def _wrap_angle(angle: NDArray[np.float64]) -> NDArray[np.float64]:
    """Map angles into [0, 2*pi); ``np.mod`` alone can round tiny negatives up to 2*pi."""
    wrapped = np.mod(angle, _TWO_PI)
    return np.where(wrapped >= _TWO_PI, 0.0, wrapped)


def _bend_rotation(theta: NDArray[np.float64], phi: NDArray[np.float64]) -> NDArray[np.float64]:
    """R = Rz(phi) Ry(theta) Rz(-phi), shape (..., 3, 3), as Rodrigues' formula.

    The bend is a rotation by theta about the axis (-sin phi, cos phi, 0); the closed form
    R = I + sin(theta) K + (1 - cos(theta)) K^2 gives exactly R = I at theta = 0.
    """
    c, s = np.cos(phi), np.sin(phi)
    zero = np.zeros_like(phi)
    k = np.stack(
        [
            np.stack([zero, zero, c], -1),
            np.stack([zero, zero, s], -1),
            np.stack([-c, -s, zero], -1),
        ],
        -2,
    )
    versine = 2.0 * np.sin(theta / 2.0) ** 2  # 1 - cos(theta) without cancellation
    rotation: NDArray[np.float64] = (
        np.eye(3) + np.sin(theta)[..., None, None] * k + versine[..., None, None] * (k @ k)
    )
    return rotation


def cable_offsets(a: float, b: float) -> NDArray[np.float64]:
    """Hole positions (x_i, y_i) of cables 1..4 in the base frame, shape (4, 2)."""
    return CORNER_SIGNS * np.array([_positive("a", a), _positive("b", b)], dtype=np.float64)


def _hole_distances(phi: NDArray[np.float64], a: float, b: float) -> NDArray[np.float64]:
    """Signed offsets d_i = x_i cos phi + y_i sin phi of the holes along the bending direction."""
    offsets = cable_offsets(a, b)
    return np.cos(phi)[..., None] * offsets[:, 0] + np.sin(phi)[..., None] * offsets[:, 1]


def arc_to_cable_deltas(
    l: ArrayLike,
    theta: ArrayLike,
    phi: ArrayLike,
    *,
    a: float,
    b: float,
    l0: float,
    tol: float = 1e-6,
) -> NDArray[np.float64]:
    """Cable length changes dl_i (m, shape (..., 4)) that realise the arc (l, theta, phi).

    ``l`` must be > 0 and at most ``l0 + tol``: the spring backbone only compresses.
    """
    l0 = _positive("l0", l0)
    tol = _non_negative("tol", tol)
    length = _check_arc_length(l)
    if np.any(length > l0 + tol):
        raise ValueError(f"l must be <= l0 = {l0:.6g}, got maximum {length.max():.6g}")
    th = _check_theta(theta)
    ph = _finite("phi", phi)
    length, th, ph = np.broadcast_arrays(length, th, ph)
    d = _hole_distances(ph, a, b)
    return (length - l0)[..., None] - th[..., None] * d


def _compatible_deltas(dl: ArrayLike, tol: float) -> NDArray[np.float64]:
    """``dl`` as a float array (..., 4), checked to be a constant-curvature arc's cable changes:
    dl1 + dl3 = dl2 + dl4 within ``tol``."""
    d = _finite("dl", dl)
    if d.ndim < 1 or d.shape[-1] != 4:
        raise ValueError(f"dl must have a last dimension of size 4, got shape {d.shape}")
    d1, d2, d3, d4 = np.moveaxis(d, -1, 0)
    mismatch = np.abs(d1 + d3 - d2 - d4)
    if np.any(mismatch > tol):
        raise ValueError(
            "dl is incompatible with a constant-curvature arc: |dl1 + dl3 - dl2 - dl4| = "
            f"{mismatch.max():.6g} m exceeds tol = {tol:.6g} m"
        )
    return d


def _check_recovered_arc(
    length: NDArray[np.float64], theta: NDArray[np.float64], l_min: float, l0: float, tol: float
) -> None:
    """Refuse a recovered arc bent beyond pi or with its length outside [l_min, l0] (+- tol)."""
    if np.any(theta > np.pi + _ANGLE_SLACK):
        raise ValueError(f"dl implies theta = {theta.max():.6g} rad > pi")
    if np.any((length < l_min - tol) | (length > l0 + tol)):
        raise ValueError(
            f"dl implies l in [{length.min():.6g}, {length.max():.6g}] m, outside "
            f"[l_min, l0] = [{l_min:.6g}, {l0:.6g}] m"
        )


def cable_deltas_to_arc(
    dl: ArrayLike,
    *,
    a: float,
    b: float,
    l0: float,
    l_min: float = 0.0,
    tol: float = 1e-6,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Arc parameters (l, theta, phi) produced by cable length changes ``dl`` (shape (..., 4)).

    The four changes must satisfy dl1 + dl3 = dl2 + dl4 within ``tol`` metres, because a
    constant-curvature arc has only three degrees of freedom. The recovered arc must have
    theta <= pi and l in [l_min, l0]; values within round-off/``tol`` of a bound are clipped onto
    it so the result is always valid input for the forward functions.
    """
    a = _positive("a", a)
    b = _positive("b", b)
    l0 = _positive("l0", l0)
    l_min = _non_negative("l_min", l_min)
    if l_min > l0:
        raise ValueError(f"l_min = {l_min:.6g} must not exceed l0 = {l0:.6g}")
    tol = _non_negative("tol", tol)
    d = _compatible_deltas(dl, tol)
    d1, d2, d3, d4 = np.moveaxis(d, -1, 0)
    length = l0 + d.sum(axis=-1) / 4.0
    theta_cos = (d1 + d2 - d3 - d4) / (4.0 * a)
    theta_sin = (d2 + d3 - d1 - d4) / (4.0 * b)
    theta = np.hypot(theta_cos, theta_sin)
    _check_recovered_arc(length, theta, l_min, l0, tol)
    phi = np.where(theta == 0.0, 0.0, _wrap_angle(np.arctan2(theta_sin, theta_cos)))
    return np.asarray(np.clip(length, l_min, l0)), np.asarray(np.minimum(theta, np.pi)), phi


def arc_to_head_pose(l: ArrayLike, theta: ArrayLike, phi: ArrayLike) -> NDArray[np.float64]:
    """Homogeneous transform (..., 4, 4) of the head plate in the base frame for an arc.

    Uses (1 - cos t)/t = sin(t/2) sinc(t/2) and sin(t)/t = sinc(t) so theta = 0 needs no special
    case and small angles stay accurate.
    """
    length, th, ph = np.broadcast_arrays(
        _check_arc_length(l), _check_theta(theta), _finite("phi", phi)
    )
    radial = length * np.sin(th / 2.0) * np.sinc(th / _TWO_PI)  # (1 - cos theta) / kappa
    axial = length * np.sinc(th / np.pi)  # sin theta / kappa
    pose = np.zeros((*length.shape, 4, 4))
    pose[..., :3, :3] = _bend_rotation(th, ph)
    pose[..., 0, 3] = np.cos(ph) * radial
    pose[..., 1, 3] = np.sin(ph) * radial
    pose[..., 2, 3] = axial
    pose[..., 3, 3] = 1.0
    return pose


def head_pose_to_arc(
    T: ArrayLike, *, tol: float = 1e-6
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Arc parameters (l, theta, phi) of a head pose ``T`` (shape (..., 4, 4)).

    theta is taken as atan2(|R[:2, 2]|, R[2, 2]), equal to arccos(R[2, 2]) but accurate near 0
    and pi. The pose must be reachable by a constant-curvature arc: R orthonormal within ``tol``
    and the forward pose of the recovered arc equal to ``T`` within ``tol`` (elementwise, metres
    for the position), otherwise ``ValueError`` says which condition failed.
    """
    tol = _non_negative("tol", tol)
    pose = _finite("T", T)
    if pose.ndim < 2 or pose.shape[-2:] != (4, 4):
        raise ValueError(f"T must have shape (..., 4, 4), got {pose.shape}")
    rot = pose[..., :3, :3]
    pos = pose[..., :3, 3]
    ortho_error = np.abs(np.swapaxes(rot, -1, -2) @ rot - np.eye(3)).max()
    if ortho_error > tol:
        raise ValueError(f"T rotation is not orthonormal: max |R^T R - I| = {ortho_error:.6g}")
    if np.any(np.linalg.det(rot) < 0.0):
        raise ValueError("T rotation is a reflection (det R < 0)")
    distance = np.linalg.norm(pos, axis=-1)
    if np.any(distance == 0.0):
        raise ValueError("T head position is at the base origin; no arc reaches it")
    theta = np.arctan2(np.hypot(rot[..., 0, 2], rot[..., 1, 2]), rot[..., 2, 2])
    phi = np.where(theta == 0.0, 0.0, _wrap_angle(np.arctan2(pos[..., 1], pos[..., 0])))
    length = distance / np.sinc(theta / _TWO_PI)  # theta |p| / (2 sin(theta / 2))
    pose_error = np.abs(arc_to_head_pose(length, theta, phi) - pose).max()
    if pose_error > tol:
        raise ValueError(
            "T is not a constant-curvature pose: the recovered arc reproduces it only to "
            f"{pose_error:.6g}"
        )
    return np.asarray(length), np.asarray(theta), phi


def reel_angles_to_cable_deltas(dpsi: ArrayLike, *, reel_radius: float) -> NDArray[np.float64]:
    """Cable length changes dl = r dpsi (m) for reel angle changes ``dpsi`` (rad, paid out)."""
    return _positive("reel_radius", reel_radius) * _finite("dpsi", dpsi)


def cable_deltas_to_reel_angles(dl: ArrayLike, *, reel_radius: float) -> NDArray[np.float64]:
    """Reel angle changes dpsi = dl / r (rad) that pay out cable length changes ``dl`` (m)."""
    return _finite("dl", dl) / _positive("reel_radius", reel_radius)


def chord_cable_lengths(
    l: ArrayLike, theta: ArrayLike, phi: ArrayLike, *, a: float, b: float, n_chords: int
) -> NDArray[np.float64]:
    """Absolute cable lengths (..., 4) when cables run straight between discrete spacer discs.

    Each cable spans ``n_chords`` straight segments between n_chords + 1 equally spaced sites on
    an arc of radius l/theta - d_i, so l_i = 2 n (l/theta - d_i) sin(theta/(2n)), written as
    (l - theta d_i) sinc(theta/(2n)) to be exact at theta = 0. As n grows this tends to the
    continuous l0 + dl_i of :func:`arc_to_cable_deltas`.
    """
    if isinstance(n_chords, bool) or not isinstance(n_chords, (int, np.integer)) or n_chords < 1:
        raise ValueError(f"n_chords must be an integer >= 1, got {n_chords!r}")
    length, th, ph = np.broadcast_arrays(
        _check_arc_length(l), _check_theta(theta), _finite("phi", phi)
    )
    d = _hole_distances(ph, a, b)
    chord_factor = np.sinc(th / (2.0 * n_chords * np.pi))  # sin(x)/x with x = theta/(2n)
    lengths: NDArray[np.float64] = (length[..., None] - th[..., None] * d) * chord_factor[..., None]
    return lengths
