"""The fault specs: every kind parses with its defaults, its spec reads back as itself, and bad
specs are refused in one line naming the option and the allowed values."""

import pytest

from springworm_sim.faults import FAULTS, parse_fault, parse_faults
from springworm_sim.params import ParamError


@pytest.mark.parametrize("kind", list(FAULTS))
def test_every_fault_parses_with_its_defaults_and_reads_back(kind):
    fault = parse_fault(kind)
    assert fault.kind == kind
    assert [k for k, _ in fault.values] == list(FAULTS[kind].options)
    assert parse_fault(fault.spec) == fault


def test_the_issues_examples_parse_as_given():
    specs = [
        "dead-magnet:claw=head,index=2",
        "weak-magnet:claw=tail,index=0,fraction=0.5",
        "stuck-relay:claw=tail,state=off,at=10",
        "slack-cable:cable=1,length=0.003",
        "broken-cable:cable=2,at=5",
        "reel-backlash:angle_deg=4",
        "imu-noise:angle_deg=2",
        "paint:gap=0.0003",
        "friction:scale=0.7",
        "push:force=2,at=8,direction=x",
    ]
    faults = parse_faults(specs)
    assert faults[0]["claw"] == "head" and faults[0].index("index") == 2
    assert faults[3].number("length") == 0.003
    assert faults[9]["direction"] == "x" and faults[9].number("force") == 2.0


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("no-such-fault", "unknown fault 'no-such-fault'; allowed: dead-magnet, weak-magnet"),
        ("dead-magnet:magnet=1", "unknown option 'magnet'; allowed: claw, index"),
        ("dead-magnet:index=5", "index must be in [0, 4], got 5"),
        ("dead-magnet:index=1.5", "index must be a whole number, got 1.5"),
        ("dead-magnet:claw=middle", "claw must be head or tail, got 'middle'"),
        ("slack-cable:cable=0", "cable must be in [1, 4], got 0"),
        ("friction:scale=nan", "scale must be in [0.05, 2], got nan"),
        ("push:direction=up", "direction must be x or y or z or -x or -y or -z, got 'up'"),
        ("paint:gap", "expected key=value, got 'gap'"),
    ],
)
def test_bad_fault_specs_are_refused_in_one_line(spec, message):
    with pytest.raises(ParamError) as err:
        parse_fault(spec)
    assert str(err.value).startswith(f"--fault {spec}: {message}")
