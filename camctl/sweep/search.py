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
that is not monotone near the threshold shows up (with ``reuse_neighbourhood``, an inner offset
whose ring already holds a trial of the search is not run again, the outermost always is); every
trial is recorded, so such an outcome is reported, never hidden.

Rounds of independent searches (one per sweep cell) interleave on the same workers;
``find_threshold`` drives one search with a plain map.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field

from camctl.sweep.fall_times import FallTimeProbes, on_grid
from camctl.sweep.gallop import Gallop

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


def neighbourhood_checks(
    lo: float, hi: float, offsets: Sequence[float], tried: set[float], reuse: bool
) -> set[float]:
    """The values re-checked either side of a converged bracket (lo, hi).

    At each offset d below lo and above hi. With ``reuse`` an offset but the outermost is
    skipped when a trial already ran at least d and less than the next offset beyond lo (hi):
    the checks still reach the whole neighbourhood, their inner ones from the search's trials.
    """
    checks: set[float] = set()
    ordered = sorted(offsets)
    for edge, sign in ((lo, -1.0), (hi, 1.0)):
        for d, outer in zip(ordered, [*ordered[1:], *ordered[-1:]], strict=True):
            if not (reuse and any(d <= sign * (f - edge) < outer for f in tried)):
                checks.add(edge + sign * d)
    return checks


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
        self._gallop: Gallop | None = None
        self.reuse_neighbourhood = reuse_neighbourhood
        self._fall_times = (
            FallTimeProbes(fall_rate_per_s, resolution) if fall_rate_per_s > 0.0 else None
        )
        if guess is not None:
            first = on_grid(guess, self.resolution)
            if lo_bound < first < hi_bound:
                self._phase = _Phase.GALLOP
                self._gallop = Gallop(first, max(guess_step, resolution), resolution)

    @property
    def done(self) -> bool:
        """Whether the search has its answer in ``result``."""
        return self._phase is _Phase.DONE

    def next_round(self) -> list[float]:
        """Forces to evaluate next, all at once; empty once the search is done."""
        if self._phase is _Phase.GALLOP:
            assert self._gallop is not None
            return self._gallop.points(self.probes, self.lo, self.hi)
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
            checks = neighbourhood_checks(
                lo, hi, self.neighbourhood, tried, self.reuse_neighbourhood
            )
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
        """The last round's outcomes, and each fall's time from the push onset (s; NaN if not).

        The times are what ``fall_rate_per_s`` estimates from.
        """
        pairs = list(zip(values, outcomes, strict=True))
        self.result.trials += pairs
        if fall_after_s is not None and self._fall_times is not None:
            self._fall_times.told(values, outcomes, fall_after_s)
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

    def _gallop_on(self, values: Sequence[float]) -> None:
        """Bracketing starts once a survived and a fallen value are known, or the gallop ends."""
        tried, gallop = self.result.trials, self._gallop
        assert gallop is not None
        both = {ok for _, ok in tried} == {True, False}
        if both or not gallop.advance(values, tried[-1][1], self.lo, self.hi):
            self._phase, self._gallop = _Phase.BRACKET, None

    def _estimated(self) -> list[float]:
        """The probe the falls' times place (``FallTimeProbes``), or none: a split probe."""
        if self._fall_times is None or self.probes != 1:
            return []
        value = self._fall_times.probe(self.lo, self.hi)
        return [] if value is None else [value]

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
