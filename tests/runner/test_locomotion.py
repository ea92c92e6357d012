"""Gaits on flat ground and on the wall: headway, turning, holding, and the negative controls."""

import math

import numpy as np
import pytest

from springworm_sim.control.gaits import ANGLE_RESOLUTION, YAW_LEFT, YAW_RIGHT, build_gait
from springworm_sim.control.remote import parse_commands
from springworm_sim.interfaces import Observation
from springworm_sim.params import ParamError, SimulationError, with_overrides
from springworm_sim.runner.rollout import rollout
from springworm_sim.scenes import build_scene
from springworm_sim.sim import metrics
from springworm_sim.sim.simulation import Simulation


def run(params, scene: str, gait: str, seconds: float, seed: int = 0, payload: float = 0.0):
    sc = build_scene(scene, params, payload)
    controller = build_gait(gait, params)
    traj = rollout(sc, controller, seconds, progress=False, seed=seed)
    return traj, metrics.summarise(traj, sc.surface, controller.direction)


def test_forward_crawls_at_the_articles_pace(params):
    _, m = run(params, "flat", "forward", 10.0)
    assert m["cycles"] >= 2 and not m["fell"]
    assert m["stride_mm"] == pytest.approx(34, abs=4)
    assert m["mean_speed_mm_s"] == pytest.approx(8.9, rel=0.15)
    assert abs(m["heading_change_deg"]) < 3


def test_backward_crawls_backwards(params):
    _, m = run(params, "flat", "backward", 8.0)
    assert m["distance_mm"] > 50 and not m["fell"]


def test_lateral_moves_sideways(params):
    _, m = run(params, "flat", "lateral:direction=right", 22.0)
    assert m["distance_mm"] > 20 and not m["fell"]
    assert m["heading_change_deg"] == pytest.approx(-90, abs=10)


def test_pitch_lifts_the_head(params):
    rises = {}
    for angle in (10, 20):
        traj, m = run(params, "flat", f"pitch:angle_deg={angle}", 3.0)
        rises[angle] = traj.claws["head"][:, 2].max() - traj.claws["head"][0, 2]
        assert not m["fell"] and abs(m["distance_mm"]) < 5
    # 20 degrees would lift a weightless head claw 26 mm; the 283 g head sags it to about 9
    # (10 degrees: about 6).
    assert rises[20] > 0.005 and rises[20] > rises[10] + 0.002


def test_climb_step_lifts_the_moving_claw(params):
    """Lift-and-reach: the tail, moving first, pitches up 45 degrees before it travels (46 mm
    up within 4 s); the plain crawl's claws stay on the floor."""
    traj, _ = run(params, "flat", "climb-step", 4.0)
    assert traj.claws["tail"][:, 2].max() - traj.claws["tail"][0, 2] > 0.03


@pytest.mark.parametrize(
    ("gait", "seconds", "metric", "at_least"),
    [
        ("climb-step", 14.0, "distance_mm", 35.0),  # lift-and-reach: the claws come down (50 mm)
        ("cross-ditch", 10.0, "distance_mm", 40.0),  # the bridging crawl, lifted 15 degrees (57 mm)
        ("spin", 8.0, "heading_change_deg", 90.0),  # the first cycles of the spin (122 degrees)
    ],
)
def test_every_other_gait_makes_headway_on_flat_ground(params, gait, seconds, metric, at_least):
    """The obstacle gaits still crawl where there is no obstacle, and the spin turns."""
    _, m = run(params, "flat", gait, seconds)
    assert m[metric] > at_least and not m["fell"], m


def test_hold_stays_put_on_flat_ground(params):
    _, m = run(params, "flat", "hold", 2.0)
    assert abs(m["distance_mm"]) < 0.5 and m["max_slip_mm"] < 0.5 and not m["fell"]


def test_turn_closes_the_loop_on_heading(params):
    _, m = run(params, "flat", "turn:angle_deg=-30", 12.0)
    assert m["heading_change_deg"] == pytest.approx(-30, abs=5)
    assert not m["fell"]


@pytest.mark.parametrize(
    ("headings", "cycles"),
    [
        # 85 after the sixth cycle is no nearer than 85 after the fifth: a small correction that
        # gains nothing ends the turn (on a wall each swing sags by more than it, and the loop went
        # on for six cycles).
        ([0.0, 20.0, 40.0, 60.0, 80.0, 85.0, 85.0, 90.0], 6),
        # Still 20 degrees short after a cycle that gained nothing: a large shortfall is tried
        # again.
        ([0.0, 20.0, 40.0, 60.0, 70.0, 70.0, 90.0], 6),
        # 5 degrees past the target: an overshoot under half a turning step ends the turn (on a
        # pipe the hanging worm twists the holding claw on, and a swing back went the same way).
        ([0.0, 20.0, 40.0, 60.0, 80.0, 95.0, 90.0], 5),
        # 15 degrees past it: a large overshoot is corrected.
        ([0.0, 20.0, 40.0, 60.0, 80.0, 105.0, 90.0], 6),
    ],
)
def test_turn_stops_when_a_small_correction_brings_it_no_closer(params, headings, cycles):
    controller = build_gait("turn:angle_deg=90", params)
    k = 0
    while not controller.finished and k < 200_000:
        obs = Observation(_yawed(headings[min(controller.cycles, len(headings) - 1)]))
        controller(k * 0.001, 0.001, obs)
        k += 1
    assert controller.finished
    assert controller.cycles == cycles


