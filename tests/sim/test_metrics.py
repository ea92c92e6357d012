"""Metrics on scripted trajectories whose answers are known."""

import numpy as np
import pytest

from springworm_sim.scenes.surfaces import Plane, Terrace
from springworm_sim.sim import metrics
from springworm_sim.sim.simulation import Trajectory

FLOOR = Plane(np.zeros(3), np.array([0.0, 0, 1]), np.array([1.0, 0, 0]))


def scripted(
    speed=0.01, turn_rate=0.0, seconds=10.0, lift=0.0, slip=0.0, anchors=("head", "tail")
) -> Trajectory:
    """A worm 0.1 m long moving at ``speed`` along x and turning at ``turn_rate`` (rad/s), in
    2 s phases from t = 1 s held in turn by ``anchors``; the head claw has 5 magnets seated,
    but 2 from 3 s to 5 s, the tail 4 throughout."""
    t = np.arange(0, seconds + 1e-9, 0.01)
    moving = np.clip(t - 1.0, 0, None)  # the gait starts at t = 1 s
    centre = np.column_stack([speed * moving, np.zeros_like(t), 0.04 + lift * (t > 5)])
    yaw = turn_rate * moving
    axis = 0.05 * np.column_stack([np.cos(yaw), np.sin(yaw), np.zeros_like(t)])
    tail, head = centre - axis, centre + axis
    # The claws stay where they are (they hold), unless lifted or slipping.
    claws = {"head": np.tile(head[0], (len(t), 1)), "tail": np.tile(tail[0], (len(t), 1))}
    claws["head"][:, 2] = claws["tail"][:, 2] = lift * (t > 5)
    claws["head"][:, 1] += slip * np.clip(t - 2.0, 0, 1)  # slides sideways while holding
    log = [(1.0 + 2.0 * k, k % 2, anchors[k % 2], "forward") for k in range(5)]
    seated = {"head": np.where((t >= 3.0) & (t < 5.0), 2, 5), "tail": np.full(len(t), 4)}
    cycle_log = [5.0, 9.0]  # each cycle is two 2 s phases
    return Trajectory(
        time=t,
        qpos=np.zeros((len(t), 1)),
        tail=tail,
        head=head,
        claws=claws,
        magnets_on={"head": np.ones(len(t), bool), "tail": np.ones(len(t), bool)},
        seated=seated,
        phase_log=log,
        cycle_log=cycle_log,
        cycles=2,
        start_time=1.0,
        wall_time_s=2.0,
        qpos0=np.zeros(1),
        qpos_final=np.zeros(1),
        controls=np.zeros((0, 1)),
        control_every=5,
    )


def test_straight_line():
    m = metrics.summarise(scripted(speed=0.01), FLOOR)
    assert m["distance_mm"] == pytest.approx(90.0)
    assert m["mean_speed_mm_s"] == pytest.approx(10.0)
    assert m["stride_mm"] == pytest.approx(40.0)  # 4 s between cycle completions
    assert m["heading_change_deg"] == pytest.approx(0.0)
    assert m["real_time_factor"] == pytest.approx(5.0)
    assert not m["fell"] and m["max_slip_mm"] == pytest.approx(0.0)


def test_direction_and_sign():
    m = metrics.summarise(scripted(speed=-0.005), FLOOR, "backward")
    assert m["distance_mm"] == pytest.approx(45.0)
    assert metrics.summarise(scripted(speed=-0.005), FLOOR)["distance_mm"] == pytest.approx(-45)


def test_heading_unwraps_past_a_full_turn():
    m = metrics.summarise(scripted(speed=0.0, turn_rate=np.radians(45)), FLOOR)
    assert m["heading_change_deg"] == pytest.approx(405.0)


def test_slip_and_fall():
    m = metrics.summarise(scripted(slip=0.004), FLOOR)
    assert m["max_slip_mm"] == pytest.approx(4.0, abs=0.05) and not m["fell"]
    assert metrics.summarise(scripted(slip=0.05), FLOOR)["fell"]
    assert metrics.summarise(scripted(lift=0.05), FLOOR)["fell"]


def test_phases_break_the_gait_down():
    """One row per 2 s phase: who held, how far each claw and the heading went, the holding
    claw's slide (the head slides 4 mm sideways from 2 s to 3 s) and the seated magnets."""
    rows = metrics.phases(scripted(speed=0.01, turn_rate=np.radians(1), slip=0.004), FLOOR)
    assert [r["phase"] for r in rows] == [0, 1, 0, 1, 0] and rows[0]["gait"] == "forward"
    assert [r["anchor"] for r in rows] == ["head", "tail", "head", "tail", "head"]
    assert [r["start_s"] for r in rows] == pytest.approx([1, 3, 5, 7, 9])
    assert [r["duration_s"] for r in rows][:4] == pytest.approx([1.99] * 4)
    assert rows[0]["slip_mm"] == pytest.approx(4.0, abs=0.05)  # the head held, and slid
    assert rows[1]["slip_mm"] == pytest.approx(0.0)  # the tail held still
    assert all(r["head_advance_mm"] == pytest.approx(0.0, abs=1e-9) for r in rows[1:])
    assert rows[0]["heading_deg"] == pytest.approx(1.99)  # 1 degree a second since 1 s
    assert rows[1]["heading_deg"] == pytest.approx(3.99)
    assert (rows[1]["head_seated_start"], rows[1]["head_seated_end"]) == (2, 2)
    assert (rows[2]["head_seated_start"], rows[0]["head_seated_end"]) == (5, 5)
    assert {r["tail_seated_start"] for r in rows} == {4}
    assert all(tuple(r) == metrics.PHASE_COLUMNS for r in rows)


