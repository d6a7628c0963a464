"""The CAM budget against what trials compute and do, and the LIPM-equivalent impulse."""

import math

import numpy as np
import pandas as pd
import pytest

from camctl.budget import cam_budget, torque_capped_j_eq_ns
from camctl.cam.controller import CamUpperBody
from camctl.cam.tasks import CamTick
from camctl.config import load_config
from camctl.metrics import cam_integral_metrics, soft_limit_times
from camctl.robot.joints import CAM_JOINTS
from camctl.trial import Trial
from camctl.walking.swing import smoothstep


@pytest.fixture(scope="module")
def budget():
    return cam_budget(load_config([]))


def test_the_budget_columns_are_the_a_cam_a_trial_computes_at_the_initial_pose(budget):
    trial = Trial(load_config(["sim.duration_s=0.01", "push=none"]))
    upper = trial.controller.upper_body
    assert isinstance(upper, CamUpperBody)
    tick = CamTick(trial.measured.state, np.zeros(2), upper.q_cmd)  # the initial pose
    a_cam = upper.part("cam").compute(tick).A
    columns = budget.joints[["a_x_nms_per_rad_s", "a_y_nms_per_rad_s"]].to_numpy().T
    np.testing.assert_allclose(columns, a_cam, atol=1e-9)
    assert list(budget.joints["joint"]) == list(CAM_JOINTS)
    # The audit's numbers: waist pitch carries 4.305 N m s per rad/s in y, every arm joint < 0.08.
    assert columns[1, 0] == pytest.approx(4.305, abs=1e-3)
    assert np.all(np.abs(columns[1, 2:]) < 0.08)


CHUNK_TICKS = 10
"""The driven joint's target moves every 5 ms (each ``Trial.run`` call collects garbage once)."""


@pytest.mark.slow
@pytest.mark.parametrize("joint, axis", [("Waist2_Joint", "y"), ("Upperbody_Joint", "x")])
def test_the_budget_integral_is_what_a_trial_driving_one_joint_to_its_soft_limit_makes(joint, axis):
    """A stand trial drives one joint to its soft minimum. Its CMM column (the trial's own
    Pinocchio pass) integrated over the joint's path, trapezoid over 5 ms steps, is the
    budget's H; the joint ends within 0.5 deg of the limit."""
    cfg = load_config(["controller=stand", "push=none", "sim.duration_s=0.4"])
    budget = cam_budget(cfg).joints.set_index("joint")
    trial = Trial(cfg)
    jm = trial.robot.joints
    j = jm.index([joint])[0]
    q0 = trial.controller.command.q_des_rad[j]
    q_min = math.radians(cfg.controller.cam.soft_ranges_deg[joint][0])
    row = 3 if axis == "x" else 4
    ramp_ticks = 0.6 * trial.n_ticks
    a_prev, q_prev, h_integral = trial.sensors.state.cmm[row, jm.pin_v[j]], q0, 0.0
    for k in range(CHUNK_TICKS, trial.n_ticks, CHUNK_TICKS):
        trial.controller.command.q_des_rad[j] = q0 + smoothstep(min(1.0, k / ramp_ticks)) * (
            q_min - q0
        )
        trial.run(until_tick=k)
        a, q = trial.sensors.state.cmm[row, jm.pin_v[j]], trial.sensors.state.q_rad[j]
        h_integral += 0.5 * (a + a_prev) * (q - q_prev)
        a_prev, q_prev = a, q
    assert abs(q_prev - q_min) < math.radians(0.5)
    expected = budget.loc[joint, f"h{axis}_to_min_nms2"]
    assert abs(expected) > 1.0
    assert h_integral == pytest.approx(expected, rel=0.03)


def test_the_totals_take_each_joint_to_the_end_that_helps(budget):
    joints = budget.joints
    minus_x = budget.totals.set_index("push").loc["-x"]
    helps = np.minimum(0.0, joints[["hy_to_min_nms2", "hy_to_max_nms2"]].min(axis=1)).sum()
    assert minus_x["h_integral_nms2"] == pytest.approx(helps)
    # Waist pitch carries most of the upper body's usable h_y (the audit: about 94 %).
    assert joints.iloc[0]["hy_to_min_nms2"] / helps > 0.8
    # Each delivery bound is tighter than the one before.
    assert minus_x["j_eq_instant_ns"] > minus_x["j_eq_velocity_ns"] > minus_x["j_eq_torque_cap_ns"]
    assert minus_x["force_equivalent_n"] == pytest.approx(minus_x["j_eq_torque_cap_ns"] / 0.1)


def test_the_torque_capped_j_eq_is_the_integral_of_its_ramp():
    omega, c_z, tau, h = 3.69, 0.72, 20.0, 1.75
    end_s = math.sqrt(2 * h / tau)
    t = np.linspace(0.0, end_s, 200001)
    ramp = tau * t
    assert np.trapezoid(ramp, t) == pytest.approx(h, rel=1e-9)
    numeric = omega / c_z * np.trapezoid(ramp * np.exp(-omega * t), t)
    assert torque_capped_j_eq_ns(h, tau, omega, c_z) == pytest.approx(numeric, rel=1e-8)


def test_trial_metrics_integrate_the_commanded_cam_from_the_push_on():
    t = np.arange(0.0, 3.0, 0.005)
    # -2 N m s for 0.5 s after a push at 1 s, then +1 N m s for 1 s: the return to the pose.
    h_y = np.where((t > 1.0) & (t <= 1.5), -2.0, np.where((t > 1.5) & (t <= 2.5), 1.0, 0.0))
    ts = pd.DataFrame({"t_s": t, "cam_cmd_x_nms": 0.0 * t, "cam_cmd_y_nms": h_y})
    omega, g = 3.7, 9.81
    m = cam_integral_metrics(ts, 1.0, omega, g)
    assert m["cam_cmd_y_integral_nms2"] == pytest.approx(-1.0, abs=0.011)
    exact = (
        omega**3
        / g
        * (2.0 * (1.0 - math.exp(-omega * 0.5)) - (math.exp(-omega * 0.5) - math.exp(-omega * 1.5)))
        / omega
    )
    assert m["j_eq_x_ns"] == pytest.approx(exact, rel=0.02)  # positive: against a -x push
    assert m["j_eq_y_ns"] == 0.0


def test_soft_limit_times_are_the_first_time_at_a_range_end():
    t = np.arange(0.0, 2.0, 0.01)
    q = np.radians(np.clip(40.0 * (t - 1.0), 0.0, None))  # 0 deg until 1 s, then 40 deg/s
    ts = pd.DataFrame({"t_s": t, "q_cmd_Waist2_rad": q, "q_cmd_Upperbody_rad": 0.0 * t})
    limits = {
        "Waist2_Joint": (math.radians(-20), math.radians(20)),
        "Upperbody_Joint": (math.radians(-20), math.radians(20)),
    }
    out = soft_limit_times(ts, 0.5, limits)
    assert out["soft_limit_time_Waist2_s"] == pytest.approx(1.49, abs=0.011)  # 19.5 deg at 1.49 s
    assert math.isnan(out["soft_limit_time_Upperbody_s"])
