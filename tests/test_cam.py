"""A_cam, the tolerance cubic and the CAM controllers on their own."""

import math

import mujoco
import numpy as np
import pytest
from conftest import random_qpos, standing_data

from camctl.cam.controller import CamUpperBody
from camctl.cam.params import CamParams
from camctl.cam.tolerance import cam_tolerance
from camctl.controllers import hqp_cam, qp_cam
from camctl.robot.joints import CAM_JOINTS
from camctl.sim.sensors import Sensors


def test_a_cam_times_joint_velocity_is_mujocos_cam_when_only_cam_joints_move(robot, rng):
    m = robot.mj_model
    d = mujoco.MjData(m)
    sensors = Sensors(robot, standing_data(robot))
    cam = robot.joints.groups.cam
    for _ in range(20):
        d.qpos[:] = random_qpos(robot, rng)
        d.qvel[:] = 0.0
        qd = rng.normal(size=len(cam))
        d.qvel[robot.joints.mj_dof[cam]] = qd
        mujoco.mj_forward(m, d)
        mujoco.mj_subtreeVel(m, d)
        sensors.read(d)
        A_cam = sensors.state.cmm[3:5, robot.joints.pin_v[cam]]
        h_mj = d.subtree_angmom[robot.pelvis_body][:2]
        np.testing.assert_allclose(A_cam @ qd, h_mj, rtol=1e-6, atol=1e-9)


def _body_kinematics(m, d, qpos):
    """Each body's CoM position and orientation (MuJoCo's kinematics only, no velocities)."""
    d.qpos[:] = qpos
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    return d.xipos.copy(), d.ximat.reshape(-1, 3, 3).copy()


def test_a_cam_is_the_finite_difference_of_the_bodies_motion(robot, rng):
    """A_cam q_dot equals the CAM summed body by body, m (p - c) x v + R I R^T w, with each
    body's v and w taken by central differences of its pose when the CAM joints move by
    +-q_dot dt / 2: no velocity from MuJoCo or Pinocchio enters the reference."""
    m = robot.mj_model
    d = mujoco.MjData(m)
    cam = robot.joints.groups.cam
    sensors = Sensors(robot, standing_data(robot))
    dt = 1e-6
    for _ in range(3):
        q0 = random_qpos(robot, rng)
        qd = rng.normal(size=len(cam))
        step = np.zeros(m.nq)
        step[robot.joints.mj_qpos[cam]] = qd * dt / 2
        p_a, r_a = _body_kinematics(m, d, q0 - step)
        p_b, r_b = _body_kinematics(m, d, q0 + step)
        p, r = _body_kinematics(m, d, q0)
        com = np.sum(m.body_mass[:, None] * p, axis=0) / m.body_mass.sum()
        h = np.zeros(3)
        for i in range(1, m.nbody):
            v = (p_b[i] - p_a[i]) / dt
            w_skew = (r_b[i] - r_a[i]) @ r[i].T / dt
            w = np.array([w_skew[2, 1], w_skew[0, 2], w_skew[1, 0]])
            inertia = r[i] @ np.diag(m.body_inertia[i]) @ r[i].T
            h += m.body_mass[i] * np.cross(p[i] - com, v) + inertia @ w
        d.qpos[:] = q0
        d.qvel[:] = 0.0
        mujoco.mj_forward(m, d)
        sensors.read(d)
        a_cam = sensors.state.cmm[3:5, robot.joints.pin_v[cam]]
        np.testing.assert_allclose(a_cam @ qd, h[:2], rtol=1e-5, atol=1e-6)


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


def make_upper(robot, variant, **params):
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
    sensors = Sensors(robot, standing_data(robot))
    state = sensors.read(d)
    q_init = d.qpos[robot.joints.mj_qpos].copy()
    upper = CamUpperBody(robot, CamParams(**params), variant.levels, "daqp", q_init, 0.0005)
    return upper, state


def test_the_hqp_tracks_a_feasible_h_des_closer_than_the_1_to_1_qp(robot):
    h_des = np.array([0.5, -5.0])  # above 3 N m s: the HQP tolerance is 0
    errors = {}
    for variant in (hqp_cam, qp_cam):
        upper, state = make_upper(robot, variant)
        cmd = upper.update(state, h_des)
        errors[variant] = float(np.linalg.norm(upper.cam_cmd - h_des))
        assert np.all(np.abs(upper.qd_cmd) <= upper.params.velocity_limit_rad_s + 1e-9)
        np.testing.assert_array_equal(cmd.joints, robot.joints.index(list(CAM_JOINTS)))
        np.testing.assert_array_equal(cmd.qd_des_rad_s, upper.qd_cmd)
        np.testing.assert_array_equal(cmd.q_des_rad, upper.q_cmd)
    assert errors[hqp_cam] < 0.01  # only the w_q regulariser keeps level 1 off h_des
    assert errors[qp_cam] > 5 * errors[hqp_cam]  # the 1:1 return task pulls the QP off h_des


