"""Every metric against a hand computation on a small hand-built time series.

Each series puts something outside the metric's window that would change it if the window
were wrong, and a value on each side of every threshold.
"""

import math

import numpy as np
import pandas as pd
import pytest

from camctl.metrics import (
    CP_RECOVERED_M,
    POSE_RETURNED_RAD,
    SOFT_LIMIT_REACHED_RAD,
    base_metrics,
    cam_integral_metrics,
    cam_metrics,
    soft_limit_times,
    walking_metrics,
)
from camctl.verdict.outcome import Outcome, Verdict

PUSH_S = 1.0


def _cp_series(t_s, cp_x_m, cp_y_m=None, **columns):
    """A time series with the CP and a reference at the origin (so the error is the CP)."""
    zeros = [0.0] * len(t_s)
    return pd.DataFrame(
        {
            "t_s": t_s,
            "cp_x_m": cp_x_m,
            "cp_y_m": zeros if cp_y_m is None else cp_y_m,
            "cp_ref_x_m": zeros,
            "cp_ref_y_m": zeros,
            **columns,
        }
    )


def test_the_thresholds_are_in_their_units():
    assert CP_RECOVERED_M == 0.01
    assert POSE_RETURNED_RAD == pytest.approx(0.0174533, rel=1e-5)  # 1 deg
    assert SOFT_LIMIT_REACHED_RAD == pytest.approx(0.00872665, rel=1e-5)  # 0.5 deg


def test_base_metrics_peak_cp_error_from_the_push_on_pelvis_height_and_speed():
    ts = _cp_series(
        [0.5, 1.0, 1.5, 2.0, 2.5],
        [0.5, 0.03, 0.0, 0.01, 0.0],  # 0.5 m before the push is not counted
        [0.0, 0.04, 0.0, 0.0, 0.0],  # 3-4-5: 0.05 m at the push onset
        pelvis_z_m=[0.9, 0.92, 0.93, 0.95, 0.6],
    )
    fell = Verdict(Outcome.FELL, 2.25, "past_recovery")
    m = base_metrics(
        ts,
        outcome=Outcome.FELL,
        fall_time_s=2.5,
        early=fell,
        push_start_s=PUSH_S,
        simulated_s=2.5,
        wall_time_s=0.5,
    )
    assert m.peak_cp_error_m == pytest.approx(0.05)
    assert m.pelvis_z_settled_m == pytest.approx(0.92)  # the median
    assert m.pelvis_z_max_dev_m == pytest.approx(0.32)  # 0.6 m at the fall
    assert (m.survived, m.outcome, m.fall_time_s, m.simulated_s) == (False, "fell", 2.5, 2.5)
    assert (m.early_outcome, m.early_time_s) == ("fell", 2.25)
    assert m.real_time_factor == pytest.approx(5.0)
    for outcome in Outcome:
        up = base_metrics(
            ts,
            outcome=outcome,
            fall_time_s=math.nan,
            early=None,
            push_start_s=PUSH_S,
            simulated_s=2.5,
            wall_time_s=0,
        )
        assert up.survived is (outcome is Outcome.SURVIVED)  # never when undecided
        assert up.outcome == str(outcome) and up.early_outcome == ""
        assert math.isnan(up.early_time_s) and math.isnan(up.real_time_factor)


