"""What the search already knows places its probes: falls' times, and trials near the threshold.

The fall-time estimate (``fall_time_estimate``) against the law it assumes; a search with it
finds the same threshold in fewer trials, and still converges when the times mislead it; the
neighbourhood checks skip a ring that already holds a trial, and still expose a non-monotone
outcome.
"""

import math

import pytest

from camctl.sweep.fall_times import fall_time_estimate
from camctl.sweep.search import ThresholdSearch

RATE_PER_S = 3.0


def law_after_s(force_n: float, threshold_n: float, rate_per_s: float = RATE_PER_S) -> float:
    """The fall time after the push of the law: a residual 1 mm per N above the threshold
    diverging at the rate until it reaches 0.3 m."""
    return math.log(0.3 / (1e-3 * (force_n - threshold_n))) / rate_per_s


def run(search: ThresholdSearch, survives, after_s) -> list[float]:
    """Drive a search to its end; the values it ran, in order."""
    ran = []
    while values := search.next_round():
        outcomes = [survives(v) for v in values]
        search.tell(
            values,
            outcomes,
            [math.nan if ok else after_s(v) for v, ok in zip(values, outcomes, strict=True)],
        )
        ran += values
    return ran


def search(rate: float = RATE_PER_S, reuse: bool = False, guess: float | None = None):
    step = 0.04 * guess if guess is not None else 0.0
    return ThresholdSearch(150.0, 600.0, 1.0, 1, 0.7, True, (5.0, 10.0), guess, step, rate, reuse)


@pytest.mark.parametrize("threshold", [200.3, 316.5, 343.9])
def test_two_falls_under_the_law_give_its_threshold(threshold):
    falls = [(f, law_after_s(f, threshold)) for f in (threshold + 7.0, threshold + 40.0)]
    assert fall_time_estimate(falls, RATE_PER_S) == pytest.approx(threshold, abs=1e-9)


def test_a_later_fall_at_the_larger_value_gives_no_estimate():
    assert math.isnan(fall_time_estimate([(350.0, 1.0), (360.0, 1.5)], RATE_PER_S))


@pytest.mark.parametrize("guess", [None, 330.0])
def test_the_fall_times_find_the_same_threshold_in_fewer_trials(guess):
    with_times, plain = 0, 0
    for threshold in [161.5 + 23.7 * i for i in range(18)]:

        def survives(f, t=threshold):
            return f <= t

        def after(f, t=threshold):
            return law_after_s(f, t)

        a, b = search(guess=guess), search(rate=0.0, guess=guess)
        with_times += len(run(a, survives, after))
        plain += len(run(b, survives, after))
        assert (
            (a.result.max_survived, a.result.min_fallen)
            == (
                b.result.max_survived,
                b.result.min_fallen,
            )
            == (math.floor(threshold), math.floor(threshold) + 1)
        )
    assert with_times <= 0.8 * plain


def test_two_falls_of_the_law_close_the_bracket_in_two_probes_the_fall_first():
    s = search()
    ran = run(s, lambda f: f <= 343.5, lambda f: law_after_s(f, 343.5))
    # 465 and 370 fall (split 0.7 from the bounds); the estimate 343.5 N: 344 (a fall, the
    # cheaper trial), then 343; then the neighbourhood.
    assert ran[:4] == [465.0, 370.0, 344.0, 343.0]
    assert (s.result.max_survived, s.result.min_fallen) == (343.0, 344.0)


def test_misleading_fall_times_still_converge_every_other_probe():
    # The times put the threshold 0.5 N below the nearest fall, whatever it is (exp(-rate t)
    # triples a newton): without the split probe after a contradicted estimate, the search
    # would walk down from the first falls 1 N a trial.
    s = search()
    ran = run(s, lambda f: f <= 200.0, lambda f: (600.0 - f) * math.log(3.0) / RATE_PER_S)
    assert (s.result.max_survived, s.result.min_fallen) == (200.0, 201.0)
    plain = run(search(rate=0.0), lambda f: f <= 200.0, lambda f: 1.0)
    assert len(ran) <= 2 * len(plain)


def test_an_inner_check_whose_ring_holds_a_trial_is_not_run_again_the_outermost_always_is():
    # Table I's zmp_only search (343 N, 1 N): 336 survived 7 N below 343 and 350 fell 6 N
    # above 344, each 5 to 10 N out: the 5 N checks (338, 349) are skipped, the 10 N ones run.
    ran = {}
    for reuse in (False, True):
        s = ThresholdSearch(150.0, 600.0, 1.0, 1, 0.7, True, (5.0, 10.0), reuse_neighbourhood=reuse)
        ran[reuse] = run(s, lambda f: f <= 343.0, lambda f: 1.0)
        assert (s.result.max_survived, s.result.min_fallen) == (343.0, 344.0)
    assert ran[False][-4:] == [333.0, 338.0, 349.0, 354.0]
    assert ran[True] == [*ran[False][:-4], 333.0, 354.0]


@pytest.mark.parametrize("threshold", [161.0 + 7.3 * i for i in range(57)])
def test_with_reuse_the_checks_still_reach_10_n_and_5_to_10_n_holds_a_trial(threshold):
    s = search(rate=0.0, reuse=True)
    ran = run(s, lambda f: f <= threshold, lambda f: 1.0)
    lo, hi = s.result.max_survived, s.result.min_fallen
    assert lo - 10.0 in ran and hi + 10.0 in ran
    assert any(5.0 <= lo - f < 10.0 for f in ran) and any(5.0 <= f - hi < 10.0 for f in ran)


@pytest.mark.parametrize("reuse", [False, True])
def test_a_non_monotone_outcome_is_still_detected(reuse):
    # Survives up to 100 N and again exactly at 300 N: the check at 295 N falls.
    s = ThresholdSearch(0.0, 600.0, 1.0, reuse_neighbourhood=reuse)
    run(s, lambda f: f <= 100 or f == 300, lambda f: 1.0)
    assert s.result.max_survived == 300.0
    assert not s.result.monotone