def test_the_position_bounds_keep_q_cmd_inside_the_soft_ranges(robot):
    upper, state = make_upper(robot, hqp_cam)
    for _ in range(4000):  # 2 s of a large constant h_des: the joints run into their ranges
        upper.update(state, np.array([0.0, -15.0]))
    assert np.all(upper.q_cmd >= upper.part("velocity_limit").q_min_rad - 1e-6)
    assert np.all(upper.q_cmd <= upper.part("velocity_limit").q_max_rad + 1e-6)
    assert np.any(
        np.isclose(upper.q_cmd, upper.part("velocity_limit").q_min_rad, atol=1e-3)
        | np.isclose(upper.q_cmd, upper.part("velocity_limit").q_max_rad, atol=1e-3)
    )


def test_with_small_h_des_the_hqp_returns_to_the_initial_pose(robot):
    upper, state = make_upper(robot, hqp_cam)
    upper.q_cmd += 0.1  # displaced from the initial pose
    for _ in range(8000):  # 4 s
        upper.update(state, np.zeros(2))
    np.testing.assert_allclose(
        upper.q_cmd, upper.part("pose_return").q_init_rad, atol=math.radians(1.0)
    )


def test_the_authors_a_cam_is_their_mass_matrix_formula_on_pinocchios_centroidal_terms(robot, rng):
    """M_r I_loc^-1 A_G (fact sheet 7.1) from CRBA blocks equals the same product built from
    Pinocchio's centroidal quantities: A_G its CMM, I_loc its centroidal inertia, M_r that
    inertia moved to the pelvis origin (parallel axes)."""
    import pinocchio as pin

    from camctl.cam.a_cam import AuthorsCmm

    jm = robot.joints
    cols = jm.pin_v[jm.groups.cam]
    authors = AuthorsCmm(robot.pin_model, jm.pin_q, cols)
    data = robot.pin_model.createData()
    for _ in range(5):
        q_rad = random_qpos(robot, rng)[jm.mj_qpos]
        q = pin.neutral(robot.pin_model)
        q[jm.pin_q] = q_rad
        pin.ccrba(robot.pin_model, data, q, np.zeros(robot.pin_model.nv))
        m, c = robot.mass_kg, data.com[0]
        inertia_at_com = data.Ig.inertia
        inertia_at_base = inertia_at_com + m * (c @ c * np.eye(3) - np.outer(c, c))
        expected = inertia_at_base @ np.linalg.solve(inertia_at_com, data.Ag[3:6, cols])
        rotation = pin.rpy.rpyToMatrix(*rng.uniform(-0.3, 0.3, 3))
        np.testing.assert_allclose(
            authors.rows_xy(q_rad, rotation), (rotation @ expected)[:2], atol=1e-9
        )


def test_the_authors_a_cam_is_larger_in_the_waist_pitch_column_as_the_fact_sheet_says(robot):
    upper, state = make_upper(robot, hqp_cam)
    authors, _ = make_upper(robot, hqp_cam, a_cam="authors")
    h_des = np.zeros(2)
    upper.update(state, h_des)
    authors.update(state, h_des)
    waist = list(CAM_JOINTS).index("Waist2_Joint")
    assert upper.part("cam").a_cam[1, waist] == pytest.approx(4.31, abs=0.01)  # exact CMM
    assert authors.part("cam").a_cam[1, waist] == pytest.approx(
        4.50, abs=0.01
    )  # fact sheet: 4.50 vs 4.31
    carries = (
        np.abs(upper.part("cam").a_cam[1]) > 1e-3
    )  # every column but waist roll's, which is ~0 in y
    np.testing.assert_allclose(
        authors.part("cam").a_cam[1, carries] / upper.part("cam").a_cam[1, carries],
        1.045,
        atol=0.002,
    )


