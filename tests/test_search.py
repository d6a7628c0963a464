"""The max-force search finds a threshold to the resolution and reports non-monotone outcomes."""

import pytest

from camctl.sweep.search import find_threshold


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
