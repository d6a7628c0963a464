"""busy_arms: the hand task's Jacobian, the three-level stack's priorities, a pushed trial."""

import copy

import numpy as np
import pinocchio as pin
import pytest
from test_cam import make_upper

from camctl.cam.controller import CamParts
from camctl.cam.tasks import CamTick
from camctl.cam.tasks.hand_hold import WRIST_FRAMES
from camctl.cam.tolerance import cam_tolerance
from camctl.config import load_config
from camctl.controllers import busy_arms, hqp_cam
from camctl.hqp import solve_stack
from camctl.trial import Trial


def test_the_hand_task_is_the_finite_difference_of_the_wrists_in_the_pelvis_frame(robot, rng):
    upper, state = make_upper(robot, busy_arms)
    hands = upper.part("hand_hold")
    q_cmd = upper.q_cmd + rng.normal(scale=0.2, size=8)
    task = hands.compute(CamTick(state, np.zeros(2), q_cmd))
    # The wrists from a plain Pinocchio pass: pelvis at the origin, the other joints where
    # make_upper started them (read back by the sensors).
    q = pin.neutral(robot.pin_model)
    q[robot.joints.pin_q] = state.q_rad

    def wrists(q_cam):
        q[robot.joints.pin_q[robot.joints.groups.cam]] = q_cam
        data = robot.pin_model.createData()
        pin.framesForwardKinematics(robot.pin_model, data, q)
        ids = [robot.pin_model.getFrameId(n) for n in WRIST_FRAMES]
        return np.concatenate([data.oMf[i].translation for i in ids])

    step = 1e-6
    fd = np.column_stack(
        [(wrists(q_cmd + step * e) - wrists(q_cmd - step * e)) / (2 * step) for e in np.eye(8)]
    )
    np.testing.assert_allclose(task.A, fd, atol=1e-8)
    cam = robot.joints.groups.cam
    np.testing.assert_allclose(hands.p_init_m, wrists(state.q_rad[cam]), atol=1e-12)
    np.testing.assert_allclose(task.b, upper.params.k_init_per_s * (hands.p_init_m - wrists(q_cmd)))
    assert np.abs(task.A[:, :2]).max() > 0.1  # the waist moves the hands: the arms must follow


def test_the_hands_keep_priority_and_the_cam_keeps_its_tolerance_over_the_pose_return(robot):
    upper, state = make_upper(robot, busy_arms)
    hands = upper.part("hand_hold")
    h_des = np.array([0.3, -2.0])  # between 1 and 3 N m s: a tolerance between 0 and eps_max
    recorded = []
    upper.recorder = lambda levels: recorded.append(copy.deepcopy(levels))
    upper.update(state, h_des)
    stack = solve_stack(recorded[0], initvals=np.zeros(8))
    np.testing.assert_array_equal(stack.x, upper.qd_cmd)  # the stack the controller solved
    x1, x2, x3 = (level.x for level in stack.levels)
    A_hand = hands.task.A
    # Strict, preserved below: a band of 1e-9 held to DAQP's primal tolerance (1e-6).
    np.testing.assert_allclose(A_hand @ x3, A_hand @ x1, atol=1e-6)
    A_cam = upper.part("cam").task.A
    eps = cam_tolerance(float(np.hypot(*h_des)), 0.4, 1.0, 3.0)
    assert 0.0 < eps < 0.4 and upper.tolerance == pytest.approx(eps)  # the CAM's, not 0
    assert np.all(np.abs(A_cam @ x3 - A_cam @ x2) <= eps + 1e-6)
    # Only the two directions the hands leave free: less CAM than hqp_cam commands.
    free, _ = make_upper(robot, hqp_cam)
    free.update(state, h_des)
    assert np.abs(upper.cam_cmd - h_des).max() > np.abs(free.cam_cmd - h_des).max()


def test_a_pushed_busy_arms_trial_holds_its_commanded_hands_and_swings_its_waist():
    cfg = load_config(
        [
            "controller=busy_arms",
            "push.force_n=450",  # standing on both feet: enough to need CAM
            "push.start_s=0.2",
            "sim.duration_s=0.8",
            "sim.snapshot_times_s=[]",
        ]
    )
    trial = Trial(cfg).run()
    result = trial.result()
    ts = result.timeseries
    assert result.metrics["outcome"] != "fell" and result.metrics["qp_failures"] == 0
    assert np.degrees(np.ptp(ts["q_cmd_Waist2_rad"])) > 1.0  # the push is answered by the waist
    hands = trial.controller.upper_body.part("hand_hold")
    q_cmd = ts[[c for c in ts.columns if c.startswith("q_cmd_")]].to_numpy()
    drift_m = max(np.abs(hands.wrists_in_pelvis_m(q) - hands.p_init_m).max() for q in q_cmd)
    assert drift_m < 1e-4  # the commanded hands stay within 0.1 mm of where they started


def test_holding_the_hands_costs_the_waist_little_of_its_cam(robot):
    """On the hand task's null space a rad/s of waist pitch (roll 0) moves nearly the CAM of the
    waist pitch column alone: what busy hands lose is the arms' own swing, not the waist's."""
    upper, state = make_upper(robot, busy_arms)
    tick = CamTick(state, np.zeros(2), upper.q_cmd)
    A_cam = upper.part("cam").compute(tick).A
    J_hands = upper.part("hand_hold").compute(tick).A
    _, _, vt = np.linalg.svd(J_hands)
    null = vt[6:].T  # 8 x 2: the directions the hands leave free
    assert np.abs(J_hands @ null).max() < 1e-10
    waist_pitch = null @ np.linalg.solve(null[:2], [1.0, 0.0])  # waist pitch 1, roll 0
    assert np.abs(waist_pitch[2:]).max() > 0.05  # the arms follow the torso to hold the hands
    held, free = A_cam[1] @ waist_pitch, A_cam[1, 0]
    assert free > 3.0 and abs(held / free - 1.0) < 0.05


def test_the_hand_level_solves_with_joints_pinned_at_their_bounds(robot, rng):
    """Six hand rows on eight joints: the level needs its damping for DAQP to solve every
    problem, also with q_cmd outside the soft ranges (bounds pinned at +-v), elbows near
    straight, large hand errors and a random warm start."""
    upper, state = make_upper(robot, busy_arms)
    q0 = upper.q_cmd.copy()
    failures = 0
    for k in range(1000):
        q_cmd = q0 + rng.normal(scale=0.4, size=8)
        if k % 4 == 0:
            q_cmd[[4, 7]] = rng.normal(scale=0.01, size=2)  # both elbows near straight
        tick = CamTick(state, rng.normal(scale=4.0, size=2), q_cmd)
        levels = busy_arms.levels(CamParts(upper.part, tick), upper.params)
        failures += not solve_stack(levels, initvals=rng.normal(size=8)).success
    assert failures == 0
