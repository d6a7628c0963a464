"""The max-force search finds a threshold to the resolution and reports non-monotone outcomes."""

import math

import pytest

from camctl.sweep.search import ThresholdSearch, find_threshold


@pytest.mark.parametrize(
    ("probes", "split"), [(1, 0.5), (1, 0.7), (1, 0.9), (2, 0.5), (3, 0.5), (8, 0.5)]
)
@pytest.mark.parametrize("threshold", [0.0, 1.0, 316.0, 316.5, 599.0])
def test_finds_the_threshold_to_1_n(threshold, probes, split):
    result = find_threshold(lambda f: f <= threshold, 0.0, 600.0, 1.0, probes=probes, split=split)
    assert result.min_fallen - result.max_survived <= 1.0
    assert result.max_survived <= threshold < result.min_fallen
    assert result.monotone


def test_fewer_rounds_with_more_probes():
    calls_1, calls_3 = [], []
    kw = {"neighbourhood": (), "check_bounds": False}
    find_threshold(lambda f: calls_1.append(f) or f <= 316, 0.0, 600.0, probes=1, **kw)
    find_threshold(lambda f: calls_3.append(f) or f <= 316, 0.0, 600.0, probes=3, **kw)
    assert len(calls_1) <= 10  # ceil(log2(600)) rounds of one probe
    assert len(calls_3) / 3 < len(calls_1)  # fewer rounds


def test_a_bracket_that_does_not_contain_the_threshold_is_reported():
    low = find_threshold(lambda f: f <= 100, 200.0, 600.0)
    assert low.min_fallen == 200.0 and low.max_survived != low.max_survived  # NaN
    high = find_threshold(lambda f: True, 0.0, 600.0)
    assert high.max_survived == 600.0


def test_a_non_monotone_outcome_is_detected():
    # Survives up to 100 N and again exactly at 300 N, the first probe: the search settles
    # near 300 N and the neighbourhood check (295 N falls) reveals the non-monotone outcome.
    result = find_threshold(lambda f: f <= 100 or f == 300, 0.0, 600.0, probes=1)
    assert result.max_survived == 300.0
    assert not result.monotone


def test_a_monotone_outcome_passes_the_neighbourhood_check():
    result = find_threshold(lambda f: f <= 316, 0.0, 600.0, probes=2)
    forces = [f for f, _ in result.trials]
    assert 316 - 5 in forces and 317 + 10 in forces
    assert result.monotone


def test_a_bracket_that_holds_the_threshold_never_evaluates_its_bounds():
    result = find_threshold(lambda f: f <= 316, 150.0, 600.0)
    forces = [f for f, _ in result.trials]
    assert 150.0 not in forces and 600.0 not in forces
    assert (result.max_survived, result.min_fallen) == (316.0, 317.0)


def test_probing_above_the_middle_runs_fewer_survived_trials_for_the_same_answers():
    """A survived trial runs to the end, a fall stops early: split 0.7 trades one for the other."""
    survived = dict.fromkeys((0.5, 0.7), 0)
    for threshold in range(160, 590, 7):
        for split in survived:
            result = find_threshold(lambda f, t=threshold: f <= t, 150.0, 600.0, split=split)
            assert result.max_survived == threshold
            survived[split] += sum(ok for _, ok in result.trials)
    assert survived[0.7] < 0.85 * survived[0.5]


def _rounds(search, outcome, most=40):
    """Run a search round by round: each round's values and the bracket after it.

    A search that needs more than ``most`` rounds of a 600 N bracket fails.
    """
    rounds = []
    while values := search.next_round():
        search.tell(values, [outcome(f) for f in values])
        rounds.append((values, (search.lo, search.hi)))
        assert len(rounds) <= most, rounds[-3:]
    return rounds


def test_a_lower_probe_that_falls_under_a_higher_one_that_survives_moves_the_bracket_up():
    # Survives up to 100 N and again from 250 to 320 N; three probes a round, bracket (0, 600).
    # Round 1 probes the quarters: 150 falls, 300 survives, 450 falls: the bracket is the one
    # around the highest survived probe, (300, 450), the fall at 150 only recorded.
    search = ThresholdSearch(0.0, 600.0, 1.0, probes=3)
    rounds = _rounds(search, lambda f: f <= 100 or 250 <= f <= 320)
    assert rounds == [
        ([150.0, 300.0, 450.0], (300.0, 450.0)),
        ([338.0, 375.0, 412.0], (300.0, 338.0)),  # 337.5 and 412.5 to the even whole N
        ([310.0, 319.0, 328.0], (319.0, 328.0)),
        ([321.0, 324.0, 326.0], (319.0, 321.0)),
        ([320.0], (320.0, 321.0)),  # one value left inside
        ([315.0, 331.0], (320.0, 321.0)),  # the neighbourhood: 310 and 326 were run already
    ]
    assert (search.result.max_survived, search.result.min_fallen) == (320.0, 321.0)
    assert not search.result.monotone  # 150 fell below 320
    assert search.done


