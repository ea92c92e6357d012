"""Seeing each ring point twice: covers counted by station, and the greedy cover's demands."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from springworm_sim.mission.redundancy import Multicover

# Looks 0 and 1 from station 0, look 2 from station 1, look 3 from station 2 where the worm
# turns all round (sure); points 0 to 3.
SEEN = np.array(
    [
        [1, 1, 0, 0],
        [1, 0, 0, 0],
        [0, 1, 1, 0],
        [0, 0, 0, 1],
    ],
    bool,
)
PROBLEM = Multicover(SEEN, np.array([0, 0, 1, 2]), np.array([False, False, False, True]))


def test_two_looks_from_one_station_are_one_cover_from_two_stations_two():
    assert PROBLEM.covers(np.array([0, 1])).tolist() == [1, 1, 0, 0]
    assert PROBLEM.covers(np.array([0, 2])).tolist() == [1, 2, 1, 0]


def test_a_look_where_the_worm_turns_all_round_counts_twice():
    assert PROBLEM.covers(np.array([3])).tolist() == [0, 0, 0, 2]


def test_the_demand_is_what_all_the_looks_can_give_up_to_the_number_wanted():
    assert PROBLEM.demand(2).tolist() == [1, 2, 1, 2]
    assert PROBLEM.demand(1).tolist() == [1, 1, 1, 1]


def test_a_look_the_others_make_redundant_is_dropped():
    """Look 1 adds nothing to look 0 (same station, fewer points); look 2 gives point 1 its
    second cover and point 2 its first."""
    assert PROBLEM.needed([0, 1, 2], PROBLEM.demand(2)) == [0, 2]


def test_a_greedy_cover_counts_the_second_cover_only_from_another_station():
    cover = PROBLEM.start(np.array([0]), PROBLEM.demand(2))
    assert cover.gains(np.array([1, 2, 3])).tolist() == [0, 2, 2]
    cover.add(2)
    assert cover.covers.tolist() == [1, 2, 1, 0]


@settings(max_examples=60, deadline=None)
@given(
    seen=st.lists(st.lists(st.booleans(), min_size=6, max_size=6), min_size=1, max_size=8),
    data=st.data(),
)
def test_taking_every_look_of_positive_gain_meets_every_demand(seen, data):
    """The greedy cover's promise: while a point is short of its demand some look adds to
    it, so taking the best look until none gains meets every demand, and its running count
    agrees with ``covers``."""
    seen = np.array(seen, bool)
    n = len(seen)
    site = np.array(data.draw(st.lists(st.integers(0, 2), min_size=n, max_size=n)))
    sure = np.array(data.draw(st.lists(st.booleans(), min_size=n, max_size=n)))
    problem = Multicover(seen, site, sure)
    demand = problem.demand(2)
    cover, chosen, every = problem.start(np.zeros(0, int), demand), [], np.arange(n)
    while (gain := cover.gains(every)).max() > 0:
        chosen.append(int(np.argmax(gain)))
        cover.add(chosen[-1])
    covers = problem.covers(np.array(chosen, int))
    assert (covers >= demand).all()
    assert (cover.covers == np.minimum(covers, demand)).all()
    needed = problem.needed(chosen, demand)
    assert set(needed) <= set(chosen)
    assert (problem.covers(np.array(needed, int)) >= demand).all()
