"""MuJoCo and Pinocchio describe the same robot; load-time edits change only what they should."""

import mujoco
import numpy as np
import pinocchio as pin
import pytest
from conftest import random_qpos

from camctl.errors import ConfigError
from camctl.robot.joints import CAM_JOINTS
from camctl.robot.model import load_robot
from camctl.robot.params import RobotConfig
from camctl.robot.state import StateConverter


def test_the_model_has_33_actuated_joints_and_the_8_cam_joints(robot):
    assert robot.joints.n == 33
    assert robot.mj_model.nu == 33
    assert [robot.joints.names[i] for i in robot.joints.groups.cam] == list(CAM_JOINTS)
    assert len(robot.joints.groups.legs) == 12
    assert len(robot.joints.groups.arms) == 16


def test_total_mass_agrees(robot):
    mj_mass = float(np.sum(robot.mj_model.body_mass))
    assert robot.mass_kg == pytest.approx(mj_mass, abs=1e-9)
    assert mj_mass == pytest.approx(94.21124, abs=1e-4)


def test_com_and_sole_frames_agree_at_random_configurations(robot_any_inertials, rng):
    robot = robot_any_inertials
    m = robot.mj_model
    d = mujoco.MjData(m)
    conv = StateConverter(robot.joints, m.nq, m.nv)
    pdata = robot.pin_model.createData()
    for _ in range(20):
        d.qpos[:] = random_qpos(robot, rng)
        mujoco.mj_forward(m, d)
        q, _ = conv.to_pinocchio(d.qpos, d.qvel)
        com = pin.centerOfMass(robot.pin_model, pdata, q)
        pin.updateFramePlacements(robot.pin_model, pdata)
        np.testing.assert_allclose(com, d.subtree_com[robot.pelvis_body], atol=1e-9)
        for frame, site in zip(robot.sole_frames, robot.sole_sites, strict=True):
            np.testing.assert_allclose(pdata.oMf[frame].translation, d.site_xpos[site], atol=1e-9)
            np.testing.assert_allclose(
                pdata.oMf[frame].rotation, d.site_xmat[site].reshape(3, 3), atol=1e-9
            )


def test_cmm_times_velocity_equals_mujoco_centroidal_angular_momentum(robot_any_inertials, rng):
    robot = robot_any_inertials
    m = robot.mj_model
    d = mujoco.MjData(m)
    conv = StateConverter(robot.joints, m.nq, m.nv)
    pdata = robot.pin_model.createData()
    for _ in range(20):
        d.qpos[:] = random_qpos(robot, rng)
        d.qvel[:] = rng.normal(scale=1.0, size=m.nv)
        mujoco.mj_forward(m, d)
        mujoco.mj_subtreeVel(m, d)
        q, v = conv.to_pinocchio(d.qpos, d.qvel)
        pin.ccrba(robot.pin_model, pdata, q, v)
        h_pin = pdata.Ag @ v
        np.testing.assert_allclose(h_pin[3:], d.subtree_angmom[robot.pelvis_body], atol=1e-8)
        np.testing.assert_allclose(
            h_pin[:3], robot.mass_kg * d.subtree_linvel[robot.pelvis_body], atol=1e-8
        )


def test_state_conversion_round_trips(robot, rng):
    m = robot.mj_model
    conv = StateConverter(robot.joints, m.nq, m.nv)
    for _ in range(10):
        qpos = random_qpos(robot, rng)
        qvel = rng.normal(size=m.nv)
        q, v = conv.to_pinocchio(qpos, qvel)
        qpos2, qvel2 = conv.to_mujoco(q.copy(), v.copy())
        np.testing.assert_allclose(qpos2, qpos, atol=1e-12)
        np.testing.assert_allclose(qvel2, qvel, atol=1e-12)


def test_state_conversion_maps_joints_by_name(robot):
    m = robot.mj_model
    conv = StateConverter(robot.joints, m.nq, m.nv)
    qpos = robot.q_keyframe.copy()
    elbow = m.joint("L_Elbow_Joint").qposadr[0]
    qpos[elbow] = 0.123
    q, _ = conv.to_pinocchio(qpos, np.zeros(m.nv))
    pm = robot.pin_model
    assert q[pm.idx_qs[pm.getJointId("L_Elbow_Joint")]] == 0.123


