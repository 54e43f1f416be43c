"""The build's draw weights per target stratum, in waves: the houses are taken in their order
in waves (`episodes.strata_waves`), and each wave's houses draw with weights fitted so that the
build's episodes per stratum come to the pool's shares, given what the houses before it gave.

Why waves: a house whose objects of one stratum all fail the Done view's rules (every small
thing on top hidden in a shelf, every wall object too high) draws another stratum instead, so
the strata the rules refuse most fall short of the pool's shares (on 300 houses, a single wave
gave 40% of targets under 0.3 m against the pool's 47%). How often each stratum's draw fails is
known only from the houses already made; a wave's weights take it from the waves before it
and ask the houses left for what the build still lacks. The waves are fixed by the houses'
order alone, so the weights, and the outputs, are the same for any number of workers."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field

from pipeline.episodes.base import HouseEpisodes
from pipeline.episodes.targets import Stratum

# the share of a stratum's due a wave still asks for when the build already has its share
# (a weight of 0 would never draw it, even in a house holding nothing else)
LEAST_ASK = 0.01


def fit_stratum_weights(counts: dict[Stratum, float],
                        houses_strata: Sequence[tuple[int, frozenset[Stratum]]],
                        rounds: int = 200) -> dict[Stratum, float]:
    """Weights w such that sum over houses of wanted * w[s] / (sum of w over the house's strata)
    is `counts`' share of s times all episodes wanted (iterative proportional fitting; rounded
    to 1e-9 so that float noise cannot move a draw)."""
    strata = sorted(counts)
    total = sum(counts.values())
    wanted = sum(n for n, _ in houses_strata)
    if not strata or not wanted or total <= 0:
        return {s: float(n) for s, n in counts.items()}
    w = {s: counts[s] / total for s in strata}
    for _ in range(rounds):
        got = dict.fromkeys(strata, 0.0)
        for n, own in houses_strata:
            norm = sum(w[s] for s in own)
            for s in own:
                got[s] += n * w[s] / norm if norm else 0.0
        w = {s: w[s] * (counts[s] / total * wanted) / got[s] if got[s] else w[s] for s in strata}
        norm = sum(w.values())
        w = {s: v / norm for s, v in w.items()}
    return {s: round(v, 9) for s, v in w.items()}


def wave_bounds(n_houses: int, waves: int) -> list[tuple[int, int]]:
    """[start, end) of each wave over `n_houses` houses in order: `waves` near-equal runs (no
    empty one)."""
    waves = max(1, min(waves, n_houses))
    cuts = [n_houses * k // waves for k in range(waves + 1)]
    return [(a, b) for a, b in zip(cuts, cuts[1:], strict=False) if b > a]


@dataclass
class StrataPlan:
    """The pool per stratum, each house's (episodes wanted, strata it holds) in order, and
    what the houses made so far drew and gave per stratum."""

    pool: dict[Stratum, int]
    houses: list[tuple[int, frozenset[Stratum]]]
    drawn: Counter[Stratum] = field(default_factory=Counter)  # draws of a stratum
    exhausted: Counter[Stratum] = field(default_factory=Counter)  # draws that gave nothing
    weights_used: list[dict[Stratum, float]] = field(default_factory=list)

    def add(self, result: HouseEpisodes) -> None:
        self.drawn.update(result.strata_drawn)
        self.exhausted.update(result.strata_exhausted)

    def weights(self, start: int) -> dict[Stratum, float]:
        """The weights for the houses from `start` on. Before any house is made: the pool's
        shares fitted to the houses' strata. After: each stratum's due (its pool share of all
        episodes wanted) less the episodes it gave, over its draws' success so far (add-one
        smoothed), fitted to the houses left."""
        rest = self.houses[start:]
        if not sum(self.drawn.values()):
            weights = fit_stratum_weights(dict(self.pool), rest)
        else:
            total = sum(self.pool.values())
            wanted = sum(n for n, _ in self.houses)
            ask = {}
            for s in sorted(self.pool):
                given = self.drawn[s] - self.exhausted[s]
                success = (given + 1) / (self.drawn[s] + 2)
                due = self.pool[s] / total * wanted
                ask[s] = max(due - given, LEAST_ASK * due) / success
            weights = fit_stratum_weights(ask, rest)
        self.weights_used.append(weights)
        return weights
