"""The claw rigs: the claws conform to a 300 mm cylinder (Fig. 1d), and the adsorption test's
pull-off force."""

import numpy as np
import pytest

from springworm_sim.params import with_overrides
from springworm_sim.sim.claw_rig import gaps_on_cylinder, pull_off_force


def test_claw_bends_onto_a_300_mm_cylinder(params):
    """The sheet is compliant enough for the article's Fig. 1d: with every magnet pulling its
    seated force, every magnet reaches a 300 mm steel cylinder ..."""
    assert np.all(gaps_on_cylinder(params) < 2.5e-4)  # every magnet within 0.25 mm


def test_a_stiff_claw_does_not_conform(params):
    """... because the cantilevers bend: a 3 mm sheet leaves the side magnets off the surface."""
    stiff = with_overrides(params, ["claws.sheet_thickness=0.003"])
    assert np.max(gaps_on_cylinder(stiff)) > 6e-4


def test_claw_seats_every_magnet_on_a_300_mm_cylinder_under_the_force_law(params):
    """Article Fig. 1d with the magnets the rollouts simulate: both claws laid on a 300 mm
    steel cylinder pull all ten magnets within 0.25 mm, the furthest drawn in across about
    1 mm against its cantilever (docs/claw.md)."""
    assert np.all(gaps_on_cylinder(params, force_law=True) < 2.5e-4)


def test_a_short_reach_law_leaves_magnets_off_the_cylinder(params):
    """... because the law reaches: with the pull falling to a quarter within 0.1 mm instead of
    0.5 mm a magnet 1 mm off pulls 1 % of its seated force, and some stay off."""
    short = with_overrides(params, ["claws.air_gap_scale=0.0001"])
    assert np.max(gaps_on_cylinder(short, force_law=True)) > 5e-4


def test_the_claw_holds_the_articles_16_n_on_its_500_mm_sphere(params):
    """The adsorption test (500 mm sphere, 3 mm wall): the claw pulled along the surface at its
    end plate comes off at the article's 16 N (within 10 %), tipping about its lower magnets
    well before it would slide; straight off, the five magnets hold far more."""
    drag = pull_off_force(params)
    assert drag == pytest.approx(16.0, rel=0.1)
    assert pull_off_force(params, load="normal") > 2 * drag


def test_adsorption_falls_with_the_curvature_and_vanishes_with_the_magnets_off(params):
    """Flat steel holds more than the RPV head, which holds more than the 500 mm sphere."""
    forces = [pull_off_force(params, radius) for radius in (None, 2.178, 0.25)]
    assert forces[0] > forces[1] > forces[2]
    off = with_overrides(params, ["claws.magnet_force=0"])
    assert pull_off_force(off, None, load="normal") < 0.5  # the worm's inertia over 1 mm
