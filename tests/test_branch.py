"""A trial branched from the pre-push state equals the same trial run from t = 0."""

import numpy as np
import pytest

from camctl.config import load_config
from camctl.errors import ConfigError
from camctl.trial import Trial, run_trial

SCENARIO = ["controller=hqp_cam", "push.start_s=1.0", "sim.duration_s=1.6", "walking.stand_s=0.5"]


@pytest.mark.slow
def test_a_branched_trial_gives_the_same_time_series_as_one_run_from_zero():
    base = Trial(load_config([*SCENARIO, "push.force_n=0"])).run(until_tick=2000)
    for force in (150.0, 400.0):
        cfg = load_config([*SCENARIO, f"push.force_n={force}"])
        branched = base.branch(cfg).run().result()
        scratch = run_trial(cfg)
        pd_equal = np.array_equal(
            branched.timeseries.to_numpy(), scratch.timeseries.to_numpy(), equal_nan=True
        )
        assert pd_equal
        assert branched.metrics["peak_cp_error_m"] == scratch.metrics["peak_cp_error_m"]
        assert branched.timeseries["push_fx_n"].min() == -force
    # The checkpoint itself is untouched by its branches.
    assert base.tick == 2000
    assert base.result().timeseries["push_fx_n"].eq(0).all()


def test_a_branch_may_change_the_push_force_only():
    base = Trial(load_config([*SCENARIO, "push.force_n=0"])).run(until_tick=100)
    with pytest.raises(ConfigError, match="a branch may change the push force and nothing else"):
        base.branch(load_config([*SCENARIO, "push.force_n=10", "robot.foot_scale=0.7"]))


def test_no_branch_after_the_push_started():
    base = Trial(load_config([*SCENARIO, "push.force_n=0"])).run(until_tick=2100)
    with pytest.raises(ConfigError, match="past the push start"):
        base.branch(load_config([*SCENARIO, "push.force_n=10"]))