def test_wall_hold_keeps_the_worm(params):
    traj, m = run(params, "wall", "hold", 2.0)
    assert not m["fell"] and m["max_slip_mm"] < 1.0
    assert np.linalg.norm(traj.tail[-1] - traj.tail[0]) < 0.002  # settle included


def test_a_wall_without_friction_lets_the_worm_slide_down(params):
    """Negative control: the magnets pull the claws onto the steel, but friction holds the worm
    up; at 0.02 it slides down the wall in the settle and is counted as fallen."""
    traj, m = run(with_overrides(params, ["contact.friction=0.02"]), "wall", "hold", 2.0)
    assert traj.tail[0, 2] - traj.tail[:, 2].min() > 0.05
    assert m["fell"]


def test_wall_forward_climbs_by_pressing_the_free_claw_on(params):
    """On the wall the free claw swings off; the gait pitches it back until its magnets sense
    the steel before gripping (closed loop on the claw's contact)."""
    _, m = run(params, "wall", "forward", 9.0)
    assert m["distance_mm"] > 50 and not m["fell"]


def test_wall_climb_with_payload_draws_the_landed_head_in(params):
    """With 0.5 kg on its back the spring bends off the wall and the head lands nose-in on one
    magnet; drawn in with both claws on, it seats before the tail lets go, so the head does
    not slide down the wall while it holds alone (10 mm a cycle without the draw-in)."""
    _, m = run(params, "wall", "forward", 8.5, payload=0.5)
    assert m["cycles"] >= 1 and not m["fell"]
    assert m["max_slip_mm"] < 4.0
    assert m["distance_mm"] > 25  # and it climbs (38 mm): a stride, less what sags


def test_wall_with_three_kilograms_makes_no_headway(params):
    """Negative control: 3 kg is far more than 16 N of magnets can carry up a wall."""
    _, m = run(params, "wall", "forward", 6.0, payload=3.0)
    assert m["fell"] or m["distance_mm"] < 0


@pytest.mark.parametrize("scene", ["pipe", "sphere"])
def test_curved_surfaces_are_climbed(params, scene):
    _, m = run(params, scene, "forward", 6.0)
    assert m["distance_mm"] > 25 and not m["fell"]


def test_the_sphere_climb_carries_a_kilogram(params):
    """Article: 1 kg carried on the 2178 mm sphere (the RPV head's, 6 mm wall) without slip."""
    _, m = run(params, "sphere", "forward", 8.0, payload=1.0)
    assert m["cycles"] >= 1 and not m["fell"]
    assert m["max_slip_mm"] < 2.0
    assert m["distance_mm"] > 25


def test_wall_with_magnets_off_falls(params):
    """Negative control: without its magnets the worm cannot stay on a vertical wall."""
    off = with_overrides(params, ["claws.magnet_force=0"])
    traj, m = run(off, "wall", "hold", 2.0)
    assert m["fell"]
    assert traj.tail[-1, 2] < traj.tail[0, 2] - 0.05  # it dropped


def test_same_seed_is_bit_identical_and_seeds_differ(params):
    a, _ = run(params, "flat", "forward", 1.0, seed=3)
    b, _ = run(params, "flat", "forward", 1.0, seed=3)
    c, _ = run(params, "flat", "forward", 1.0, seed=4)
    assert np.array_equal(a.qpos, b.qpos)
    assert not np.array_equal(a.qpos, c.qpos)


@pytest.mark.parametrize("field", ["qpos", "qvel"])
def test_a_state_that_mujoco_resets_is_reported_as_diverged(params, field):
    """MuJoCo resets a NaN state to rest, finite again: the warning it counts is what tells."""
    sim = Simulation(build_scene("flat", params))
    getattr(sim.data, field)[7] = np.nan  # the first joint past the free root
    with pytest.raises(SimulationError, match="diverged"):
        sim.advance(sim.record_every + 1)
    assert np.all(np.isfinite(sim.data.qpos))


def test_reels_respect_the_motor_speed_and_angle_resolution(params):
    controller = build_gait("turn:angle_deg=31", params)
    obs = Observation(np.eye(3))
    dt, previous, peak = 0.001, np.zeros(4), 0.0
    for k in range(4000):
        reels = controller(k * dt, dt, obs).reel_angles
        peak = max(peak, float(np.max(np.abs(reels - previous))) / dt)
        previous = reels
    limit = params.cables.motor_speed_rpm * 2 * math.pi / 60
    assert peak == pytest.approx(limit, rel=1e-6)  # the swing runs the fastest reel at 85 rpm
    phase = controller.phases[0]
    targets = controller.reel_targets(phase)
    quantised = round(phase.theta / ANGLE_RESOLUTION) * ANGLE_RESOLUTION
    # The reels' differential is the quantised bending angle: theta = (dl1+dl2-dl3-dl4)/(4a).
    dl = targets * params.cables.reel_radius
    theta = abs(dl[0] + dl[1] - dl[2] - dl[3]) / (4 * params.cables.hole_x)
    assert theta == pytest.approx(quantised, abs=1e-9)


