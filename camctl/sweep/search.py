"""The largest push a controller survives, by k-section search between configured bounds.

Every round evaluates ``probes`` forces spread evenly inside the open bracket (lo survives,
hi falls), in parallel through a caller-given ``map`` function, and keeps the sub-bracket where
the outcome changes. Every trial is recorded, so a non-monotone outcome (a survived force above
a fall) is detected and reported, never hidden.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

Outcome = Callable[[float], bool]
MapFn = Callable[[Outcome, list[float]], Iterable[bool]]


@dataclass(slots=True)
class SearchResult:
    """The outcome of one max-force search.

    Attributes:
        max_survived_n: Largest force found to be survived (N); lo if none above it was.
        min_fallen_n: Smallest force found to fall (N).
        trials: Every (force, survived) evaluated, in order.
        monotone: False if some survived force lies above some fallen force.
    """

    max_survived_n: float
    min_fallen_n: float
    trials: list[tuple[float, bool]] = field(default_factory=list)

    @property
    def monotone(self) -> bool:
        """Whether every survived force is below every fallen force."""
        survived = [f for f, ok in self.trials if ok]
        fallen = [f for f, ok in self.trials if not ok]
        return not survived or not fallen or max(survived) < min(fallen)


def _probes(lo: float, hi: float, n: int, resolution: float) -> list[float]:
    """Up to n distinct forces on the resolution grid strictly inside (lo, hi)."""
    inner = math.floor((hi - lo) / resolution) - 1
    n = max(1, min(n, inner))
    step = (hi - lo) / (n + 1)
    forces = sorted({round((lo + step * (i + 1)) / resolution) * resolution for i in range(n)})
    return [f for f in forces if lo < f < hi]


def max_force(
    outcome: Outcome,
    lo_n: float,
    hi_n: float,
    resolution_n: float = 1.0,
    probes: int = 1,
    map_fn: MapFn | None = None,
    check_bounds: bool = True,
    neighbourhood_n: tuple[float, ...] = (5.0, 10.0),
) -> SearchResult:
    """Search the survival threshold of ``outcome`` to ``resolution_n``.

    Args:
        outcome: force (N) -> survived.
        lo_n: A force expected to be survived.
        hi_n: A force expected to fall.
        resolution_n: Resolution of the answer.
        probes: Forces evaluated per round (use the number of parallel workers).
        map_fn: Parallel map (outcome, forces) -> outcomes; the builtin map by default.
        check_bounds: Evaluate lo and hi first; if lo falls the answer is below the bracket,
            if hi survives it is above.
        neighbourhood_n: After convergence, also evaluate max_survived - d and min_fallen + d
            for each d, so that an outcome that is not monotone near the threshold shows up
            in ``monotone``.
    """
    run = map_fn if map_fn is not None else (lambda fn, xs: map(fn, xs))
    result = SearchResult(max_survived_n=lo_n, min_fallen_n=hi_n)
    lo, hi = lo_n, hi_n
    if check_bounds:
        ok_lo, ok_hi = run(outcome, [lo_n, hi_n])
        result.trials += [(lo_n, ok_lo), (hi_n, ok_hi)]
        if not ok_lo:
            result.max_survived_n = math.nan
            result.min_fallen_n = lo_n
            return result
        if ok_hi:
            result.max_survived_n = hi_n
            result.min_fallen_n = math.nan
            return result
    while hi - lo > resolution_n:
        forces = _probes(lo, hi, probes, resolution_n)
        if not forces:
            break
        outcomes = list(run(outcome, forces))
        result.trials += list(zip(forces, outcomes, strict=True))
        for force, ok in zip(forces, outcomes, strict=True):
            if ok:
                lo = max(lo, force)
        above = [f for f, ok in zip(forces, outcomes, strict=True) if not ok and f > lo]
        hi = min([hi, *above])
    result.max_survived_n = lo
    result.min_fallen_n = hi
    checks = [f for d in neighbourhood_n for f in (lo - d, hi + d) if lo_n <= f <= hi_n]
    checks = [f for f in checks if f not in {t for t, _ in result.trials}]
    if checks:
        result.trials += list(zip(checks, run(outcome, checks), strict=True))
    return result
