"""Leg IK round-trips through the model's forward kinematics."""

import numpy as np
import pinocchio as pin
import pytest

from camctl.balance.leg_ik import leg_ik


@pytest.mark.parametrize("side", ["L", "R"])
def test_leg_ik_round_trips_through_forward_kinematics(robot, rng, side):
    pm = robot.pin_model
    pdata = pm.createData()
    hip = pm.getFrameId(f"{side}_HipRoll_Link")
    ankle = pm.getFrameId(f"{side}_AnkleRoll_Link")
    joints = [
        f"{side}_{n}_Joint"
        for n in ("HipYaw", "HipRoll", "HipPitch", "Knee", "AnklePitch", "AnkleRoll")
    ]
    idx = [pm.idx_qs[pm.getJointId(n)] for n in joints]
    for _ in range(50):
        q = pin.neutral(pm)
        angles = np.array(
            [
                rng.uniform(-0.5, 0.5),
                rng.uniform(-0.4, 0.4),
                rng.uniform(-1.0, 0.5),
                rng.uniform(0.1, 2.0),
                rng.uniform(-0.8, 0.6),
                rng.uniform(-0.4, 0.4),
            ]
        )
        q[idx] = angles
        # Rz(yaw) Ry(pitch) Rx(roll)
        base = pin.rpy.rpyToMatrix(
            rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.5, 0.5)
        )
        q[3:7] = pin.Quaternion(base).coeffs()
        q[0:3] = rng.uniform(-1, 1, 3)
        pin.framesForwardKinematics(pm, pdata, q)
        target = pdata.oMf[ankle].copy()
        solved = leg_ik(
            pdata.oMf[hip].translation,
            base,
            target.translation,
            target.rotation,
            thigh_m=0.35,
            shank_m=0.35,
        )
        np.testing.assert_allclose(solved, angles, atol=1e-9)
        q[idx] = solved
        pin.framesForwardKinematics(pm, pdata, q)
        np.testing.assert_allclose(pdata.oMf[ankle].translation, target.translation, atol=1e-9)
        np.testing.assert_allclose(pdata.oMf[ankle].rotation, target.rotation, atol=1e-9)
