"""The re-planned swing leg's feed-forward: the leg's inertia and its joint accelerations."""

from types import SimpleNamespace

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from camctl.balance.leg_targets import LEG_NAMES, LegTargets
from camctl.config import load_config
from camctl.robot.state import StateConverter
from camctl.sim.sensors import ModelState
from camctl.walking.support_frame import PlanFrame
from camctl.walking.swing_feedforward import LegInertia, path_acceleration_rad_s2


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