def _walking_series():
    """Rows every 0.5 s from 0 to 3 s; the walk is [0.5, 2.5), the push at 1 s.

    CP x (the error): -9 m before the walk and 0.04 m after it; inside it 0.03 m before the
    push, 0.005 m at its onset (under the threshold, but before the peak), the peak 0.05 m at
    1.5 s, exactly CP_RECOVERED_M at 2 s (not under it) and 0.0099 m at 2.5 s (recovered).
    """
    t = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
    cp_x = [-9.0, 0.03, 0.005, 0.05, 0.01, 0.0099, 0.04]
    zero = [0.0] * 7
    return _cp_series(
        t,
        cp_x,
        zmp_x_m=[5.0, 0.02, 0.0, 0.0, 0.0, 0.0, 5.0],
        zmp_y_m=zero,
        zmp_des_x_m=zero,
        zmp_des_y_m=[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        zmp_saturated_x=[0, 1, 0, 1, 0, 0, 0],
        zmp_saturated_y=[0, 0, 1, 1, 0, 0, 1],
    )


def test_walking_metrics_over_the_walk_and_after_the_push():
    ts = _walking_series()
    m = walking_metrics(ts, 0.5, 2.5, PUSH_S, dt_log_s=0.005)
    inside = np.array([0.03, 0.005, 0.05, 0.01])  # 0.5 <= t < 2.5
    assert m.rms_cp_tracking_m == pytest.approx(math.sqrt(np.mean(inside**2)))
    assert m.rms_zmp_tracking_m == pytest.approx(math.sqrt(0.02**2 / 4))
    assert m.min_cp_x_m == pytest.approx(0.005)  # from the push on: not -9 m
    assert m.cp_recovery_time_s == pytest.approx(1.5)  # 0.0099 m at 2.5 s; 0.01 m is not under
    assert m.zmp_saturated_time_s == pytest.approx(4 * 0.005)  # rows with either axis saturated


def test_the_cp_counts_as_recovered_just_under_the_threshold_and_not_at_it():
    t = [1.0, 1.5, 2.0]
    for last_m, recovered in ((CP_RECOVERED_M, False), (0.0099, True), (0.0101, False)):
        ts = _walking_series().iloc[:0]  # the walking columns, no rows
        ts = pd.concat([ts, _cp_series(t, [0.05, 0.02, last_m])]).fillna(0.0)
        m = walking_metrics(ts, 0.0, 3.0, PUSH_S, dt_log_s=0.005)
        assert (m.cp_recovery_time_s == pytest.approx(1.0)) is recovered, last_m
        assert math.isnan(m.cp_recovery_time_s) is not recovered


def _cam_series(q_deg):
    """Rows every 0.25 s from 0.5 s, the push at 1 s, one CAM joint commanded at q_deg."""
    n = len(q_deg)
    t = [0.5 + 0.25 * i for i in range(n)]
    cmd_y = [-9.0, 0.5, -2.0, 1.5, 0.0, 0.0, 0.0][:n]  # -9 N m s before the push still counts
    error = [7.0, 5.0, 0.3, 0.4, -6.0, 0.1, 0.1][:n]  # h_des - A q_dot*; 0.3, 0.4 in the window
    return pd.DataFrame(
        {
            "t_s": t,
            "cam_cmd_x_nms": [12.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0][:n],
            "cam_cmd_y_nms": cmd_y,
            "cam_des_y_nms": [c + e for c, e in zip(cmd_y, error, strict=True)],
            "cam_y_nms": [-20.0, 0.0, -1.0, 0.5, 0.0, 0.0, 0.0][:n],
            "q_cmd_Waist2_rad": np.radians(q_deg),
        }
    )


def test_cam_metrics_peaks_with_their_sign_and_the_error_over_half_a_second():
    m = cam_metrics(_cam_series([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]), PUSH_S)
    assert m.peak_cam_cmd_y_nms == -9.0  # over the whole trial
    assert m.peak_cam_des_y_nms == -6.0  # h_des: -2, 5.5, -1.7, 1.9, -6, 0.1, 0.1
    assert m.peak_cam_y_nms == -1.0  # from the push on (at 1 s): -20 at 0.5 s does not count
    assert m.peak_cam_cmd_x_nms == 12.0
    assert m.peak_cam_cmd_xy_nms == pytest.approx(15.0)  # (12, -9) at 0.5 s
    # [1.0, 1.5): the rows at 1.0 and 1.25 s; 5 at 0.75 s and -6 at 1.5 s are outside.
    assert m.rms_cam_error_nms == pytest.approx(math.sqrt((0.3**2 + 0.4**2) / 2))
    assert m.pose_return_time_s == 0.0  # never moved


@pytest.mark.parametrize(
    ("q_deg", "push_s", "return_s"),  # rows at 0.5, 0.75, ..., 2 s
    [
        ([0.0, 5.0, 9.0, 3.0, 0.5, -0.5, 0.0], 1.0, 0.5),  # back within 1 deg at 1.5 s
        ([0.0, 5.0, 9.0, 3.0, 1.01, 1.01, 1.01], 1.0, math.nan),  # 1.01 deg off to the end
        ([0.0, 5.0, 9.0, 3.0, 0.99, 0.99, 0.99], 1.0, 0.5),  # 0.99 deg: returned
        ([0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0], 1.25, 0.0),  # away only before the push
        ([0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0], 1.0, 0.25),  # away at the push onset
    ],
)
def test_the_pose_return_is_the_first_row_back_within_1_deg_for_good(q_deg, push_s, return_s):
    m = cam_metrics(_cam_series(q_deg), push_s)
    assert m.pose_return_time_s == pytest.approx(return_s, nan_ok=True)


def test_a_joint_exactly_at_the_pose_threshold_counts_as_returned():
    ts = _cam_series([0.0] * 7)
    ts["q_cmd_Waist2_rad"] = [0.0, 0.0, 0.1, POSE_RETURNED_RAD, 0.0, 0.0, 0.0]
    assert cam_metrics(ts, PUSH_S).pose_return_time_s == pytest.approx(0.25)


def test_the_cam_integral_and_its_equivalent_impulse_from_the_push_on():
    omega, g = 2.0, 9.81
    ts = pd.DataFrame(
        {
            "t_s": [0.5, 1.0, 1.5, 2.0],
            "cam_cmd_y_nms": [100.0, 1.0, -1.0, -1.0],  # before the push: not integrated
            "cam_cmd_x_nms": [100.0, 1.0, -1.0, -1.0],
        }
    )
    m = cam_integral_metrics(ts, PUSH_S, omega, g)
    # Running trapezoids from 1 s: 0, 0.25 * (1 - 1) = 0, 0 + 0.25 * (-1 - 1) = -0.5 N m s^2.
    assert m.cam_cmd_y_integral_nms2 == pytest.approx(-0.5)
    assert m.cam_cmd_x_integral_nms2 == pytest.approx(-0.5)
    # h - h(t_push) = 0, -2, -2 with decay 1, e^-1, e^-2 (omega * 0.5 s steps), by trapezoids:
    # 0.25 * (0 - 2 / e) + 0.25 * (-2 / e - 2 / e^2) = -1 / e - 0.5 / e^2; times omega^3 / g.
    integral = -math.exp(-1) - 0.5 * math.exp(-2)
    assert m.j_eq_x_ns == pytest.approx(-(omega**3) / g * integral)  # forward, > 0
    assert m.j_eq_y_ns == pytest.approx(omega**3 / g * integral)  # h_x < 0 is a -y impulse
    assert m.j_eq_x_ns > 0


def _soft_limit_series(q_deg):
    t = [0.5 + 0.25 * i for i in range(len(q_deg))]
    return pd.DataFrame({"t_s": t, "q_cmd_Waist2_rad": np.radians(q_deg)})


@pytest.mark.parametrize(
    ("q_deg", "time_s"),
    [
        ([19.9, 0.0, 10.0, 19.51, 19.0], 1.25),  # within 0.5 deg of 20 at 1.25 s (trial time)
        ([19.9, 0.0, 10.0, 19.49, 19.0], math.nan),  # 0.51 deg short; 19.9 before the push
        ([0.0, 19.6, 19.6, 0.0, 0.0], 1.0),  # at the push onset (0.75 s is before it)
        ([0.0, 0.0, 0.0, 0.0, -19.51], 1.5),  # the lower end
        ([0.0, 0.0, 0.0, 0.0, -19.49], math.nan),
        ([0.0, 0.0, 0.0, 0.0, 25.0], 1.5),  # past the end
    ],
)
def test_a_soft_limit_is_reached_within_half_a_degree_of_either_end(q_deg, time_s):
    limits = {"Waist2_Joint": (math.radians(-20.0), math.radians(20.0))}
    times = soft_limit_times(_soft_limit_series(q_deg), PUSH_S, limits).times_s
    assert times["Waist2_Joint"] == pytest.approx(time_s, nan_ok=True)


def test_a_joint_exactly_at_the_soft_limit_threshold_has_reached_it():
    lo, hi = math.radians(-20.0), math.radians(20.0)
    ts = _soft_limit_series([0.0] * 5)
    ts["q_cmd_Waist2_rad"] = [0.0, 0.0, lo + SOFT_LIMIT_REACHED_RAD, 0.0, 0.0]
    at_lo = soft_limit_times(ts, PUSH_S, {"Waist2_Joint": (lo, hi)})
    ts["q_cmd_Waist2_rad"] = [0.0, 0.0, 0.0, hi - SOFT_LIMIT_REACHED_RAD, 0.0]
    at_hi = soft_limit_times(ts, PUSH_S, {"Waist2_Joint": (lo, hi)})
    assert (at_lo.times_s["Waist2_Joint"], at_hi.times_s["Waist2_Joint"]) == (1.0, 1.25)


def test_the_cp_excursion_of_a_trial_that_ended_before_the_push_is_nan():
    from camctl.metrics.walking import cp_excursion_x_m

    ts = pd.DataFrame({"t_s": [6.0, 6.005, 6.01], "cp_x_m": [0.02, 0.01, -0.3]})
    assert np.isnan(cp_excursion_x_m(ts, 7.5))
    assert cp_excursion_x_m(ts, 6.0) == pytest.approx(-0.32)
