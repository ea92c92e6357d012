"""Seeing each ring point twice: a set multicover whose second cover must come from elsewhere.

A look planned at a tight station (where the worm cannot turn all round) fails in flight when
the worm, standing off its station, cannot turn to it: the pilot skips it. A point the plan
sees from one tight station only is lost with that look. A look from where the worm turns all
round is not skipped, and the worm standing off one station does not stand off another the
same way. So a point counts as covered twice when a ``sure`` look sees it, or looks from two
stations (``site``) do; the survey asks each point for as many covers as its looks can give
it, up to the number wanted (its ``demand``), and a choice of looks is enough when every point
has its demand. Two stations are distinct or not, so a greedy cover always reaches every
demand: while a point has one cover and could have two, a look that gives it the second is
left to take.

Pure arrays: looks (n) imaging ring points (p), each from a station.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Multicover:
    """Looks (``seen``: n looks x p points), the station each is made from (``site``, n) and
    whether it counts as two covers on its own (``sure``, n)."""

    seen: np.ndarray
    site: np.ndarray
    sure: np.ndarray

    def demand(self, wanted: int) -> np.ndarray:
        """(p,) the covers, up to ``wanted`` (1 or 2), each point can have (0 where no look
        sees it)."""
        demand: np.ndarray = np.minimum(self.covers(np.arange(len(self.seen))), wanted)
        return demand

    def covers(self, looks: np.ndarray) -> np.ndarray:
        """(p,) how many covers (0, 1 or 2) these looks give each point."""
        return _covers(*self._tally(np.asarray(looks, int)))

    def _tally(self, looks: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """How many of these looks see each point from each station (stations x p), and how
        many sure ones do (p,)."""
        stations = np.zeros((self.site.max(initial=0) + 1, self.seen.shape[1]), int)
        np.add.at(stations, self.site[looks], self.seen[looks])
        return stations, self.seen[looks[self.sure[looks]]].sum(axis=0)

    def needed(self, chosen: list[int], demand: np.ndarray) -> list[int]:
        """The chosen looks less those the others make redundant (every point keeps the covers
        they give it, up to its ``demand``), the last first; sorted."""
        stations, sure = self._tally(np.array(chosen, int))
        target = np.minimum(_covers(stations, sure), demand)
        kept = list(chosen)
        for look in chosen[::-1]:
            seen, site = self.seen[look], self.site[look]
            stations[site] -= seen
            sure -= seen * self.sure[look]
            if (_covers(stations, sure) >= target).all():
                kept.remove(look)
            else:
                stations[site] += seen
                sure += seen * self.sure[look]
        return sorted(kept)

    def start(self, looks: np.ndarray, demand: np.ndarray) -> Cover:
        """A greedy cover under way from these looks, towards ``demand``."""
        p = self.seen.shape[1]
        cover = Cover(self, np.asarray(demand), np.zeros(p, int), np.full(p, -1))
        for look in looks:
            cover.add(int(look))
        return cover


@dataclass
class Cover:
    """A greedy multicover under way (``add`` takes a look): each point's covers so far, up to
    its ``demand``, and while it has one, the station that gave it."""

    problem: Multicover
    demand: np.ndarray
    covers: np.ndarray
    station: np.ndarray

    def gains(self, candidates: np.ndarray) -> np.ndarray:
        """(c,) how many covers each candidate look would add, towards the demand."""
        todo = np.flatnonzero(self.covers < self.demand)
        site, sure = self.problem.site[candidates], self.problem.sure[candidates]
        seen = self.problem.seen[np.ix_(candidates, todo)]
        fresh = self.covers[todo] == 0
        first = np.where(sure[:, None] & (self.demand[todo] >= 2), 2, 1)
        second = sure[:, None] | (site[:, None] != self.station[todo])
        gains: np.ndarray = (seen * np.where(fresh, first, second)).sum(axis=1)
        return gains

    def add(self, look: int) -> None:
        """Take ``look`` into the cover."""
        site, sure = self.problem.site[look], self.problem.sure[look]
        seen = self.problem.seen[look] & (self.covers < self.demand)
        fresh = seen & (self.covers == 0)
        second = seen & (self.covers == 1) & (sure | (self.station != site))
        self.covers[second] = 2
        self.covers[fresh] = np.minimum(self.demand[fresh], 2 if sure else 1)
        self.station[fresh] = site


def _covers(stations: np.ndarray, sure: np.ndarray) -> np.ndarray:
    """(p,) the covers (0, 1 or 2) of looks seeing each point from so many of each station
    (stations x p), so many of them sure (p,)."""
    count = (stations > 0).sum(axis=0)
    covers: np.ndarray = np.where((count >= 2) | (sure > 0), 2, np.minimum(count, 1))
    return covers
