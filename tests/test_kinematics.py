"""Tests for the constant-curvature cable/arc/pose kinematics in ``springworm_sim.kinematics``."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from springworm_sim import kinematics as kin

A = 0.02
B = 0.016
L0 = 0.15
GEOM = {"a": A, "b": B, "l0": L0}
N_RANDOM = 1000


def random_arcs(seed: int, n: int = N_RANDOM) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Random arcs over the worm's working range, plus the straight and fully bent extremes."""
    rng = np.random.default_rng(seed)
    l = rng.uniform(0.08, L0, n)
    theta = rng.uniform(0.0, np.pi, n)
    phi = rng.uniform(0.0, 2.0 * np.pi, n)
    theta[:2] = [0.0, np.pi]
    l[:2] = [L0, 0.08]
    return l, theta, phi


def angle_gap(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Absolute difference of two angles measured on the circle."""
    return np.abs(np.angle(np.exp(1j * (np.asarray(x) - np.asarray(y)))))


def assert_same_arc(
    got: tuple[np.ndarray, np.ndarray, np.ndarray],
    want: tuple[np.ndarray, np.ndarray, np.ndarray],
    atol: float = 1e-9,
) -> None:
    """Compare arcs, comparing phi on the circle and ignoring it where the backbone is straight."""
    l, theta, phi = got
    l_ref, theta_ref, phi_ref = want
    np.testing.assert_allclose(l, l_ref, atol=atol)
    np.testing.assert_allclose(theta, theta_ref, atol=atol)
    bent = theta_ref > 1e-6
    assert np.all(angle_gap(phi, phi_ref)[bent] < 1e-7)
    assert np.all((phi >= 0.0) & (phi < 2.0 * np.pi))


def test_cable_offsets_follow_hole_convention() -> None:
    expected = np.array([[-A, B], [-A, -B], [A, -B], [A, B]])
    np.testing.assert_array_equal(kin.cable_offsets(A, B), expected)
    np.testing.assert_array_equal(kin.CORNER_SIGNS, np.sign(expected))


def test_arc_to_cables_to_arc_round_trip() -> None:
    arcs = random_arcs(seed=1)
    dl = kin.arc_to_cable_deltas(*arcs, **GEOM)
    assert dl.shape == (N_RANDOM, 4)
    assert_same_arc(kin.cable_deltas_to_arc(dl, **GEOM), arcs)


def test_cables_to_arc_to_cables_round_trip() -> None:
    dl = kin.arc_to_cable_deltas(*random_arcs(seed=2), **GEOM)
    recovered = kin.arc_to_cable_deltas(*kin.cable_deltas_to_arc(dl, **GEOM), **GEOM)
    np.testing.assert_allclose(recovered, dl, atol=1e-12)


def test_arc_to_pose_to_arc_round_trip() -> None:
    arcs = random_arcs(seed=3)
    pose = kin.arc_to_head_pose(*arcs)
    assert pose.shape == (N_RANDOM, 4, 4)
    assert_same_arc(kin.head_pose_to_arc(pose), arcs)


def test_functions_broadcast_and_accept_scalars() -> None:
    l = np.linspace(0.1, L0, 5)[:, None]
    theta = np.linspace(0.0, np.pi, 3)[None, :]
    assert kin.arc_to_cable_deltas(l, theta, 1.0, **GEOM).shape == (5, 3, 4)
    assert kin.arc_to_head_pose(l, theta, 1.0).shape == (5, 3, 4, 4)
    assert kin.chord_cable_lengths(l, theta, 1.0, a=A, b=B, n_chords=4).shape == (5, 3, 4)
    assert kin.arc_to_cable_deltas(0.12, 1.0, 2.0, **GEOM).shape == (4,)
    assert kin.arc_to_head_pose(0.12, 1.0, 2.0).shape == (4, 4)
    l_s, theta_s, phi_s = kin.cable_deltas_to_arc(
        kin.arc_to_cable_deltas(0.12, 1.0, 2.0, **GEOM), **GEOM
    )
    assert np.shape(l_s) == np.shape(theta_s) == np.shape(phi_s) == ()


def test_forward_phi_wraps_and_inverse_phi_is_in_range() -> None:
    dl = kin.arc_to_cable_deltas(0.12, 1.0, -0.1, **GEOM)
    np.testing.assert_allclose(dl, kin.arc_to_cable_deltas(0.12, 1.0, 2 * np.pi - 0.1, **GEOM))
    np.testing.assert_allclose(
        kin.arc_to_head_pose(0.12, 1.0, 7.0), kin.arc_to_head_pose(0.12, 1.0, 7.0 - 2 * np.pi)
    )
    _, _, phi = kin.cable_deltas_to_arc(dl, **GEOM)
    assert phi == pytest.approx(2 * np.pi - 0.1)
    _, _, phi = kin.head_pose_to_arc(kin.arc_to_head_pose(0.12, 1.0, -1e-17))
    assert 0.0 <= phi < 2 * np.pi


def test_forward_cable_deltas_are_compatible() -> None:
    l, theta, phi = random_arcs(seed=4)
    dl = kin.arc_to_cable_deltas(l, theta, phi, **GEOM)
    np.testing.assert_allclose(dl[:, 0] + dl[:, 2], dl[:, 1] + dl[:, 3], atol=1e-15)
    np.testing.assert_allclose(dl[:, 0] + dl[:, 2], 2 * (l - L0), atol=1e-15)


def test_incompatible_cable_deltas_raise() -> None:
    dl = np.array([-0.01, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"incompatible.*0\.01 m"):
        kin.cable_deltas_to_arc(dl, **GEOM)
    # The mismatch is tolerated up to ``tol``.
    kin.cable_deltas_to_arc(np.array([-1e-7, 0.0, 0.0, 0.0]), **GEOM)


@pytest.mark.parametrize(
    ("phi_map", "permutation"),
    [
        (lambda phi: phi + np.pi, [2, 3, 0, 1]),  # 1 <-> 3, 2 <-> 4
        (lambda phi: -phi, [1, 0, 3, 2]),  # 1 <-> 2, 3 <-> 4
        (lambda phi: np.pi - phi, [3, 2, 1, 0]),  # 1 <-> 4, 2 <-> 3
    ],
    ids=["phi+pi", "-phi", "pi-phi"],
)
def test_cable_symmetries(phi_map, permutation) -> None:
    l, theta, phi = random_arcs(seed=5, n=200)
    dl = kin.arc_to_cable_deltas(l, theta, phi, **GEOM)
    mapped = kin.arc_to_cable_deltas(l, theta, phi_map(phi), **GEOM)
    np.testing.assert_allclose(mapped, dl[:, permutation], atol=1e-15)


def test_straight_backbone_limit() -> None:
    l = 0.11
    pose = kin.arc_to_head_pose(l, 0.0, 1.3)
    np.testing.assert_array_equal(pose[:3, :3], np.eye(3))
    np.testing.assert_array_equal(pose[:3, 3], [0.0, 0.0, l])
    np.testing.assert_array_equal(pose[3], [0.0, 0.0, 0.0, 1.0])
    dl = kin.arc_to_cable_deltas(l, 0.0, 1.3, **GEOM)
    np.testing.assert_allclose(dl, np.full(4, l - L0), rtol=0, atol=1e-17)

    l_c, theta_c, phi_c = kin.cable_deltas_to_arc(np.full(4, l - L0), **GEOM)
    assert l_c == pytest.approx(l)
    assert theta_c == 0.0 and phi_c == 0.0
    l_p, theta_p, phi_p = kin.head_pose_to_arc(pose)
    assert l_p == pytest.approx(l)
    assert theta_p == 0.0 and phi_p == 0.0


def test_tiny_bend_is_continuous_with_straight_backbone() -> None:
    l, tiny, phi = 0.11, 1e-12, 0.7
    np.testing.assert_allclose(
        kin.arc_to_head_pose(l, tiny, phi), kin.arc_to_head_pose(l, 0.0, phi), rtol=0, atol=1e-12
    )
    dl = kin.arc_to_cable_deltas(l, tiny, phi, **GEOM)
    np.testing.assert_allclose(dl, kin.arc_to_cable_deltas(l, 0.0, phi, **GEOM), atol=1e-13)
    _, theta_c, _ = kin.cable_deltas_to_arc(dl, **GEOM)
    assert theta_c == pytest.approx(tiny, rel=1e-3)
    l_p, theta_p, _ = kin.head_pose_to_arc(kin.arc_to_head_pose(l, tiny, phi))
    assert l_p == pytest.approx(l, rel=1e-12)
    assert theta_p == pytest.approx(tiny, rel=1e-3)


def test_pulling_yaw_cables_bends_towards_minus_x() -> None:
    pull = -0.004
    l, theta, phi = kin.cable_deltas_to_arc(np.array([pull, pull, 0.0, 0.0]), **GEOM)
    assert phi == pytest.approx(np.pi)
    assert theta == pytest.approx(-2 * pull / (4 * A))
    assert l == pytest.approx(L0 + pull / 2)
    assert kin.arc_to_head_pose(l, theta, phi)[0, 3] < 0.0


def test_pulling_pitch_cables_bends_towards_plus_y() -> None:
    pull = -0.004
    l, theta, phi = kin.cable_deltas_to_arc(np.array([pull, 0.0, 0.0, pull]), **GEOM)
    assert phi == pytest.approx(np.pi / 2)
    assert theta == pytest.approx(-2 * pull / (4 * B))
    assert l == pytest.approx(L0 + pull / 2)
    assert kin.arc_to_head_pose(l, theta, phi)[1, 3] > 0.0


def test_article_quadrant_rule() -> None:
    dl = kin.arc_to_cable_deltas(*random_arcs(seed=6), **GEOM)
    _, theta, phi = kin.cable_deltas_to_arc(dl, **GEOM)
    left = dl[:, 0] + dl[:, 1] < dl[:, 2] + dl[:, 3]
    assert left.any() and (~left).any()
    assert np.all((phi[left] >= np.pi / 2) & (phi[left] <= 3 * np.pi / 2))
    right = ~left & (theta > 0.0)
    assert np.all((phi[right] <= np.pi / 2 + 1e-12) | (phi[right] >= 3 * np.pi / 2 - 1e-12))


def test_head_rotation_is_proper_and_tangent_to_arc() -> None:
    l, theta, phi = random_arcs(seed=7, n=200)
    rot = kin.arc_to_head_pose(l, theta, phi)[:, :3, :3]
    np.testing.assert_allclose(
        rot @ np.swapaxes(rot, 1, 2), np.broadcast_to(np.eye(3), rot.shape), atol=1e-14
    )
    np.testing.assert_allclose(np.linalg.det(rot), 1.0, atol=1e-14)
    # Tangent dp/ds at the head: grow the arc at fixed curvature kappa = theta / l (kept below
    # a full bend so the longer arc stays valid).
    theta = np.minimum(theta, np.pi - 1e-3)
    kappa, h = theta / l, 1e-6
    p_plus = kin.arc_to_head_pose(l + h, kappa * (l + h), phi)[:, :3, 3]
    p_minus = kin.arc_to_head_pose(l - h, kappa * (l - h), phi)[:, :3, 3]
    tangent = (p_plus - p_minus) / (2 * h)
    rot = kin.arc_to_head_pose(l, theta, phi)[:, :3, :3]
    np.testing.assert_allclose(tangent, rot[:, :, 2], atol=1e-8)


def rot_z(angle: float) -> np.ndarray:
    """Rotation matrix about z."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_y(angle: float) -> np.ndarray:
    """Rotation matrix about y."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def test_head_rotation_is_rz_ry_rz() -> None:
    l, theta, phi = random_arcs(seed=10, n=50)
    rot = kin.arc_to_head_pose(l, theta, phi)[:, :3, :3]
    expected = np.array([rot_z(p) @ rot_y(t) @ rot_z(-p) for t, p in zip(theta, phi, strict=False)])
    np.testing.assert_allclose(rot, expected, atol=1e-15)


def test_quarter_bend_head_pose_by_hand() -> None:
    l, phi = 0.12, np.pi / 3
    pose = kin.arc_to_head_pose(l, np.pi / 2, phi)
    radius = l / (np.pi / 2)
    np.testing.assert_allclose(pose[:3, 3], radius * np.array([0.5, np.sqrt(3) / 2, 1.0]))
    np.testing.assert_allclose(pose[:3, 2], [0.5, np.sqrt(3) / 2, 0.0], atol=1e-15)
    pose0 = kin.arc_to_head_pose(l, np.pi / 2, 0.0)
    np.testing.assert_allclose(pose0[:3, :3], [[0, 0, 1], [0, 1, 0], [-1, 0, 0]], atol=1e-15)
    np.testing.assert_allclose(pose0[:3, 3], [radius, 0.0, radius])


def test_chord_lengths_converge_to_continuous_cable_lengths() -> None:
    l, theta, phi = random_arcs(seed=8, n=200)
    l = np.maximum(l, 0.1)  # keep every cable on the outside of its centre of curvature
    continuous = L0 + kin.arc_to_cable_deltas(l, theta, phi, **GEOM)
    errors = [
        np.abs(kin.chord_cable_lengths(l, theta, phi, a=A, b=B, n_chords=n) - continuous).max()
        for n in (1, 4, 16, 64, 256, 1024)
    ]
    # The chord shortfall shrinks as 1/n^2: a factor of ~16 per fourfold refinement.
    assert all(10 * later < earlier for earlier, later in itertools.pairwise(errors))
    assert errors[-1] < 1e-7
    assert np.all(kin.chord_cable_lengths(l, theta, phi, a=A, b=B, n_chords=8) <= continuous)


def test_single_chord_is_straight_line_between_holes() -> None:
    l, theta, phi = 0.12, 1.9, 4.0
    pose = kin.arc_to_head_pose(l, theta, phi)
    holes = np.column_stack([kin.cable_offsets(A, B), np.zeros(4)])
    head_holes = holes @ pose[:3, :3].T + pose[:3, 3]
    np.testing.assert_allclose(
        kin.chord_cable_lengths(l, theta, phi, a=A, b=B, n_chords=1),
        np.linalg.norm(head_holes - holes, axis=1),
    )


def test_chord_lengths_equal_arc_length_when_straight() -> None:
    lengths = kin.chord_cable_lengths(0.13, 0.0, 2.0, a=A, b=B, n_chords=5)
    np.testing.assert_array_equal(lengths, np.full(4, 0.13))


def test_reel_angles_map_to_paid_out_cable() -> None:
    radius = 0.01
    dpsi = np.random.default_rng(9).uniform(-10.0, 10.0, (50, 4))
    dl = kin.reel_angles_to_cable_deltas(dpsi, reel_radius=radius)
    np.testing.assert_allclose(dl, radius * dpsi)
    np.testing.assert_allclose(kin.cable_deltas_to_reel_angles(dl, reel_radius=radius), dpsi)
    assert kin.cable_deltas_to_reel_angles(-0.005, reel_radius=radius) == pytest.approx(-0.5)


NAN = float("nan")
GOOD_DL = np.full(4, -0.01)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: kin.arc_to_cable_deltas(NAN, 1.0, 0.0, **GEOM), "l must be finite"),
        (lambda: kin.arc_to_cable_deltas(0.1, np.inf, 0.0, **GEOM), "theta must be finite"),
        (lambda: kin.arc_to_cable_deltas(0.1, 1.0, NAN, **GEOM), "phi must be finite"),
        (lambda: kin.arc_to_cable_deltas(0.1, -0.1, 0.0, **GEOM), r"theta must lie in \[0, pi\]"),
        (lambda: kin.arc_to_cable_deltas(0.1, 3.2, 0.0, **GEOM), r"theta must lie in \[0, pi\]"),
        (lambda: kin.arc_to_cable_deltas(0.0, 1.0, 0.0, **GEOM), "l must be > 0"),
        (lambda: kin.arc_to_cable_deltas(0.16, 1.0, 0.0, **GEOM), "l must be <= l0"),
        (lambda: kin.arc_to_cable_deltas(0.1, 1.0, 0.0, a=0.0, b=B, l0=L0), "a must be > 0"),
        (lambda: kin.arc_to_cable_deltas(0.1, 1.0, 0.0, a=A, b=-B, l0=L0), "b must be > 0"),
        (lambda: kin.arc_to_cable_deltas(0.1, 1.0, 0.0, a=A, b=B, l0=0.0), "l0 must be > 0"),
        (lambda: kin.cable_deltas_to_arc([NAN, 0, 0, 0], **GEOM), "dl must be finite"),
        (lambda: kin.cable_deltas_to_arc(np.zeros(3), **GEOM), "last dimension of size 4"),
        (lambda: kin.cable_deltas_to_arc(0.0, **GEOM), "last dimension of size 4"),
        (lambda: kin.cable_deltas_to_arc(GOOD_DL, a=A, b=B, l0=NAN), "l0 must be finite"),
        (lambda: kin.cable_deltas_to_arc([-4 * A, -4 * A, 4 * A, 4 * A], **GEOM), "theta .* > pi"),
        (lambda: kin.cable_deltas_to_arc(np.full(4, 0.01), **GEOM), r"outside \[l_min, l0\]"),
        (
            lambda: kin.cable_deltas_to_arc(np.full(4, -0.1), **GEOM, l_min=0.08),
            r"outside \[l_min, l0\]",
        ),
        (lambda: kin.cable_deltas_to_arc(GOOD_DL, **GEOM, l_min=0.2), "l_min .* must not exceed"),
        (lambda: kin.cable_deltas_to_arc(GOOD_DL, **GEOM, tol=-1.0), "tol must be >= 0"),
        (lambda: kin.arc_to_head_pose(0.1, NAN, 0.0), "theta must be finite"),
        (lambda: kin.arc_to_head_pose(-0.1, 1.0, 0.0), "l must be > 0"),
        (lambda: kin.arc_to_head_pose(0.1, 4.0, 0.0), r"theta must lie in \[0, pi\]"),
        (lambda: kin.head_pose_to_arc(np.eye(3)), r"shape \(\.\.\., 4, 4\)"),
        (lambda: kin.head_pose_to_arc(np.full((4, 4), NAN)), "T must be finite"),
        (lambda: kin.reel_angles_to_cable_deltas(NAN, reel_radius=0.01), "dpsi must be finite"),
        (lambda: kin.reel_angles_to_cable_deltas(1.0, reel_radius=0.0), "reel_radius must be > 0"),
        (lambda: kin.cable_deltas_to_reel_angles(1.0, reel_radius=-1.0), "reel_radius must be > 0"),
        (lambda: kin.cable_deltas_to_reel_angles(np.inf, reel_radius=0.01), "dl must be finite"),
        (lambda: kin.chord_cable_lengths(0.1, 1.0, 0.0, a=A, b=B, n_chords=0), "n_chords"),
        (lambda: kin.chord_cable_lengths(0.1, 1.0, 0.0, a=A, b=B, n_chords=2.5), "n_chords"),
        (lambda: kin.chord_cable_lengths(0.1, 1.0, 0.0, a=A, b=B, n_chords=True), "n_chords"),
        (lambda: kin.chord_cable_lengths(0.1, 1.0, NAN, a=A, b=B, n_chords=3), "phi must be"),
        (lambda: kin.chord_cable_lengths(0.1, 1.0, 0.0, a=NAN, b=B, n_chords=3), "a must be"),
    ],
)
def test_invalid_input_raises(call, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        call()


def test_head_pose_that_is_not_an_arc_raises() -> None:
    pose = kin.arc_to_head_pose(0.12, 1.0, 0.4)
    scaled = pose.copy()
    scaled[:3, :3] *= 1.01
    with pytest.raises(ValueError, match="not orthonormal"):
        kin.head_pose_to_arc(scaled)
    mirrored = pose.copy()
    mirrored[:3, 0] *= -1.0
    with pytest.raises(ValueError, match="reflection"):
        kin.head_pose_to_arc(mirrored)
    twisted = kin.arc_to_head_pose(0.12, 0.0, 0.0)
    twisted[:2, :2] = [[np.cos(0.3), -np.sin(0.3)], [np.sin(0.3), np.cos(0.3)]]
    with pytest.raises(ValueError, match="not a constant-curvature pose"):
        kin.head_pose_to_arc(twisted)
    shifted = pose.copy()
    shifted[2, 3] += 0.01
    with pytest.raises(ValueError, match="not a constant-curvature pose"):
        kin.head_pose_to_arc(shifted)
    at_origin = np.eye(4)
    with pytest.raises(ValueError, match="base origin"):
        kin.head_pose_to_arc(at_origin)
