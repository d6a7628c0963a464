"""The metric records: metrics.csv's columns, optional groups, and names that fail loudly."""

import math

import numpy as np
import pytest

from camctl.config import load_config
from camctl.controllers.registry import REGISTRY
from camctl.metrics import (
    BaseMetrics,
    CamIntegralMetrics,
    CamMetrics,
    ControllerMetrics,
    PushMetrics,
    QpStats,
    SoftLimitTimes,
    TrialMetrics,
    UnknownMetricError,
    WalkerTiming,
    WalkingMetrics,
    check_metric_names,
)
from camctl.robot.joints import CAM_JOINTS
from camctl.sweep.trial_log import KEPT_METRICS
from camctl.trial import Trial

CAM_TRIAL_COLUMNS = (
    "survived,outcome,fall_time_s,early_outcome,early_time_s,peak_cp_error_m,pelvis_z_settled_m,pelvis_z_max_dev_m,simulated_s,"
    "wall_time_s,real_time_factor,rms_cp_tracking_m,rms_zmp_tracking_m,min_cp_x_m,cp_excursion_x_m,"
    "cp_recovery_time_s,zmp_saturated_time_s,peak_cam_cmd_y_nms,peak_cam_des_y_nms,"
    "peak_cam_y_nms,peak_cam_cmd_x_nms,peak_cam_cmd_xy_nms,rms_cam_error_nms,pose_return_time_s,"
    "cam_cmd_y_integral_nms2,j_eq_x_ns,cam_cmd_x_integral_nms2,j_eq_y_ns,"
    "soft_limit_time_Waist2_s,soft_limit_time_Upperbody_s,soft_limit_time_L_Shoulder2_s,"
    "soft_limit_time_L_Shoulder3_s,soft_limit_time_L_Elbow_s,soft_limit_time_R_Shoulder2_s,"
    "soft_limit_time_R_Shoulder3_s,soft_limit_time_R_Elbow_s,push_start_s,push_peak_n,"
    "push_impulse_ns,foot_slip_max_m,walking_s,balance_s,upper_body_s,qp_failures,"
    "qp_solve_us_mean,qp_solve_us_p99,fall_reason"
).split(",")
"""metrics.csv's header of a CAM controller's run, as camctl has written it."""
STEP_COLUMNS = [
    "steps_adjusted",
    "step_replans",
    "step_move_max_m",
    "steps_at_length_bound",
    "steps_at_width_bound",
    "steps_at_shortest",
]
PENDULUM_COLUMNS = (
    "pendulum_release_s,pendulum_nominal_ns,pendulum_received_ratio,pendulum_impact_speed_m_s,"
    "pendulum_contact_start_s,pendulum_contact_s,pendulum_strikes"
).split(",")
"""The columns a pendulum push adds, after ``push_impulse_ns``."""


def _numbers(n: int, start: float = 1.0) -> list[float]:
    return [start + 0.5 * i for i in range(n)]


def _stand() -> TrialMetrics:
    """A stand trial's metrics: no walking, CAM or controller groups."""
    return TrialMetrics(
        base=BaseMetrics(False, "fell", 2.5, "fell", 2.25, *_numbers(6)),
        walking=None,
        cam=None,
        cam_integral=None,
        soft_limits=None,
        push=PushMetrics(1.0, 350.0, 35.0),
        foot_slip_max_m=0.001,
        controller=ControllerMetrics(walker=None, qp=None),
        fall_reason="trunk_tilt",
    )


def _cam() -> TrialMetrics:
    """A CAM controller's trial's metrics: every group."""
    return TrialMetrics(
        base=BaseMetrics(True, "survived", math.nan, "", math.nan, *_numbers(6)),
        walking=WalkingMetrics(*_numbers(6, 10.0)),
        cam=CamMetrics(*_numbers(7, 20.0)),
        cam_integral=CamIntegralMetrics(*_numbers(4, 30.0)),
        soft_limits=SoftLimitTimes(dict(zip(CAM_JOINTS, _numbers(8, 40.0), strict=True))),
        push=PushMetrics(1.0, 350.0, 35.0),
        foot_slip_max_m=0.001,
        controller=ControllerMetrics(WalkerTiming(0.1, 0.2, 0.3), QpStats(0.0, 50.0, 90.0)),
        fall_reason="",
    )


def test_a_cam_trial_has_every_column_of_metrics_csv_in_its_order():
    assert list(_cam().columns()) == CAM_TRIAL_COLUMNS
    after_push = CAM_TRIAL_COLUMNS.index("push_impulse_ns") + 1
    before_stepping = CAM_TRIAL_COLUMNS.index("qp_solve_us_p99") + 1
    every = [
        *CAM_TRIAL_COLUMNS[:after_push],
        *PENDULUM_COLUMNS,
        *CAM_TRIAL_COLUMNS[after_push:before_stepping],
        *STEP_COLUMNS,
        *CAM_TRIAL_COLUMNS[before_stepping:],
    ]
    assert list(TrialMetrics.column_names()) == every
    assert _cam().columns()["soft_limit_time_L_Elbow_s"] == 42.0  # the fifth joint
    assert _cam()["qp_solve_us_p99"] == 90.0


def test_a_group_a_controller_lacks_leaves_its_columns_out():
    columns = _stand().columns()
    assert list(columns) == [*CAM_TRIAL_COLUMNS[:11], *CAM_TRIAL_COLUMNS[36:40], "fall_reason"]
    assert columns["survived"] is False and columns["fall_reason"] == "trunk_tilt"


