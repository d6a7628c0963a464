"""The walker's joint command is its blocks' output records merged in one place."""

import numpy as np

from camctl.balance.gravity import GravityTorques
from camctl.balance.leg_targets import LegCommand
from camctl.balance.zmp_control import ZmpOutput
from camctl.walker import JointCommandMerge, UpperBodyCommand

N_JOINTS = 33
LEGS, ANKLES, UPPER = np.arange(12), np.array([4, 5, 10, 11]), np.arange(14, 22)


def _records(rng, with_gravity):
    zeros = np.zeros(2)
    ankles = ((0.0, 0.1, 0.1), (0.0, -0.1, 0.1))
    legs = LegCommand((0.0, 0.0, 0.8), 0.01, ankles, rng.normal(size=len(LEGS)))
    zmp = ZmpOutput(zeros, zeros, zeros, zeros, rng.normal(size=(2, 2)))
    upper = UpperBodyCommand(UPPER, rng.normal(size=len(UPPER)), rng.normal(size=len(UPPER)))
    gravity = GravityTorques(rng.normal(size=N_JOINTS), np.zeros((2, 6))) if with_gravity else None
    return legs, zmp, upper, gravity


def test_the_joint_command_takes_each_joint_from_the_block_that_owns_it(rng):
    """Leg joints from the leg IK, the upper body's from its command, the rest at the initial
    pose; feed-forward torques are the ankle torques plus gravity, nothing left from a tick
    before."""
    q_init = rng.normal(size=N_JOINTS)
    merge = JointCommandMerge(q_init, LEGS, ANKLES)
    for with_gravity in (True, False):  # the second tick overwrites everything of the first
        legs, zmp, upper, gravity = _records(rng, with_gravity)
        command = merge.merge(legs, zmp, upper, gravity)
        q, qd = q_init.copy(), np.zeros(N_JOINTS)
        q[LEGS], q[UPPER], qd[UPPER] = legs.q_legs_rad, upper.q_des_rad, upper.qd_des_rad_s
        tau = gravity.tau_nm.copy() if gravity is not None else np.zeros(N_JOINTS)
        tau[ANKLES] += zmp.ankle_torque_nm.ravel()
        assert command is merge.command
        np.testing.assert_array_equal(command.q_des_rad, q)
        np.testing.assert_array_equal(command.qd_des_rad_s, qd)
        np.testing.assert_array_equal(command.tau_ff_nm, tau)
