"""Full zmp_only walking trials (slow)."""

import math

import pytest

from camctl.config import load_config
from camctl.trial import run_trial

pytestmark = pytest.mark.slow


def test_zmp_only_walks_16_steps_in_place_and_stands_at_the_end():
    result = run_trial(load_config(["controller=zmp_only", "push=none"]))
    m, ts = result.metrics, result.timeseries
    assert m["survived"] is True, m
    assert ts["step"].max() == 16  # every step completed, the walk is over
    assert ts["t_s"].iloc[-1] > 23.9
    # Both feet carry weight at the end: standing.
    end = ts.iloc[-1]
    assert end["fz_left_n"] > 200 and end["fz_right_n"] > 200
    assert math.isfinite(m["rms_cp_tracking_m"]) and m["rms_cp_tracking_m"] < 0.01
    assert m["rms_zmp_tracking_m"] < 0.02
    assert m["foot_slip_max_m"] < 0.005


def test_zmp_only_recovers_from_a_200_n_push():
    result = run_trial(load_config(["controller=zmp_only", "push.force_n=200"]))
    m = result.metrics
    assert m["survived"] is True, m
    assert m["peak_cp_error_m"] > 0.02  # the push did disturb the CP
    assert m["cp_recovery_time_s"] < 3.0


def test_zmp_only_falls_under_600_n():
    result = run_trial(load_config(["controller=zmp_only", "push.force_n=600"]))
    assert result.metrics["survived"] is False
    assert result.metrics["fall_time_s"] > 7.5
