"""Full standing trials under joint PD (slow)."""

import math

import pytest

from camctl.config import load_config
from camctl.trial import run_trial

pytestmark = pytest.mark.slow


def test_standing_without_push_survives_and_holds_the_pelvis_height():
    result = run_trial(load_config(["controller=stand", "push=none", "sim.duration_s=10"]))
    m = result.metrics
    assert m["survived"] is True
    assert math.isnan(m["fall_time_s"])
    assert m["pelvis_z_max_dev_m"] < 0.02
    assert result.timeseries["t_s"].iloc[-1] == pytest.approx(10.0 - 0.005)


def test_standing_under_a_600_n_push_falls_after_the_push():
    result = run_trial(load_config(["controller=stand", "push.force_n=600", "sim.duration_s=10"]))
    m = result.metrics
    assert m["survived"] is False
    assert 7.5 < m["fall_time_s"] < 10.0
    assert m["fall_reason"] in {"pelvis_low", "trunk_tilt", "non_sole_contact"}
    # The push acted for 0.1 s (200 ticks) and only then.
    pushed = result.timeseries.query("push_fx_n != 0")
    assert pushed["t_s"].min() == pytest.approx(7.5)
    assert pushed["t_s"].max() == pytest.approx(7.595)
    assert (pushed["push_fx_n"] == -600.0).all()
