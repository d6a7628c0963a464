"""Log columns as a spec: names with units, values written where the names say."""

import copy

import numpy as np
import pytest

from camctl.config import load_config
from camctl.log_spec import Column, LogSpec, xy, xyz
from camctl.trial import BASE_LOG, Trial


class Block:
    def __init__(self) -> None:
        self.p = np.array([1.0, 2.0, 3.0])
        self.n = 7


SPEC = LogSpec(
    [
        Column(xyz("pos"), "m", lambda b: b.p),
        Column(("count",), "", lambda b: b.n),
        Column(xy("half"), "m_s", lambda b: b.p[:2] / 2),
    ]
)


def test_headers_carry_the_unit_and_values_land_under_their_names():
    assert SPEC.headers == ("pos_x_m", "pos_y_m", "pos_z_m", "count", "half_x_m_s", "half_y_m_s")
    row = np.full(len(SPEC) + 1, np.nan)
    SPEC.write(Block(), row)
    np.testing.assert_array_equal(row[:-1], [1.0, 2.0, 3.0, 7.0, 0.5, 1.0])
    assert np.isnan(row[-1])  # nothing written past the spec


def test_a_getter_with_the_wrong_number_of_values_is_refused():
    for get in (lambda b: b.p, lambda b: b.n):  # three values, or one, for two names
        with pytest.raises(ValueError, match="pos_x_m"):
            LogSpec([Column(xy("pos"), "m", get)]).write(Block(), np.zeros(2))


def test_a_copied_trial_logs_its_own_state_not_the_original_s():
    """Getters take their block as an argument: a deepcopy (a sweep's branch) logs itself."""
    trial = Trial(load_config(["controller=zmp_only", "push=none", "sim.duration_s=0.2"]))
    trial.run(until_tick=100)
    child = copy.deepcopy(trial)
    child.run()
    trial.run(until_tick=120)
    a, b = trial.result().timeseries, child.result().timeseries
    assert len(b) > len(a)
    np.testing.assert_array_equal(a.to_numpy(), b.iloc[: len(a)].to_numpy())
    assert list(a.columns[: len(BASE_LOG)]) == list(BASE_LOG.headers)
    assert {"zmp_des_x_m", "h_des_y_nms", "left_foot_y_m"} <= set(a.columns)


def test_a_trial_with_its_log_pickles_and_resumes_identically():
    """Sweeps send trials (checkpoints) to worker processes: the log must hold no getters."""
    import pickle

    trial = Trial(load_config(["controller=hqp_cam", "push=none", "sim.duration_s=0.1"]))
    trial.run(until_tick=60)
    clone = pickle.loads(pickle.dumps(trial))
    a, b = trial.run().result().timeseries, clone.run().result().timeseries
    np.testing.assert_array_equal(a.to_numpy(), b.to_numpy())


def test_the_cp_reference_is_the_controllers_column_right_after_the_base_columns():
    """The walker logs its plan's CP reference, stand its initial CoM, under the same names."""
    from camctl.trial import run_trial

    for name in ("stand", "zmp_only"):
        cfg = load_config([f"controller={name}", "push=none", "sim.duration_s=0.1"])
        ts = run_trial(cfg).timeseries
        assert list(ts.columns[len(BASE_LOG) : len(BASE_LOG) + 2]) == ["cp_ref_x_m", "cp_ref_y_m"]
        cp_ref = ts[["cp_ref_x_m", "cp_ref_y_m"]].to_numpy()
        assert np.isfinite(cp_ref).all()
        if name == "stand":
            com_0 = ts[["com_x_m", "com_y_m"]].to_numpy()[0]
            np.testing.assert_array_equal(cp_ref, np.tile(com_0, (len(ts), 1)))
        else:
            assert np.ptp(cp_ref[:, 0]) > 1e-5  # the plan's reference moves
