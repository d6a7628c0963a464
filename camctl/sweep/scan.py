"""A scan: every value of a grid from the lower to the upper bound, no search.

Where a cell's outcome is not monotone in the force (stepping near its limit), its threshold
search brackets one of several survived-fallen switches, and which one depends on where its
probes fell. A scan runs every value from ``sweep.lo`` to ``sweep.hi`` at ``sweep.resolution``
in one round, so the whole band in which falls and survivals alternate is seen: its first
fall, its last survival, the share survived and the number of switches (``scan_summary``).
It answers to the same calls as ``search.ThresholdSearch``.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

from camctl.sweep.search import SearchResult, on_grid

MAX_SCAN_VALUES = 2000
"""The most values a cell's scan may have (``sweep.scan``)."""


def scan_values(lo: float, hi: float, resolution: float) -> list[float]:
    """lo, lo + resolution, ... up to hi (on the resolution grid, both ends included if on it)."""
    n = math.floor((hi - lo) / resolution + 1e-9)
    return [on_grid(lo + i * resolution, resolution) for i in range(n + 1)]


class ValueScan:
    """Every value of a cell's grid in one round (``sweep.scan``).

    Args:
        lo_bound: The first value.
        hi_bound: The last value (included when on the grid).
        resolution: The grid's step.

    Attributes:
        probes: The round's probe count, as the sweep logs it (the grid's size).
        result: The largest survived and the smallest fallen value, and every trial.
    """

    def __init__(self, lo_bound: float, hi_bound: float, resolution: float) -> None:
        self.values = scan_values(lo_bound, hi_bound, resolution)
        self.probes = len(self.values)
        self.result = SearchResult(max_survived=math.nan, min_fallen=math.nan)
        self._asked = False

    @property
    def done(self) -> bool:
        """Whether every value's outcome is known."""
        return self._asked and len(self.result.trials) == len(self.values)

    def next_round(self) -> list[float]:
        """Every value, the first time; nothing after."""
        if self._asked:
            return []
        self._asked = True
        return list(self.values)

    def tell(
        self,
        values: Sequence[float],
        outcomes: Sequence[bool],
        fall_after_s: Sequence[float] | None = None,
    ) -> None:
        """The outcomes of the round's values (a scan places nothing by fall times)."""
        self.result.trials += list(zip(values, outcomes, strict=True))
        survived = [v for v, ok in self.result.trials if ok]
        fallen = [v for v, ok in self.result.trials if not ok]
        self.result.max_survived = max(survived, default=math.nan)
        self.result.min_fallen = min(fallen, default=math.nan)


def scan_summary(trials: Sequence[tuple[float, bool]]) -> dict[str, float]:
    """What a cell's scan shows: ``survived_share`` and ``outcome_switches``.

    The share of its values survived, and how often the outcome changes from one value to the
    next in increasing order (1 for a clean threshold inside the grid, 0 if none is).
    """
    ordered = [ok for _, ok in sorted(trials)]
    switches = sum(a != b for a, b in itertools.pairwise(ordered))
    share = sum(ordered) / len(ordered) if ordered else math.nan
    return {"survived_share": share, "outcome_switches": float(switches)}