def _yawed(angle_deg: float) -> np.ndarray:
    """Tail axes turned by ``angle_deg`` to the left about the start's up (y0)."""
    a = math.radians(angle_deg)
    return np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])


@pytest.mark.parametrize("remote", [False, True])
@pytest.mark.parametrize(
    ("gait", "drift_deg", "steer"),
    [
        ("forward", 5.0, YAW_RIGHT),
        ("forward", -7.0, YAW_LEFT),
        ("backward", 5.0, YAW_LEFT),
        ("forward", 1.0, None),
    ],
)
def test_crawl_steers_back_to_its_start_heading(params, gait, drift_deg, steer, remote):
    """The tail IMU says the worm has drifted: the cycle's swing bends back by the drift (a
    drift under the 2-degree resolution is left alone), in the automatic gait and in a remote
    `forward N` / `backward N` alike."""
    controller = (
        parse_commands([f"{gait} 3"], params).steps[0] if remote else build_gait(gait, params)
    )
    controller(0.0, 0.001, Observation(np.eye(3)))  # the start heading
    drifted = Observation(_yawed(drift_deg))
    k = 1
    while not controller.current_phase.cycle_end:
        controller(k * 0.001, 0.001, drifted)
        k += 1
    phase = controller.current_phase
    if steer is None:
        assert phase.theta == 0.0
    else:
        assert phase.phi == steer and math.degrees(phase.theta) == pytest.approx(abs(drift_deg))


@pytest.mark.parametrize(("seated", "presses"), [(2, True), (3, False)])
def test_crawl_first_presses_both_claws_until_seated(params, seated, presses):
    """A claw with magnets in range but fewer than three seated (tilted on a tight curve) makes
    the crawl pitch towards the surface before the first stride; seated claws start at once."""
    controller = build_gait("forward", params)
    obs = Observation(np.eye(3), magnets_seated={"head": seated, "tail": 5})
    first = None
    for k in range(2000):
        reels = controller(k * 0.001, 0.001, obs).reel_angles
        if controller.current_phase is not controller.phases[0]:
            break
        first = reels
    pressed = not np.allclose(first, 0.0)
    assert pressed == presses


def test_a_turn_takes_its_contraction_and_landing_from_its_options(params):
    turn = build_gait("turn:angle_deg=10,contraction=0.017,min_seated=3", params)
    assert (turn.config.turn_contraction, turn.config.turn_min_seated) == (0.017, 3)
    turn(0.0, 0.001, Observation(np.eye(3)))
    assert all(p.contraction == 0.017 and p.min_seated == 3 for p in turn.phases)


@pytest.mark.parametrize(
    ("gait", "message"),
    [
        ("fly", "unknown gait 'fly'"),
        ("turn:angle=3", "unknown option 'angle'"),
        ("forward:stride=1", r"stride must be in \[0.002, 0.05\]"),
        ("turn:angle_deg=x", "angle_deg must be a number"),
        ("turn:90", "expected key=value"),
        ("turn:min_seated=6", r"min_seated must be in \[1, 5\]"),
        ("spin:min_seated=2.5", "min_seated must be a whole number"),
        ("turn:contraction=0.05", r"contraction must be in \[0, 0.04\]"),
    ],
)
def test_bad_gaits_are_refused(params, gait, message):
    with pytest.raises(ParamError, match=message):
        build_gait(gait, params)


@pytest.mark.parametrize(("scene", "heading"), [("wall", 30.0), ("pipe", -30.0)])
def test_a_start_heading_turns_the_worm_on_the_surface(params, scene, heading):
    """``heading_deg`` starts the worm turned on the wall, or along a helix on the pipe, with
    both claws on the steel: it holds there, at the heading asked for."""
    traj, m = run(params, f"{scene}:heading_deg={heading:g}", "hold", 1.0)
    start = build_scene(f"{scene}:heading_deg={heading:g}", params).surface
    assert math.degrees(metrics.heading(traj, start)[0]) == pytest.approx(heading, abs=1.0)
    assert not m["fell"] and abs(m["heading_change_deg"]) < 1.0
    assert min(int(traj.seated[c][-1]) for c in traj.seated) >= 2


@pytest.mark.parametrize(
    ("scene", "message"),
    [
        ("moon", "unknown scene 'moon'"),
        ("wall:height=1", "unknown option 'height'"),
        ("wall:start_height=-1", "must be > 0"),
        ("flat:x=1", "allowed: none"),
        ("pipe:heading_deg=120", r"heading_deg must be in \[-90, 90\]"),
        ("sphere:start_deg=200", "start_deg must be > 0 and <= 90"),
    ],
)
def test_bad_scenes_are_refused(params, scene, message):
    with pytest.raises(ParamError, match=message):
        build_scene(scene, params)