def test_a_round_with_a_survival_above_a_fall_reports_the_upper_threshold_as_non_monotone():
    # Survives up to 200 N and from 400 to 500 N: 150 survives, 300 falls, 450 survives.
    search = ThresholdSearch(0.0, 600.0, 1.0, probes=3)
    rounds = _rounds(search, lambda f: f <= 200 or 400 <= f <= 500)
    assert [bracket for _, bracket in rounds[:5]] == [
        (450.0, 600.0),
        (488.0, 525.0),
        (497.0, 506.0),
        (499.0, 502.0),
        (500.0, 501.0),
    ]
    assert rounds[4][0] == [500.0, 501.0]  # two values left inside: two probes
    assert rounds[5][0] == [490.0, 495.0, 511.0]  # 506 was run in round 3
    assert (search.result.max_survived, search.result.min_fallen) == (500.0, 501.0)
    assert not search.result.monotone


def test_a_fall_below_the_threshold_found_by_the_neighbourhood_alone_is_non_monotone():
    # Every bracketing probe agrees with a threshold at 400 N; 395 N, a neighbour, falls.
    search = ThresholdSearch(0.0, 600.0, 1.0, probes=3)
    rounds = _rounds(search, lambda f: f <= 400 and f != 395)
    assert rounds[-1][0] == [390.0, 395.0, 406.0, 411.0]
    assert (search.result.max_survived, search.result.min_fallen) == (400.0, 401.0)
    assert not search.result.monotone
    assert find_threshold(lambda f: f <= 400, 0.0, 600.0, probes=3).monotone  # without the hole


def test_the_bounds_are_checked_only_when_the_bracket_reaches_them():
    # Every probe falls: the bracket shrinks to (0, 1), so the lower bound is run; it survives.
    search = ThresholdSearch(0.0, 600.0, 1.0, probes=3)
    rounds = _rounds(search, lambda f: f == 0.0)
    assert [bracket for _, bracket in rounds][-3] == (0.0, 1.0)
    assert rounds[-2][0] == [0.0]
    assert (search.result.max_survived, search.result.min_fallen) == (0.0, 1.0)
    # The lower bound falls too: the answer is below the bracket.
    low = ThresholdSearch(0.0, 600.0, 1.0, probes=3)
    _rounds(low, lambda f: False)
    assert math.isnan(low.result.max_survived) and low.result.min_fallen == 0.0


def _gallop(threshold: float, guess: float, probes: int, step: float = 4.0):
    """Rounds and trials of a search galloping from ``guess`` to ``threshold`` (monotone)."""
    search = ThresholdSearch(0.0, 1000.0, 1.0, probes, 0.7, True, (5.0, 10.0), guess, step)
    rounds = []
    while values := search.next_round():
        rounds.append(values)
        search.tell(values, [v <= threshold for v in values])
    return search.result, rounds


@pytest.mark.parametrize("probes", [1, 2, 3])
@pytest.mark.parametrize("guess", [300.0, 357.0, 358.0, 360.0, 420.0, 980.0, 12.0])
def test_galloping_from_any_guess_finds_the_threshold_and_its_neighbourhood(guess, probes):
    result, rounds = _gallop(357.0, guess, probes)
    assert (result.max_survived, result.min_fallen) == (357.0, 358.0) and result.monotone
    tried = [v for r in rounds for v in r]
    assert len(tried) == len(set(tried))  # no value twice
    assert {347.0, 352.0, 363.0, 368.0} <= set(tried)  # the neighbourhood, as without a guess
    assert all(len(r) <= max(probes, 4) for r in rounds)


def test_a_good_guess_costs_fewer_trials_than_the_bounds_and_more_probes_fewer_rounds():
    search = ThresholdSearch(0.0, 1000.0, 1.0, 1, 0.7, True, (5.0, 10.0))
    blind_trials = 0
    while values := search.next_round():
        search.tell(values, [v <= 357.0 for v in values])
        blind_trials += len(values)
    _, one = _gallop(357.0, 350.0, 1)
    _, three = _gallop(357.0, 350.0, 3)
    assert sum(map(len, one)) < blind_trials
    assert len(three) < len(one)
    assert three[0] == [346.0, 350.0, 354.0]  # the guess and a step either side
