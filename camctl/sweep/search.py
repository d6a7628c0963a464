"""The largest survived value of a push (its force by default), by bracketing search.

A ``ThresholdSearch`` is a sequence of rounds: each round asks for a few values, to be
evaluated in parallel, and is told their outcomes; the bracket (lo survives, hi falls) shrinks
to the resolution. One probe per round sits at ``split`` of the bracket: a survived trial runs
to the end of the trial while a fall ends it early, so probing above the middle (more falls)
costs less simulated time for the same answer. With a fall rate, a probe goes where the fall
times of the two nearest falls put the threshold instead (``fall_time_estimate``); a probe whose
outcome contradicts its estimate is followed by a split probe, so the bracket still shrinks.
The configured bounds are evaluated only when the answer reaches one of them. After
convergence, values at the neighbourhood offsets either side are evaluated so that an outcome
that is not monotone near the threshold shows up (with ``reuse_neighbourhood``, an offset whose
ring already holds a trial of the search is not run again); every
trial is recorded, so such an outcome is reported, never hidden.

Rounds of independent searches (one per sweep cell) interleave on the same workers;
``find_threshold`` drives one search with a plain map.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field

SurvivesFn = Callable[[float], bool]
"""value -> whether the trial of that value survived."""
MapFn = Callable[[SurvivesFn, list[float]], Iterable[bool]]


@dataclass(slots=True)
class SearchResult:
    """The outcome of one threshold search.

    Attributes:
        max_survived: Largest value found to be survived; NaN if the lower bound fell.
        min_fallen: Smallest value found to fall; NaN if the upper bound survived.
        trials: Every (value, survived) evaluated, in order.
    """

    max_survived: float
    min_fallen: float
    trials: list[tuple[float, bool]] = field(default_factory=list)

    @property
    def monotone(self) -> bool:
        """Whether every survived value is below every fallen value."""
        survived = [f for f, ok in self.trials if ok]
        fallen = [f for f, ok in self.trials if not ok]
        return not survived or not fallen or max(survived) < min(fallen)


class _Phase(enum.Enum):
    """Where a search is: galloping from a guess, bracketing, the bounds, the neighbourhood."""

    GALLOP = enum.auto()
    BRACKET = enum.auto()
    BOUNDS = enum.auto()
    NEIGHBOURHOOD = enum.auto()
    DONE = enum.auto()


def fall_time_estimate(falls: Sequence[tuple[float, float]], rate_per_s: float) -> float:
    """Where the fall times of two fallen values put the threshold (the key's unit); NaN if nowhere.

    A push just above the threshold F* leaves a residual capture-point error e0 proportional
    to F - F*, which diverges as e0 exp(omega t) until the early fall verdict fires at a fixed
    margin: the time to the verdict is t = ln(margin / e0) / omega, so exp(-omega t) is linear
    in F and vanishes at F*. The line through the two points (value, exp(-rate t)) meets zero
    at the estimate.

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


def _probes(lo: float, hi: float, n: int, resolution: float, split: float) -> list[float]:
    """Up to n distinct values on the resolution grid strictly inside (lo, hi).

    One probe sits at lo + split (hi - lo); several are spread evenly.
    """
    inner = math.floor((hi - lo) / resolution) - 1
    n = max(1, min(n, inner))
    fractions = [split] if n == 1 else [(i + 1) / (n + 1) for i in range(n)]
    values = sorted({on_grid(lo + (hi - lo) * s, resolution) for s in fractions})
    inside = [f for f in values if lo < f < hi]
    if not inside and inner >= 1:  # rounding put the probe on a bound: take the nearest inside
        nearest = on_grid(lo + (hi - lo) * split, resolution)
        inside = [min(max(nearest, lo + resolution), hi - resolution)]
    return inside


class ThresholdSearch:
    """The survival threshold of one configuration, round by round.

    Args:
        lo_bound: A value expected to be survived.
        hi_bound: A value expected to fall.
        resolution: Resolution of the answer.
        probes: Forces per bracketing round.
        split: Where a single probe sits in the bracket, in (0, 1); 0.5 is bisection.
        check_bounds: Evaluate a bound when the answer reaches it: if lo falls the answer is
            below the bracket (NaN), if hi survives it is above.
        neighbourhood: After convergence, also evaluate max_survived - d and min_fallen + d
            for each d.
        guess: Where the threshold is expected (the neighbouring cells'), or None. With one,
            the search gallops from it: it probes the guess, then steps away from it, the step
            doubling, in the direction the outcomes point, until a survived and a fallen
            value bracket the threshold; it then brackets as without. With ``probes`` above
            one, a round probes that many gallop points at once (the first round around the
            guess, later ones the next points along the direction).
        guess_step: The first step away from the guess (the key's unit).
        fall_rate_per_s: With one probe a round, bracket probes go where the two nearest
            falls' times put the threshold (``fall_time_estimate``, at this rate, 1/s); 0:
            always at ``split``. Where the probes go, never the answer.
    """

    def __init__(
        self,
        lo_bound: float,
        hi_bound: float,
        resolution: float = 1.0,
        probes: int = 1,
        split: float = 0.5,
        check_bounds: bool = True,
        neighbourhood: Sequence[float] = (5.0, 10.0),
        guess: float | None = None,
        guess_step: float = 0.0,
        fall_rate_per_s: float = 0.0,
        reuse_neighbourhood: bool = False,
    ) -> None:
        if not 0.0 < split < 1.0:
            raise ValueError(f"split must be in (0, 1), got {split}")
        self.lo_bound, self.hi_bound = lo_bound, hi_bound
        self.resolution = resolution
        self.probes = probes
        self.split = split
        self.neighbourhood = tuple(neighbourhood)
        self.lo, self.hi = lo_bound, hi_bound
        self._check_bounds = check_bounds
        self._phase = _Phase.BRACKET
        self.result = SearchResult(max_survived=lo_bound, min_fallen=hi_bound)
        self._step = max(guess_step, resolution)  # the step after the next gallop point
        self._gallop = math.nan  # the next gallop point
        self._direction = 0  # +1 up, -1 down once the outcomes point one way
        self.fall_rate_per_s = fall_rate_per_s
        self.reuse_neighbourhood = reuse_neighbourhood
        self._falls: dict[float, float] = {}  # fallen value -> its fall time after the push (s)
        self._expected: tuple[float, bool] | None = None  # the estimated probe, its outcome
        self._split_next = False  # the last estimate was contradicted: one split probe next
        if guess is not None:
            first = on_grid(guess, self.resolution)
            if lo_bound < first < hi_bound:
                self._phase, self._gallop = _Phase.GALLOP, first

    @property
    def done(self) -> bool:
        """Whether the search has its answer in ``result``."""
        return self._phase is _Phase.DONE

    def next_round(self) -> list[float]:
        """Forces to evaluate next, all at once; empty once the search is done."""
        if self._phase is _Phase.GALLOP:
            return self._gallop_points()
        if self._phase is _Phase.BRACKET and self.hi - self.lo > self.resolution:
            values = self._estimated() or _probes(
                self.lo, self.hi, self.probes, self.resolution, self.split
            )
            if values:
                return values
        tried = {f for f, _ in self.result.trials}
        if self._phase is _Phase.BRACKET:
            self._phase = _Phase.BOUNDS
            reached = [f for f in (self.lo_bound, self.hi_bound) if f in (self.lo, self.hi)]
            if self._check_bounds and (todo := [f for f in reached if f not in tried]):
                return todo
        if self._phase is _Phase.BOUNDS:
            self._phase = _Phase.NEIGHBOURHOOD
            lo, hi = self.lo, self.hi
            checks = self._neighbourhood_checks(lo, hi, tried)
            inside = (f for f in checks if self.lo_bound <= f <= self.hi_bound)
            if todo := sorted(f for f in inside if f not in tried):
                return todo
        if self._phase is _Phase.NEIGHBOURHOOD:
            self._phase = _Phase.DONE
            self.result.max_survived, self.result.min_fallen = self.lo, self.hi
        return []

    def tell(
        self,
        values: Sequence[float],
        outcomes: Sequence[bool],
        fall_after_s: Sequence[float] | None = None,
    ) -> None:
        """The outcomes of the values of the last round.

        Args:
            values: The round's values.
            outcomes: Whether each survived.
            fall_after_s: Each fallen trial's time from the push onset to its fall (s), NaN
                for a survived one; what ``fall_rate_per_s`` estimates from.
        """
        pairs = list(zip(values, outcomes, strict=True))
        self.result.trials += pairs
        if fall_after_s is not None:
            for value, ok, after_s in zip(values, outcomes, fall_after_s, strict=True):
                if not ok and math.isfinite(after_s):
                    self._falls[value] = after_s
        if self._expected is not None:
            value, survives = self._expected
            self._split_next = dict(pairs).get(value, survives) != survives
            self._expected = None
        if self._phase in (_Phase.GALLOP, _Phase.BRACKET):
            for value, ok in pairs:
                if ok:
                    self.lo = max(self.lo, value)
            self.hi = min([self.hi, *(f for f, ok in pairs if not ok and f > self.lo)])
            if self._phase is _Phase.GALLOP:
                self._gallop_on(values)
        elif self._phase is _Phase.BOUNDS:
            for value, ok in pairs:
                if value == self.lo_bound and not ok:  # the lower bound falls: below the bracket
                    self._answer(math.nan, self.lo_bound)
                elif value == self.hi_bound and ok:  # the upper bound survives: above the bracket
                    self._answer(self.hi_bound, math.nan)

    def _neighbourhood_checks(self, lo: float, hi: float, tried: set[float]) -> set[float]:
        """The values re-checked either side of the bracket (lo, hi).

        At each offset d below lo and above hi; with ``reuse_neighbourhood`` an offset is
        skipped when a trial already ran in its ring: beyond lo (hi) by more than the previous
        offset and at most d.
        """
        checks: set[float] = set()
        for edge, sign in ((lo, -1.0), (hi, 1.0)):
            inner = 0.0
            for d in sorted(self.neighbourhood):
                ring = (f for f in tried if inner < sign * (f - edge) <= d)
                if not (self.reuse_neighbourhood and any(ring)):
                    checks.add(edge + sign * d)
                inner = d
        return checks

    def _estimated(self) -> list[float]:
        """The probe the two falls nearest above ``lo`` point at, or none (a split probe).

        Of the two values either side of the estimate, the one above (expected to fall, the
        cheaper trial) when inside the bracket, else the one below. None without a rate, with
        several probes a round, after a contradicted estimate, or with an estimate outside.
        """
        split_next, self._split_next = self._split_next, False
        if self.fall_rate_per_s <= 0.0 or self.probes != 1 or split_next:
            return []
        falls = sorted((v, t) for v, t in self._falls.items() if v > self.lo)[:2]
        if len(falls) < 2:
            return []
        estimate = fall_time_estimate(falls, self.fall_rate_per_s)
        if not math.isfinite(estimate):
            return []
        below = on_grid(math.floor(estimate / self.resolution) * self.resolution, self.resolution)
        above = on_grid(below + self.resolution, self.resolution)
        for value, survives in ((above, False), (below, True)):
            if self.lo < value < self.hi:
                self._expected = (value, survives)
                return [value]
        return []

    def _gallop_points(self) -> list[float]:
        """This round's gallop points inside the bracket, ``probes`` of them at most.

        The first round: the guess g, then g + s, g - s, g + 2 s, ... (s the first step).
        Later rounds: the next point and on along the direction, the step doubling:
        g, g + s, g + 3 s, g + 7 s, ... (g the next point, s its step).
        """
        g, s = self._gallop, self._step
        if self._direction == 0:
            offsets = [
                0,
                *((i // 2 + 1) * (1 if i % 2 == 0 else -1) for i in range(self.probes - 1)),
            ]
        else:
            offsets = [self._direction * (2**j - 1) for j in range(self.probes)]
        points = {on_grid(g + o * s, self.resolution) for o in offsets}
        return sorted(p for p in points if self.lo < p < self.hi) or [g]

    def _gallop_on(self, values: Sequence[float]) -> None:
        """The next gallop point after a round whose outcomes all point one way.

        Galloping ends (bracketing starts) once a survived and a fallen value are both known,
        or the next point would reach the bracket's end.
        """
        tried = self.result.trials
        if {ok for _, ok in tried} == {True, False}:
            self._phase, self._gallop = _Phase.BRACKET, math.nan
            return
        d = 1 if tried[-1][1] else -1
        g, s = self._gallop, self._step
        if self._direction == 0:  # the round around the guess: on from its farthest point
            ahead = [v for v in values if (v - g) * d > 0]
            farthest = max(ahead, key=lambda v: abs(v - g)) if ahead else g
            nxt, step = farthest + d * s * 2 ** len(ahead), s * 2 ** (len(ahead) + 1)
        else:
            n = len(values)
            nxt, step = g + d * s * (2**n - 1), s * 2**n
        self._direction, nxt = d, on_grid(nxt, self.resolution)
        if self.lo < nxt < self.hi:
            self._gallop, self._step = nxt, step
        else:
            self._phase, self._gallop = _Phase.BRACKET, math.nan

    def _answer(self, max_survived: float, min_fallen: float) -> None:
        self.result.max_survived, self.result.min_fallen = max_survived, min_fallen
        self._phase = _Phase.DONE


def find_threshold(
    outcome: SurvivesFn,
    lo_bound: float,
    hi_bound: float,
    resolution: float = 1.0,
    probes: int = 1,
    map_fn: MapFn | None = None,
    check_bounds: bool = True,
    neighbourhood: tuple[float, ...] = (5.0, 10.0),
    split: float = 0.5,
) -> SearchResult:
    """Search the survival threshold of ``outcome`` to ``resolution``, one round at a time.

    Args:
        outcome: value -> survived.
        lo_bound: A value expected to be survived.
        hi_bound: A value expected to fall.
        resolution: Resolution of the answer.
        probes: Forces per bracketing round.
        map_fn: Parallel map (outcome, values) -> outcomes; the builtin map by default.
        check_bounds: Evaluate a bound when the answer reaches it.
        neighbourhood: Offsets evaluated either side of the threshold after convergence.
        split: Where a single probe sits in the bracket (see ``ThresholdSearch``).
    """
    run = map_fn if map_fn is not None else (lambda fn, xs: map(fn, xs))
    search = ThresholdSearch(
        lo_bound, hi_bound, resolution, probes, split, check_bounds, neighbourhood
    )
    while values := search.next_round():
        search.tell(values, list(run(outcome, values)))
    return search.result
