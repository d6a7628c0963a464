"""A_cam, the tolerance cubic and the CAM controllers on their own."""

import math

import mujoco
import numpy as np
import pytest
from conftest import random_qpos

from camctl.cam.controller import CamUpperBody
from camctl.cam.params import CamParams
from camctl.cam.tolerance import cam_tolerance
from camctl.sim.pd import JointCommand
from camctl.sim.sensors import Sensors


def test_a_cam_times_joint_velocity_is_mujocos_cam_when_only_cam_joints_move(robot, rng):
    m = robot.mj_model
    d = mujoco.MjData(m)
    sensors = Sensors(robot, omega_rad_s=3.69)
    cam = robot.joints.groups.cam
    for _ in range(20):
        d.qpos[:] = random_qpos(robot, rng)
        d.qvel[:] = 0.0
        qd = rng.normal(size=len(cam))
        d.qvel[robot.joints.mj_dof[cam]] = qd
        mujoco.mj_forward(m, d)
        mujoco.mj_subtreeVel(m, d)
        sensors.read(d)
        A_cam = sensors.pin_data.Ag[3:5, robot.joints.pin_v[cam]]
        h_mj = d.subtree_angmom[robot.pelvis_body][:2]
        np.testing.assert_allclose(A_cam @ qd, h_mj, rtol=1e-6, atol=1e-9)


def test_a_cam_predicts_the_finite_difference_of_mujocos_cam(robot, rng):
    """Moving the CAM joints for one tick changes the momentum by A_cam * dq / dt (1e-6 rel)."""
    m = robot.mj_model
    d = mujoco.MjData(m)
    sensors = Sensors(robot, omega_rad_s=3.69)
    cam = robot.joints.groups.cam
    dt = 1e-7
    d.qpos[:] = random_qpos(robot, rng)
    qd = rng.normal(size=len(cam))
    d.qvel[:] = 0.0
    d.qvel[robot.joints.mj_dof[cam]] = qd
    mujoco.mj_forward(m, d)
    mujoco.mj_subtreeVel(m, d)
    h0 = d.subtree_angmom[robot.pelvis_body][:2].copy()
    sensors.read(d)
    A0 = sensors.pin_data.Ag[3:5, robot.joints.pin_v[cam]].copy()
    d.qpos[robot.joints.mj_qpos[cam]] += qd * dt
    mujoco.mj_forward(m, d)
    mujoco.mj_subtreeVel(m, d)
    h1 = d.subtree_angmom[robot.pelvis_body][:2]
    sensors.read(d)
    A1 = sensors.pin_data.Ag[3:5, robot.joints.pin_v[cam]]
    np.testing.assert_allclose((A1 - A0) @ qd / dt, (h1 - h0) / dt, rtol=1e-3, atol=1e-3)
    np.testing.assert_allclose(A0 @ qd, h0, rtol=1e-6)


@pytest.mark.parametrize(
    ("h", "eps"),
    [(0.0, 0.4), (1.0, 0.4), (2.0, 0.2), (3.0, 0.0), (9.0, 0.0), (1.5, 0.4 * (1 - 0.15625))],
)
def test_the_tolerance_is_the_papers_cubic(h, eps):
    assert cam_tolerance(h, 0.4, 1.0, 3.0) == pytest.approx(eps)


def test_the_tolerance_is_smooth_at_both_ends():
    def slope(h):
        return (
            cam_tolerance(h + 1e-6, 0.4, 1.0, 3.0) - cam_tolerance(h - 1e-6, 0.4, 1.0, 3.0)
        ) / 2e-6

    assert abs(slope(1.0)) < 1e-4 and abs(slope(3.0)) < 1e-4
    assert slope(2.0) == pytest.approx(-0.3, rel=1e-4)


def make_upper(robot, hierarchical, **params):
    d = mujoco.MjData(robot.mj_model)
    d.qpos[:] = robot.q_keyframe
    init = {
        "L_Shoulder2_Joint": 10,
        "L_Shoulder3_Joint": 70,
        "L_Elbow_Joint": -90,
        "R_Shoulder2_Joint": -10,
        "R_Shoulder3_Joint": -70,
        "R_Elbow_Joint": 90,
    }
    for name, deg in init.items():
        d.qpos[robot.mj_model.joint(name).qposadr[0]] = math.radians(deg)
    mujoco.mj_forward(robot.mj_model, d)
    sensors = Sensors(robot, omega_rad_s=3.69)
    state = sensors.read(d)
    q_init = d.qpos[robot.joints.mj_qpos].copy()
    upper = CamUpperBody(robot, sensors, CamParams(**params), hierarchical, "daqp", q_init, 0.0005)
    return upper, state


def test_the_hqp_tracks_a_feasible_h_des_closer_than_the_1_to_1_qp(robot):
    h_des = np.array([0.5, -5.0])  # above 3 N m s: the HQP tolerance is 0
    errors = {}
    for hierarchical in (True, False):
        upper, state = make_upper(robot, hierarchical)
        cmd = JointCommand.zeros(robot.joints.n)
        upper.update(state, h_des, cmd)
        errors[hierarchical] = float(np.linalg.norm(upper.cam_cmd - h_des))
        assert np.all(np.abs(upper.qd_cmd) <= upper.params.velocity_limit_rad_s + 1e-9)
        np.testing.assert_allclose(cmd.qd_des_rad_s[upper.idx], upper.qd_cmd)
    assert errors[True] < 0.01  # only the w_q regulariser keeps level 1 off h_des
    assert errors[False] > 5 * errors[True]  # the 1:1 return task pulls the QP off h_des


def test_the_position_bounds_keep_q_cmd_inside_the_soft_ranges(robot):
    upper, state = make_upper(robot, True)
    cmd = JointCommand.zeros(robot.joints.n)
    for _ in range(4000):  # 2 s of a large constant h_des: the joints run into their ranges
        upper.update(state, np.array([0.0, -15.0]), cmd)
    assert np.all(upper.q_cmd >= upper.q_min - 1e-6)
    assert np.all(upper.q_cmd <= upper.q_max + 1e-6)
    assert np.any(
        np.isclose(upper.q_cmd, upper.q_min, atol=1e-3)
        | np.isclose(upper.q_cmd, upper.q_max, atol=1e-3)
    )


def test_with_small_h_des_the_hqp_returns_to_the_initial_pose(robot):
    upper, state = make_upper(robot, True)
    cmd = JointCommand.zeros(robot.joints.n)
    upper.q_cmd += 0.1  # displaced from the initial pose
    for _ in range(8000):  # 4 s
        upper.update(state, np.zeros(2), cmd)
    np.testing.assert_allclose(upper.q_cmd, upper.q_init, atol=math.radians(1.0))
