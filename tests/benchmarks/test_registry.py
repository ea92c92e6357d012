"""The scenario registry: a found gait put in place of the scenarios' own."""


def test_the_suite_runs_under_a_found_gait_where_its_scenarios_run_that_gait():
    """``bench --params best.toml`` with a ``[gait]``: the found options replace the scenarios'
    own where they run a gait of that name, and nothing else changes."""
    from springworm_sim.benchmarks import SCENARIOS, under_gait

    swapped = {s.name: s for s in under_gait(list(SCENARIOS), "turn:contraction=0.03")}
    assert swapped["flat_turn_90"].gait == "turn:angle_deg=90,contraction=0.03"
    forward = {s.name: s.gait for s in under_gait(list(SCENARIOS), "forward:stride=0.05")}
    assert forward["flat_forward"] == forward["wall_forward_0.5kg"] == "forward:stride=0.05"
    untouched = [s for s in SCENARIOS if not s.gait.startswith(("forward", "turn"))]
    assert all(swapped[s.name] == s for s in untouched)
