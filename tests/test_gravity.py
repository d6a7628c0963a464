"""Gravity compensation from the tick's one Pinocchio pass is contact-consistent and exact."""

import mujoco
import numpy as np
import pinocchio as pin
import pytest
from conftest import random_qpos, standing_data

from camctl.balance.gravity import GravityCompensation, lu_solve
from camctl.sim.sensors import Sensors


def _pass(robot, rng):
    """A random configuration (Pinocchio q) and the sensors' state read at it."""
    m = robot.mj_model
    data = standing_data(robot)
    sensors = Sensors(robot, data)
    data.qpos[:] = random_qpos(robot, rng)
    data.qvel[:] = rng.normal(size=m.nv)
    mujoco.mj_forward(m, data)
    state = sensors.read(data)
    return sensors.converter.q_pin.copy(), state


def test_generalised_gravity_from_the_momentum_matrix_equals_rnea(robot, rng):
    comp = GravityCompensation(robot.pin_model, robot.joints.pin_v)
    for _ in range(10):
        q, state = _pass(robot, rng)
        reference = pin.computeGeneralizedGravity(robot.pin_model, robot.pin_model.createData(), q)
        np.testing.assert_allclose(comp.gravity_mps2 * state.cmm[2], reference, atol=1e-9)


@pytest.mark.parametrize("shares", [(1.0, 0.0), (0.0, 1.0), (0.3, 0.7)])
def test_the_torques_leave_a_residual_the_loaded_feet_can_carry(robot, rng, shares):
    """g - S' tau = sum_i J_i' f_i for some wrenches of the loaded feet, and of no others."""
    model = robot.pin_model
    comp = GravityCompensation(model, robot.joints.pin_v)
    for _ in range(10):
        q, state = _pass(robot, rng)
        out = comp.compute(state, np.array(shares))
        full = np.zeros(model.nv)
        full[robot.joints.pin_v] = out.tau_nm
        g = pin.computeGeneralizedGravity(model, model.createData(), q)
        jacobians = [
            pin.computeFrameJacobian(model, model.createData(), q, f, pin.LOCAL_WORLD_ALIGNED)
            for f, w in zip(robot.sole_frames, shares, strict=True)
            if w > 0
        ]
        Jt = np.hstack([J.T for J in jacobians])
        wrenches, *_ = np.linalg.lstsq(Jt, g - full, rcond=None)
        np.testing.assert_allclose(Jt @ wrenches, g - full, atol=1e-8)
        # The record's foot wrenches are such wrenches, and a free foot's is zero.
        loaded = np.array(shares) > 0
        given = out.foot_wrench_in_world[loaded].ravel()
        np.testing.assert_allclose(Jt @ given, g - full, atol=1e-8)
        assert not out.foot_wrench_in_world[~loaded].any()
        # The loaded feet carry the weight (world z force, N).
        weight_n = robot.mass_kg * comp.gravity_mps2
        assert out.foot_wrench_in_world[:, 2].sum() == pytest.approx(weight_n, rel=1e-9)
        if len(jacobians) == 1:
            assert wrenches[2] == pytest.approx(weight_n, rel=1e-9)


def test_lu_solve_is_numpys_solve_and_refuses_a_singular_matrix(rng):
    for _ in range(20):
        matrix, rhs = rng.normal(size=(6, 6)), rng.normal(size=6)
        np.testing.assert_allclose(lu_solve(matrix, rhs), np.linalg.solve(matrix, rhs), rtol=1e-12)
    with pytest.raises(np.linalg.LinAlgError):
        lu_solve(np.zeros((6, 6)), np.ones(6))
