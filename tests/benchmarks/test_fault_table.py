"""The robustness table: what physics expects from the model's own figures, and runs that
agree with it where it is clear."""

import dataclasses

import pytest

from springworm_sim.benchmarks.faults import (
    CASES,
    TABLE_FAULTS,
    FaultJob,
    claw_pull,
    expect,
    run_row,
    run_table,
)
from springworm_sim.faults import parse_faults
from springworm_sim.params import Params

PARAMS = Params()
CASE = {c.name: c for c in CASES}


def test_the_claws_pull_under_a_fault_is_the_sum_of_its_magnets():
    assert claw_pull(PARAMS, (), 0.0) == pytest.approx(5 * 12.8)
    dead = parse_faults(["dead-magnet:claw=head,index=2"])
    assert claw_pull(PARAMS, dead, 0.0) == pytest.approx(4 * 12.8)
    paint = parse_faults(["paint:gap=0.0005"])  # the law's g0: a quarter of the pull
    assert claw_pull(PARAMS, paint, 0.0) == pytest.approx(64.0 / 4)


@pytest.mark.parametrize(
    ("case", "fault", "survives"),
    [
        ("flat crawl", "paint:gap=0.0003", True),  # level: gravity holds it
        ("wall 0.5 kg", "none", True),
        ("wall 0.5 kg", "paint:gap=0.0003", False),  # 25 N against the 59 N that falls
        ("wall 0.5 kg", "dead-magnet:claw=head,index=2", None),  # 51 N: near the bracket
        ("pipe", "dead-magnet:claw=head,index=2", True),  # the pipe's worm is lighter
        ("sphere 1 kg", "friction:scale=0.7", True),
        ("sphere 1 kg", "paint:gap=0.0003", False),  # the 1 kg payload's moment is larger
        ("wall 0.5 kg", "push:force=2,at=8,direction=x", None),  # 2 N off the wall
        ("flat crawl", "broken-cable:cable=2,at=5", True),  # level: gravity holds it
        ("wall 0.5 kg", "broken-cable:cable=2,at=5", None),  # three cables until noticed
        ("pipe", "stuck-relay:claw=tail,state=off,at=10", True),  # the supervisor holds it
    ],
)
def test_what_physics_expects(case, fault, survives):
    faults = () if fault == "none" else parse_faults([fault])
    assert expect(CASE[case], faults, PARAMS).survives is survives


def test_the_wall_climb_on_paint_falls_as_expected():
    case = dataclasses.replace(CASE["wall 0.5 kg"], duration=8.0)  # it falls in the first stride
    row = run_row(FaultJob(case, "paint:gap=0.0003", PARAMS))
    assert row["expected_survived"] is False and row["survived"] is False
    assert row["agrees"] is True and row["faults_detected"] == []


@pytest.mark.benchmark
def test_every_clear_row_of_the_table_agrees():
    rows = run_table(PARAMS, progress=False)
    assert len(rows) == len(CASES) * len(TABLE_FAULTS)
    wrong = [(r["scenario"], r["fault"]) for r in rows if r["agrees"] is False]
    assert not wrong
