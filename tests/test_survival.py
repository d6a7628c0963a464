"""The survival probability over seeds: the fit of the seeds' thresholds, and its sweep table."""

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from camctl.sweep.survival import LEVEL, Z_F10, fit_thresholds, survival_frame


def test_without_noise_f50_is_the_max_force_within_the_resolution():
    fit = fit_thresholds(np.full(5, 343.0), np.full(5, 344.0))
    assert 343.0 <= fit.f50 <= 344.0
    assert (fit.f50_lo, fit.f50_hi, fit.sigma, fit.f10, fit.seeds) == (
        343.0,
        344.0,
        0.0,
        fit.f50,
        5,
    )
    np.testing.assert_array_equal(fit.probability(np.array([343.0, 344.0])), [1.0, 0.0])


def test_f10_is_survived_nine_times_in_ten_and_f50_half_the_time():
    rng = np.random.default_rng(4)
    thresholds = rng.normal(300.0, 12.0, 30).round()
    fit = fit_thresholds(thresholds, thresholds + 1.0)
    assert fit.sigma == pytest.approx(np.std(thresholds, ddof=1))
    assert fit.probability(np.array([fit.f10, fit.f50])) == pytest.approx([0.9, 0.5])
    assert fit.f10 == pytest.approx(fit.f50 - Z_F10 * fit.sigma)


def test_the_interval_covers_the_true_f50_at_its_level_with_few_seeds():
    """Student's t with n - 1 degrees of freedom: a normal quantile would cover 82 % at n = 5."""
    rng = np.random.default_rng(7)
    covered = 0
    reps = 4000
    for _ in range(reps):
        t = rng.normal(300.0, 10.0, 5)
        fit = fit_thresholds(t - 0.5, t + 0.5)
        covered += fit.f50_lo <= 300.0 <= fit.f50_hi
    assert covered / reps == pytest.approx(LEVEL, abs=0.02)
    assert stats.t.ppf(0.95, 4) > 2.0  # the width that makes the difference


def test_seeds_outside_the_bounds_are_left_out_and_a_group_without_one_inside_is_nan():
    fit = fit_thresholds(np.array([300.0, np.nan, 310.0]), np.array([301.0, 150.0, 311.0]))
    assert fit.seeds == 2 and fit.f50 == pytest.approx(305.5)
    none = fit_thresholds(np.array([np.nan]), np.array([150.0]))  # every seed fell at the bound
    assert none.seeds == 0 and np.isnan([none.f50, none.f50_lo, none.f10, none.sigma]).all()


def test_the_cells_that_differ_only_in_their_seed_are_one_group():
    table = pd.DataFrame(
        {
            "controller": ["zmp_only"] * 3 + ["hqp_cam"] * 3,
            "sim.seed": [0, 1, 2] * 2,
            "max_force_n": [340.0, 350.0, 345.0, 380.0, 390.0, 385.0],
            "min_fallen_force_n": [341.0, 351.0, 346.0, 381.0, 391.0, 386.0],
        }
    )
    frame = survival_frame(table, ["controller", "sim.seed"], "force_n")
    assert frame["controller"].tolist() == ["zmp_only", "hqp_cam"]
    assert frame["f50_force_n"].tolist() == pytest.approx([345.5, 385.5])
    assert frame["seeds"].tolist() == [3, 3]
    assert frame["highest_max_force_n"].tolist() == [350.0, 390.0]
