"""The re-planned swing leg's feed-forward: the leg's inertia and its joint accelerations."""

from types import SimpleNamespace

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from camctl.balance.leg_targets import LEG_NAMES, LegTargets
from camctl.config import load_config
from camctl.robot.state import StateConverter
from camctl.sim.pd import JointCommand
from camctl.sim.sensors import ModelState
from camctl.walking.support_frame import PlanFrame
from camctl.walking.swing_feedforward import LegInertia, SwingFeedforward, path_acceleration_rad_s2


def _leg_indices(robot):
    jm = robot.joints
    legs = np.concatenate([jm.index([f"{s}_{n}_Joint" for n in LEG_NAMES]) for s in ("L", "R")])
    return jm.pin_q[legs], jm.pin_v[legs]


@pytest.mark.parametrize("leg", [0, 1])
def test_the_leg_inertia_is_the_legs_block_of_both_engines_mass_matrix(robot, rng, leg):
    pm = robot.pin_model
    pin_q, pin_v = _leg_indices(robot)
    inertia = LegInertia(pm, pin_q, pin_v)
    q = pin.randomConfiguration(pm, -np.ones(pm.nq), np.ones(pm.nq))
    q[3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(*rng.uniform(-0.4, 0.4, 3))).coeffs()
    full = pin.crba(pm, pm.createData(), q)
    full = np.triu(full) + np.triu(full, 1).T
    rows = slice(6 * leg, 6 * leg + 6)
    got = inertia.matrix(leg, q[pin_q[rows]])
    np.testing.assert_allclose(got, full[np.ix_(pin_v[rows], pin_v[rows])], atol=1e-12)
    assert np.all(np.linalg.eigvalsh(got) > 0.0)

    mj, data = robot.mj_model, mujoco.MjData(robot.mj_model)
    converter = StateConverter(robot.joints, pm.nq, pm.nv)
    data.qpos[:], _ = converter.to_mujoco(q, np.zeros(pm.nv))
    mujoco.mj_forward(mj, data)
    dense = np.zeros((mj.nv, mj.nv))
    mujoco.mj_fullM(mj, data, dense)
    dofs = robot.joints.mj_dof[robot.joints.index([f"{'LR'[leg]}_{n}_Joint" for n in LEG_NAMES])]
    np.testing.assert_allclose(got, dense[np.ix_(dofs, dofs)], atol=1e-6)


@pytest.mark.parametrize("leg", [0, 1])
def test_the_path_acceleration_is_the_joints_second_derivative(robot, rng, leg):
    """Joints on a parabola with the foot kept flat: the planned ankle path's IK gives its qdd."""
    pm, pdata = robot.pin_model, robot.pin_model.createData()
    legs = LegTargets(robot, load_config([]).balance, 0.0005)
    side = "LR"[leg]
    idx = [pm.idx_qs[pm.getJointId(f"{side}_{n}_Joint")] for n in LEG_NAMES]
    ankle = pm.getFrameId(f"{side}_AnkleRoll_Link")
    base_m, dt, lift = rng.uniform(-0.5, 0.5, 3), 0.0005, 0.012
    q0 = np.array([0.0, 0.1 * (1 - 2 * leg), -0.4, 0.8, 0.0, 0.0])
    qd0, qdd = np.array([0.0, 0.3, -0.6, 1.2, 0.0, 0.0]), np.array([0.0, -2.0, 3.0, -5.0, 0, 0])
    for v in (qd0, qdd):  # the foot stays parallel to the pelvis
        v[4], v[5] = -(v[2] + v[3]), -v[1]
    q0[4], q0[5] = -(q0[2] + q0[3]), -q0[1]
    path = []
    for t in (-dt, 0.0, dt):
        q = pin.neutral(pm)
        q[0:3] = base_m
        q[idx] = q0 + qd0 * t + 0.5 * qdd * t * t
        pin.framesForwardKinematics(pm, pdata, q)
        path.append(pdata.oMf[ankle].translation - [0.0, 0.0, lift])
    state = ModelState(base_pos_in_world_m=base_m, base_rot_in_world=np.eye(3))
    frame = PlanFrame(0, 1 - leg, 1 - leg, np.zeros((2, 3)), np.zeros(2), np.zeros(2))
    zmp = SimpleNamespace(
        foot_pitch_rad=np.zeros(2), foot_roll_rad=np.zeros(2), ankle_lift_m=np.full(2, lift)
    )
    got = path_acceleration_rad_s2(legs, state, frame, zmp, leg, np.array(path), dt)
    np.testing.assert_allclose(got, qdd, atol=2e-3)


def test_apply_adds_the_swing_legs_inertial_torques_to_the_command(robot, rng):
    """tau_ff += M_leg(q) qdd on the swing leg alone, qdd from the path at k - 1, k, k + 1."""
    pm, pdata = robot.pin_model, robot.pin_model.createData()
    dt, leg, k = 0.0005, 1, 10
    legs = LegTargets(robot, load_config([]).balance, dt)
    feed = SwingFeedforward(legs, robot, dt)
    idx = [pm.idx_qs[pm.getJointId(f"R_{n}_Joint")] for n in LEG_NAMES]
    ankle = pm.getFrameId("R_AnkleRoll_Link")
    q0 = np.array([0.0, -0.1, -0.4, 0.8, -0.4, 0.1])
    qdd = np.array([0.0, -2.0, 3.0, -5.0, 2.0, 2.0])  # the foot stays parallel to the pelvis
    feet = np.full((30, 2, 3), 0.05)  # every other tick's target far off the parabola
    for i, t in enumerate((-dt, 0.0, dt)):
        q = pin.neutral(pm)
        q[idx] = q0 + 0.5 * qdd * t * t
        pin.framesForwardKinematics(pm, pdata, q)
        feet[k - 1 + i, leg] = pdata.oMf[ankle].translation
    state = ModelState(
        q_rad=np.zeros(robot.joints.n), base_pos_in_world_m=np.zeros(3), base_rot_in_world=np.eye(3)
    )
    state.q_rad[legs.joints[6:]] = q0
    frame = PlanFrame(k, 0, 0, feet[k], np.zeros(2), np.zeros(2))
    zmp = SimpleNamespace(
        foot_pitch_rad=np.zeros(2), foot_roll_rad=np.zeros(2), ankle_lift_m=np.zeros(2)
    )
    command = JointCommand.zeros(robot.joints.n)
    command.tau_ff_nm[:] = 1.0  # what the merge wrote: kept, and added to
    feed.apply(leg, legs.joints * 0.0, state, frame, zmp, feet, command)
    inertia = LegInertia(pm, *_leg_indices(robot)).matrix(leg, q0)
    swing = legs.joints[6:]
    np.testing.assert_allclose(command.tau_ff_nm[swing], 1.0 + inertia @ qdd, atol=1e-2)
    others = np.setdiff1d(np.arange(robot.joints.n), swing)
    assert np.all(command.tau_ff_nm[others] == 1.0)
    assert np.all(command.qd_des_rad_s == 0.0)  # a swing's first tick has no rate yet
