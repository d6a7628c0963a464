"""Where the fall times of a search's falls put its threshold, and the probes that test it.

A push just above the threshold F* leaves a residual capture-point error e0 proportional to
F - F*, which diverges as e0 exp(omega t) until the early fall verdict fires at a fixed
margin: the time to the verdict is t = ln(margin / e0) / omega, so exp(-omega t) is about
linear in F and vanishes at F* (``fall_time_estimate``). ``FallTimeProbes`` turns the
estimate into the bracket's next probe, and follows a contradicted one with a split probe.
"""

from __future__ import annotations

import math
from collections.abc import Sequence


def fall_time_estimate(falls: Sequence[tuple[float, float]], rate_per_s: float) -> float:
    """Where the fall times of two fallen values put the threshold (the key's unit); NaN if nowhere.

    The line through the two points (value, exp(-rate t)) meets zero at the estimate.

    Args:
        falls: Two (value, time from the push onset to the fall verdict (s)), values distinct.
        rate_per_s: The divergence rate omega (1/s).
    """
    (v1, t1), (v2, t2) = falls
    z1, z2 = math.exp(-rate_per_s * t1), math.exp(-rate_per_s * t2)
    slope = (z2 - z1) / (v2 - v1)
    if not slope > 0.0:  # a later fall at the larger value: no line points at a threshold
        return math.nan
    return v1 - z1 / slope


def on_grid(value: float, resolution: float) -> float:
    """The value rounded to the resolution grid."""
    return round(value / resolution) * resolution


class FallTimeProbes:
    """The bracket probes that fall times place, one at a time.

    Args:
        rate_per_s: The divergence rate of ``fall_time_estimate`` (1/s).
        resolution: The search's resolution (the key's unit).
    """

    def __init__(self, rate_per_s: float, resolution: float) -> None:
        self.rate_per_s, self.resolution = rate_per_s, resolution
        self._falls: dict[float, float] = {}  # fallen value -> its fall time after the push (s)
        self._expected: tuple[float, bool] | None = None  # the last probe, its expected outcome
        self._split_next = False  # the last estimate was contradicted: one split probe next

    def told(
        self, values: Sequence[float], outcomes: Sequence[bool], fall_after_s: Sequence[float]
    ) -> None:
        """A round's outcomes and each fall's time from the push onset (s; NaN: survived)."""
        for value, ok, after_s in zip(values, outcomes, fall_after_s, strict=True):
            if not ok and math.isfinite(after_s):
                self._falls[value] = after_s
        if self._expected is not None:
            value, survives = self._expected
            self._split_next = dict(zip(values, outcomes, strict=True)).get(value) != survives
            self._expected = None

    def probe(self, lo: float, hi: float) -> float | None:
        """The next probe in the bracket (lo survived, hi fell), or None (a split probe).

        The value just above the estimate of the two falls nearest above ``lo`` (expected to
        fall, the cheaper trial) when inside the bracket, else the one below. None after a
        contradicted estimate, with fewer than two such falls, or an estimate outside.
        """
        split_next, self._split_next = self._split_next, False
        falls = sorted((v, t) for v, t in self._falls.items() if v > lo)[:2]
        if split_next or len(falls) < 2:
            return None
        estimate = fall_time_estimate(falls, self.rate_per_s)
        if not math.isfinite(estimate):
            return None
        res = self.resolution
        below = on_grid(math.floor(estimate / res) * res, res)
        for value, survives in ((on_grid(below + res, res), False), (below, True)):
            if lo < value < hi:
                self._expected = (value, survives)
                return value
        return None
