"""Parameters: the defaults reproduce the article, and every bad input names its field."""

import dataclasses
import math

import pytest

from springworm_sim.params import (
    ParamError,
    Params,
    describe,
    from_dict,
    load_params,
    save_params,
    with_overrides,
)


def test_defaults_reproduce_the_article():
    p = Params()
    claw_mass = p.masses.claw()
    assert p.masses.total == pytest.approx(0.670)
    assert p.masses.head == pytest.approx(0.283)
    assert p.tail_mass > claw_mass  # the tail plate carries its claw
    # The article's 16 N on its 500 mm sphere is the claw rig's to check (test_model).
    assert p.claws.magnet_diameter == pytest.approx(0.020)
    # 85 rpm on a 2 mm reel: two 34 mm strokes a cycle give about 8.9 mm/s (the crawl's pace
    # is test_locomotion's to check).
    assert p.cables.max_cable_speed == pytest.approx(85 * 2 * math.pi / 60 * 0.002)
    assert p.cables.max_cable_speed / 2 == pytest.approx(8.9e-3, rel=0.01)
    assert p.claws.relay_delay == pytest.approx(0.012)
    assert p.backbone.precompression == pytest.approx(0.0173)
    assert p.claws.sheet_thickness == pytest.approx(0.0007)


def test_magnet_pull_falls_with_the_air_gap_and_the_curvature():
    c = Params().claws
    flat = c.pull_fraction(0.0, 0.0)
    assert flat == pytest.approx(1.0)
    assert c.pull_fraction(c.air_gap_scale, 0.0) == pytest.approx(0.25)
    # A small DC holding magnet's curve: about half at 0.2 mm, a tenth at 1 mm.
    assert c.pull_fraction(2e-4, 0.0) == pytest.approx(0.51, abs=0.01)
    assert c.pull_fraction(1e-3, 0.0) == pytest.approx(0.11, abs=0.01)
    assert c.pull_fraction(0.0, 1 / 2.178) < flat  # a gentle sphere: a little less
    # The 500 mm sphere: the 10 mm face stands off 0.1 mm on average.
    assert c.pull_fraction(0.0, 1 / 0.25) == pytest.approx(1 / 1.2**2)
    assert c.pull_fraction(c.contact_gap, 0.0) < 0.013  # little worth simulating beyond


def test_every_parameter_has_a_unit_a_source_and_a_reason():
    rows = list(describe())
    n_fields = sum(
        len(dataclasses.fields(getattr(Params(), g.name))) for g in dataclasses.fields(Params)
    )
    assert len(rows) == n_fields
    for name, _value, unit, source, why in rows:
        assert unit and why, name
        assert source in ("article", "derived", "assumed", "calibrated"), name


def test_parameters_are_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        Params().backbone.segments = 3  # type: ignore[misc]


@pytest.mark.parametrize(
    ("override", "message"),
    [
        ("backbone.segments=0", r"backbone\.segments: must be in \[2, 60\]"),
        ("backbone.segments=ten", r"backbone\.segments: expected an integer"),
        ("backbone.segments=2.5", r"backbone\.segments: expected an integer"),
        ("claws.magnet_force=-1", r"claws\.magnet_force: must be in \[0, 100\] N"),
        ("claws.magnet_force=nan", r"claws\.magnet_force: expected a finite number"),
        ("sim.integrator=verlet", r"sim\.integrator: must be one of discrete"),
        ("backbone.coils=3", r"unknown parameter backbone\.coils; allowed:"),
        ("spring.segments=3", r"unknown parameter group 'spring'"),
        ("segments=3", r"expected GROUP\.FIELD=VALUE"),
        ("backbone.segments", r"expected GROUP\.FIELD=VALUE"),
        ("masses.total=0.3", r"masses\.total: .* leaves .* for the tail assembly"),
    ],
)
def test_bad_overrides_name_the_field(override, message):
    with pytest.raises(ParamError, match=message) as info:
        with_overrides(Params(), [override])
    assert "\n" not in str(info.value)


def test_overrides_apply_one_value_at_a_time():
    p = with_overrides(Params(), ["backbone.segments=8", "contact.friction=0.7"])
    assert p.backbone.segments == 8 and p.contact.friction == 0.7
    assert p.claws == Params().claws


def test_toml_round_trip(tmp_path):
    p = with_overrides(Params(), ["backbone.segments=12", "sim.timestep=0.0005"])
    path = tmp_path / "p.toml"
    save_params(p, path)
    assert load_params(path) == p


def test_partial_file_keeps_defaults(tmp_path):
    path = tmp_path / "p.toml"
    path.write_text("[backbone]\nsegments = 6\n")
    p = load_params(path)
    assert p.backbone.segments == 6 and p.cables == Params().cables


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[backbone]\nsegments = 'x'\n", r"backbone\.segments: expected an integer"),
        ("[backbone]\nwire = 1\n", r"unknown parameter backbone\.wire"),
        ("[robot]\nx = 1\n", r"unknown parameter group 'robot'"),
        ("backbone = 3\n", r"backbone: expected a table"),
        ("[backbone\n", r"not valid TOML"),
    ],
)
def test_bad_files_name_the_file_and_field(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ParamError, match=message):
        load_params(path)


def test_missing_file_is_named(tmp_path):
    with pytest.raises(ParamError, match=r"nope\.toml: parameter file not found"):
        load_params(tmp_path / "nope.toml")


def test_cross_field_checks():
    with pytest.raises(ParamError, match=r"backbone\.plate_x/plate_y"):
        from_dict({"backbone": {"plate_x": 0.03}})
    with pytest.raises(ParamError, match=r"backbone\.active_coils: solid length"):
        from_dict({"backbone": {"active_coils": 35.0}})