def test_a_phase_is_every_sample_from_its_start_to_the_next_phases():
    """Phases shorter than two samples are left out, as are samples before the first phase;
    a whole inspection's tens of thousands of phases over millions of samples cost no
    mask each (one would take tens of GB)."""
    traj = scripted(seconds=10.0)
    starts = [0.5, 1.0, 1.004, 1.013, 3.0, 3.0, 7.255, 9.995]
    traj.phase_log = [(t, k, "head", "forward") for k, t in enumerate(starts)]
    ends = [*starts[1:], traj.time[-1] + 1.0]
    expected = []
    for k, (t0, t1) in enumerate(zip(starts, ends, strict=True)):
        inside = traj.time[(traj.time >= t0) & (traj.time < t1)]
        if len(inside) >= 2:
            expected.append((k, round(inside[0], 3), round(inside[-1] - inside[0], 3)))
    rows = metrics.phases(traj, FLOOR)
    assert [(r["phase"], r["start_s"], r["duration_s"]) for r in rows] == expected
    assert [k for k, *_ in expected] == [0, 3, 5, 6]


def test_a_phase_with_both_claws_off_has_no_holding_claw():
    """A command stream may switch both magnets off (anchor 'none'): nothing holds, so
    nothing slips, and the metrics are still computed."""
    traj = scripted(slip=0.004, anchors=("none", "tail"))
    assert metrics.max_slip(traj, FLOOR) == pytest.approx(0.0)
    assert metrics.phases(traj, FLOOR)[0]["slip_mm"] == 0.0
    assert metrics.summarise(traj, FLOOR)["max_slip_mm"] == pytest.approx(0.0)


def test_standing_on_a_step_is_not_falling():
    """Claws lifted 50 mm are off a floor, but not off a 50 mm step whose top they are on."""
    lifted = scripted(lift=0.05)  # claws at x = -0.05 and +0.05
    top = Terrace(np.zeros(3), np.array([0.0, 0, 1]), np.array([1.0, 0, 0]), -0.1, 0.05)
    assert metrics.summarise(lifted, FLOOR)["fell"]
    assert not metrics.summarise(lifted, top)["fell"]
    # Beyond the edge the height is measured from the step's top, before it from the floor.
    np.testing.assert_allclose(top.height(np.array([[-0.2, 0, 0.05], [0.0, 0, 0.05]])), [0.05, 0.0])
    # A claw seated on the top, 7 mm up, with its centre 1 mm short of the edge, is on the
    # steel (the 30 mm step's rollout was declared fallen so); 40 mm short, it is off it.
    np.testing.assert_allclose(
        top.height(np.array([[-0.101, 0, 0.057], [-0.14, 0, 0.057]])),
        [np.hypot(0.001, 0.007), np.hypot(0.04, 0.007)],
    )


def test_crossed_needs_both_claws_past_the_edge():
    traj = scripted(speed=0.01)  # claws stay put at x = -0.05 and +0.05
    assert metrics.crossed(traj, FLOOR, None) is None
    assert metrics.crossed(traj, FLOOR, -0.1) is True
    assert metrics.crossed(traj, FLOOR, 0.0) is False  # the tail claw is still behind


def test_curved_surfaces_measure_along_the_surface():
    from springworm_sim.scenes.surfaces import Sphere, VerticalCylinder

    pipe = VerticalCylinder(np.zeros(3), 0.31)
    p0 = np.array([0.35, 0.0, 0.2])
    assert pipe.advance(p0, p0 + np.array([0, 0, 0.1]), "forward") == pytest.approx(0.1)
    left = pipe.left(p0)  # the worm's left at the start, seen from outside with its head up
    p1 = np.array([0.35 * np.cos(0.2), 0.35 * np.sin(0.2) * np.sign(left[1]), 0.2])
    assert pipe.advance(p0, p1, "left") == pytest.approx(0.2 * 0.31)
    ball = Sphere(np.zeros(3), 2.0)
    a, b = np.radians(30), np.radians(25)
    q0, q1 = (2.0 * np.array([np.sin(x), 0.0, np.cos(x)]) for x in (a, b))
    assert ball.advance(q0, q1, "forward") == pytest.approx(2.0 * (a - b))  # up, to the pole
    assert ball.height(q0 * 1.01) == pytest.approx(0.02)