def test_a_new_variant_is_a_level_builder_as_the_readme_shows(robot):
    """The README's HQP-CAM without the posture regulariser: a function, nothing else."""

    from camctl.cam.tolerance import relaxed_cam

    def levels(parts, params):
        cam = relaxed_cam(parts.task("cam"), params)  # the tolerance eps(|h_des|) of eq. 14
        return [[cam, parts.limit("velocity_limit")], [parts.task("pose_return")]]

    variant = type("Variant", (), {"levels": staticmethod(levels)})
    upper, state = make_upper(robot, variant)
    h_des = np.array([0.3, -1.5])
    upper.update(state, h_des)
    # Level 2 (the pose return) moves the CAM by at most the tolerance this builder gave.
    eps = cam_tolerance(float(np.hypot(*h_des)), 0.4, 1.0, 3.0)
    assert 0.1 < eps < 0.4 and upper.tolerance == pytest.approx(eps)
    assert np.all(np.abs(upper.cam_cmd - h_des) <= eps + 1e-6)
    assert np.abs(upper.cam_cmd - h_des).max() > 0.05  # and it does use it


def test_each_part_computes_the_papers_formula_from_the_tick(robot, rng):
    """The parts' tasks and limits against the plain formulas, at a random q_cmd."""
    from camctl.cam.params import soft_limits_rad
    from camctl.cam.tasks import CamTick

    upper, state = make_upper(robot, hqp_cam)
    p = upper.params
    part = upper.part
    cam_joints = robot.joints.index(list(CAM_JOINTS))
    q_init = state.q_rad[cam_joints]  # make_upper's initial pose, read back by the sensors
    lo = np.radians([p.soft_ranges_deg[n][0] for n in CAM_JOINTS])
    hi = np.radians([p.soft_ranges_deg[n][1] for n in CAM_JOINTS])
    np.testing.assert_allclose(np.stack(soft_limits_rad(p)), [lo, hi])
    for _ in range(5):
        q_cmd = q_init + rng.normal(scale=0.5, size=len(q_init))
        h_des = rng.normal(size=2)
        tick = CamTick(state, h_des, q_cmd)
        cam = part("cam").compute(tick)
        a_cam = state.cmm[3:5][:, robot.joints.pin_v[cam_joints]]
        np.testing.assert_array_equal(cam.A, a_cam)
        np.testing.assert_array_equal(cam.b, h_des)
        assert (cam.weight, cam.tolerance) == (p.w_cam, 0.0)
        ret = part("pose_return").compute(tick)
        np.testing.assert_allclose(ret.b, p.k_init_per_s * (q_init - q_cmd), rtol=1e-15)
        assert ret.A is None and ret.weight == p.w_init
        limit = part("velocity_limit").compute(tick)
        v = p.velocity_limit_rad_s
        np.testing.assert_allclose(limit.lb, np.clip(p.k_q_per_s * (lo - q_cmd), -v, v))
        np.testing.assert_allclose(limit.ub, np.clip(p.k_q_per_s * (hi - q_cmd), -v, v))
        posture = part("posture").compute(tick)
        assert posture.tolerance is None and not posture.b.any() and posture.weight == p.w_q


def test_a_part_that_no_level_lists_is_neither_built_nor_computed(robot):
    upper, state = make_upper(robot, hqp_cam)
    upper.update(state, np.array([0.5, -5.0]))
    assert np.abs(upper.cam_cmd - [0.5, -5.0]).max() < 0.01
    assert set(upper.parts) == {"cam", "posture", "velocity_limit", "pose_return"}
    with pytest.raises(KeyError, match="no CAM part 'hands'; parts: cam, "):
        upper.part("hands")


@pytest.mark.parametrize("policy", ["hold", "zero"])
def test_when_the_first_level_fails_hold_keeps_the_last_velocity_and_zero_stops(robot, policy):
    """``controller.cam.on_failure``: a tick whose first level is infeasible (bounds lb > ub)
    commands the last tick's q_dot* (``hold``) or q_dot* = 0 (``zero``), and q_cmd integrates it."""
    from camctl.hqp import Bounds

    infeasible = [False]

    def levels(parts, params):
        stack = hqp_cam.levels(parts, params)
        if infeasible[0]:
            n = len(CAM_JOINTS)
            stack[0].append(Bounds(np.full(n, 1.0), np.full(n, -1.0)))
        return stack

    variant = type("Variant", (), {"levels": staticmethod(levels)})
    upper, state = make_upper(robot, variant, on_failure=policy)
    h_des = np.array([0.5, -5.0])
    last = upper.update(state, h_des)
    qd_last, q_last = last.qd_des_rad_s.copy(), last.q_des_rad.copy()
    assert upper.failures == 0 and np.abs(qd_last).max() > 0.1
    infeasible[0] = True
    cmd = upper.update(state, h_des)
    assert upper.failures == 1
    expected = qd_last if policy == "hold" else np.zeros(len(CAM_JOINTS))
    np.testing.assert_array_equal(cmd.qd_des_rad_s, expected)
    np.testing.assert_array_equal(cmd.q_des_rad, q_last + expected * upper.dt)