@pytest.mark.parametrize("scale", [0.85, 0.7])
def test_foot_scale_changes_the_sole_boxes_and_nothing_else(robot, scale):
    scaled = load_robot(RobotConfig(foot_scale=scale))
    a, b = robot.mj_model, scaled.mj_model
    soles = list(robot.sole_geoms)
    for g in soles:
        np.testing.assert_allclose(b.geom_size[g][:2], scale * a.geom_size[g][:2])
        assert b.geom_size[g][2] == a.geom_size[g][2]
        assert b.geom_pos[g][0] == pytest.approx(scale * a.geom_pos[g][0])
        np.testing.assert_array_equal(b.geom_pos[g][1:], a.geom_pos[g][1:])
    others = np.setdiff1d(np.arange(a.ngeom), soles)
    np.testing.assert_array_equal(b.geom_size[others], a.geom_size[others])
    np.testing.assert_array_equal(b.geom_pos[others], a.geom_pos[others])
    for name in (
        "body_mass",
        "body_inertia",
        "body_ipos",
        "body_pos",
        "jnt_range",
        "dof_damping",
        "dof_frictionloss",
        "actuator_ctrlrange",
        "site_pos",
    ):
        np.testing.assert_array_equal(getattr(b, name), getattr(a, name), err_msg=name)
    # The sole's toe is 0.18 m and its heel 0.12 m from the ankle at scale 1.
    g = soles[0]
    toe = b.geom_pos[g][0] + b.geom_size[g][0]
    heel = b.geom_size[g][0] - b.geom_pos[g][0]
    assert (toe, heel) == pytest.approx((0.18 * scale, 0.12 * scale))


def test_catalog_actuators_change_limits_and_friction(robot):
    catalog = load_robot(RobotConfig(actuators="catalog"))
    elbow = robot.joints.index(["L_Elbow_Joint"])[0]
    assert robot.torque_limit_nm[elbow] == 300.0
    assert catalog.torque_limit_nm[elbow] == 23.0
    dof = catalog.joints.mj_dof[elbow]
    assert catalog.mj_model.dof_frictionloss[dof] == pytest.approx(3.7)
    np.testing.assert_array_equal(catalog.mj_model.body_mass, robot.mj_model.body_mass)


def test_latest_inertials_replace_the_head_and_nothing_else(robot):
    latest = load_robot(RobotConfig(inertials="latest"))
    head = robot.mj_model.body("Head_Link").id
    assert latest.mj_model.body_mass[head] == pytest.approx(1.417)
    assert latest.mass_kg == pytest.approx(94.21124 - 0.006332 + 1.417, abs=1e-4)
    assert latest.mass_kg == pytest.approx(float(np.sum(latest.mj_model.body_mass)), abs=1e-9)
    others = np.setdiff1d(np.arange(robot.mj_model.nbody), [head])
    for name in ("body_mass", "body_inertia", "body_ipos", "body_iquat"):
        a, b = getattr(robot.mj_model, name), getattr(latest.mj_model, name)
        np.testing.assert_array_equal(b[others], a[others], err_msg=name)
    np.testing.assert_allclose(latest.mj_model.body_ipos[head], [0.037, 0.0, 0.071])
    # MuJoCo's principal moments and axes give back the file's full inertia, off-diagonals too.
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, latest.mj_model.body_iquat[head])
    rot = rot.reshape(3, 3)
    full = rot @ np.diag(latest.mj_model.body_inertia[head]) @ rot.T
    expected = [[0.0079, 0.0, 0.0025], [0.0, 0.012, 0.0], [0.0025, 0.0, 0.01]]
    np.testing.assert_allclose(full, expected, atol=1e-12)
    # And Pinocchio's head joint carries exactly the same body.
    jid = latest.pin_model.getJointId("Head_Joint")
    np.testing.assert_allclose(latest.pin_model.inertias[jid].inertia, expected, atol=1e-12)
    np.testing.assert_allclose(latest.pin_model.inertias[jid].lever, [0.037, 0.0, 0.071])


def test_load_time_errors_name_the_key():
    with pytest.raises(
        ConfigError, match=r"robot.foot_scale: must be a finite number in \(0.25, 2\]"
    ):
        load_robot(RobotConfig(foot_scale=0.0))
    with pytest.raises(
        ConfigError, match=r"robot.actuators: unknown name 'x'; choose one of: paper_era, catalog"
    ):
        load_robot(RobotConfig(actuators="x"))
    with pytest.raises(
        ConfigError, match=r"robot.inertials: unknown name 'x'; choose one of: paper_era, latest"
    ):
        load_robot(RobotConfig(inertials="x"))
    with pytest.raises(
        ConfigError, match=r"robot.model: unknown model 'atlas'; choose one of: tocabi"
    ):
        load_robot(RobotConfig(model="atlas"))


def test_solver_options_are_the_papers(robot):
    opt = robot.mj_model.opt
    assert opt.timestep == 0.0005
    assert opt.solver == mujoco.mjtSolver.mjSOL_NEWTON
    assert opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    assert opt.noslip_iterations == 30