@pytest.mark.parametrize("make", [_stand, _cam])
def test_a_row_of_columns_gives_back_its_record(make):
    metrics = make()
    again = TrialMetrics.from_columns(metrics.columns())
    assert again.columns() == pytest.approx(metrics.columns(), nan_ok=True)
    assert (again.walking is None) is (metrics.walking is None)


def test_picking_kept_metrics_gives_none_only_for_a_missing_group():
    kept = _stand().pick(KEPT_METRICS)
    assert kept["peak_cam_cmd_y_nms"] is None and kept["qp_failures"] is None
    assert kept["soft_limit_time_Waist2_s"] is None
    assert kept["fall_reason"] == "trunk_tilt" and kept["push_impulse_ns"] == 35.0
    assert _cam().pick(KEPT_METRICS)["soft_limit_time_Waist2_s"] == 40.0


def test_a_metric_name_that_no_record_has_fails_naming_it():
    with pytest.raises(UnknownMetricError, match="no metric 'peak_cp_err_m'"):
        _cam().pick(["survived", "peak_cp_err_m"])
    with pytest.raises(UnknownMetricError, match="no metric 'peak_cp_err_m'"):
        _ = _cam()["peak_cp_err_m"]
    with pytest.raises(UnknownMetricError, match="'peak_cam_cmd_y_nms' of a group this trial"):
        _ = _stand()["peak_cam_cmd_y_nms"]
    with pytest.raises(UnknownMetricError, match="KEPT: 'soft_limit_time_Waist_s' is not a"):
        check_metric_names(["survived", "soft_limit_time_Waist_s"], KEPT_METRICS, "KEPT")


def test_a_joint_missing_from_present_soft_limit_times_fails_naming_it():
    columns = {k: v for k, v in _cam().columns().items() if k != "soft_limit_time_Upperbody_s"}
    partial = TrialMetrics.from_columns(columns)
    assert partial.pick(["soft_limit_time_Waist2_s"]) == {"soft_limit_time_Waist2_s": 40.0}
    with pytest.raises(UnknownMetricError, match="'soft_limit_time_Upperbody_s' missing"):
        partial.pick(["soft_limit_time_Upperbody_s"])
    with pytest.raises(UnknownMetricError, match="'Waist_Joint' is not a CAM joint"):
        SoftLimitTimes({"Waist_Joint": 1.0})


def test_a_block_that_reports_an_unknown_or_too_few_metrics_fails_naming_it():
    with pytest.raises(UnknownMetricError, match="no metric 'qp_iterations'"):
        ControllerMetrics.from_columns(
            {
                "qp_failures": 0.0,
                "qp_solve_us_mean": 1.0,
                "qp_solve_us_p99": 2.0,
                "qp_iterations": 3,
            }
        )
    with pytest.raises(UnknownMetricError, match="'upper_body_s' not given"):
        ControllerMetrics.from_columns({"walking_s": 1.0, "balance_s": 2.0})
    with pytest.raises(UnknownMetricError, match="'push_peak_n' not given"):
        PushMetrics.from_columns({"push_start_s": 1.0, "push_impulse_ns": 2.0})


GROUPS = {  # controller -> (walking, CAM, walker timing, QP statistics, stepping)
    "stand": (False, False, False, False, False),
    "zmp_only": (True, False, True, False, False),
    "qp_cam": (True, True, True, True, False),
    "hqp_cam": (True, True, True, True, False),
    "busy_arms": (True, True, True, True, False),
    "zmp_step": (True, False, True, False, True),
    "hqp_cam_step": (True, True, True, True, True),
}


@pytest.mark.parametrize("controller", sorted(REGISTRY))
def test_every_controller_has_the_groups_it_computes(controller):
    cfg = load_config([f"controller={controller}", "push.start_s=0.01", "sim.duration_s=0.02"])
    metrics = Trial(cfg).run().result().metrics
    walking, cam, walker, qp, stepping = GROUPS[controller]
    assert (metrics.walking is not None) is walking
    assert (metrics.cam is not None) is (metrics.soft_limits is not None) is cam
    assert (metrics.controller.walker is not None) is walker
    assert (metrics.controller.qp is not None) is qp
    assert (metrics.controller.stepping is not None) is stepping
    assert set(metrics.columns()) <= set(TrialMetrics.column_names())


def test_a_trial_takes_the_walk_and_the_push_from_its_configuration():
    cfg = load_config(
        [
            "controller=zmp_only",
            "walking.stand_s=0.2",
            "push.start_s=0.4",
            "push.force_n=200",
            "sim.duration_s=0.6",
        ]
    )
    result = Trial(cfg).run().result()
    ts, m = result.timeseries, result.metrics
    walk = ts[ts["t_s"] >= 0.2]  # the walk runs past the trial's end
    cp_err = np.hypot(walk["cp_x_m"] - walk["cp_ref_x_m"], walk["cp_y_m"] - walk["cp_ref_y_m"])
    assert m.walking is not None and 0.0 < m.walking.rms_cp_tracking_m
    assert m.walking.rms_cp_tracking_m == pytest.approx(math.sqrt(np.mean(cp_err**2)))
    assert m.push == PushMetrics(0.4, 200.0, pytest.approx(200.0 * 0.1))
    assert m.base.simulated_s == pytest.approx(0.6)
