"""State conversion between MuJoCo and Pinocchio conventions.

MuJoCo ``qpos`` = [base position in world (3), base quaternion w x y z (4), joints]; ``qvel`` =
[base linear velocity in world (3), base angular velocity in base frame (3), joint velocities].
Pinocchio ``q`` = [base position in world (3), quaternion x y z w (4), joints]; ``v`` = [base
linear velocity in base frame (3), base angular velocity in base frame (3), joint velocities].
Joints are mapped by name (``JointMap``), never by position.
"""

from __future__ import annotations

import mujoco
import numpy as np

from camctl.robot.joints import JointMap, as_index


class StateConverter:
    """Convert full states between MuJoCo and Pinocchio, writing into preallocated arrays.

    Args:
        joints: Joint index maps of the robot.
        nq_mj: Size of the robot's MuJoCo ``qpos`` (its Pinocchio ``q``'s too); a scene's
            additions (a push rig) come after it.
        nv_mj: Size of the robot's MuJoCo ``qvel`` (its Pinocchio ``v``'s too).
    """

    def __init__(self, joints: JointMap, nq_mj: int, nv_mj: int) -> None:
        self._joints = joints
        self._nq_mj = nq_mj
        self._nv_mj = nv_mj
        self.q_pin = np.zeros(nq_mj)
        self.v_pin = np.zeros(nv_mj)
        self.base_rot_in_world = np.zeros((3, 3))
        """Base orientation of the last ``to_pinocchio`` call (3x3)."""
        self.mj_qpos = as_index(joints.mj_qpos)
        """Index of the actuated joints in MuJoCo's qpos (actuator order; a slice if a range)."""
        self.mj_dof = as_index(joints.mj_dof)
        """Index of the actuated joints in MuJoCo's qvel (actuator order; a slice if a range)."""
        self._pin_q, self._pin_v = as_index(joints.pin_q), as_index(joints.pin_v)

    def to_pinocchio(self, qpos: np.ndarray, qvel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pinocchio (q, v) of a MuJoCo (qpos, qvel); the returned arrays are reused per call."""
        q, v = self.q_pin, self.v_pin
        q[0:3] = qpos[0:3]
        q[3:6] = qpos[4:7]
        q[6] = qpos[3]
        q[self._pin_q] = qpos[self.mj_qpos]
        # A view made per call: a view kept as an attribute would not survive copy.deepcopy.
        mujoco.mju_quat2Mat(self.base_rot_in_world.reshape(9), qpos[3:7])
        v[0:3] = self.base_rot_in_world.T @ qvel[0:3]
        v[3:6] = qvel[3:6]
        v[self._pin_v] = qvel[self.mj_dof]
        return q, v

    def to_mujoco(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """MuJoCo (qpos, qvel) of a Pinocchio (q, v), as new arrays."""
        jm = self._joints
        qpos = np.zeros(self._nq_mj)
        qvel = np.zeros(self._nv_mj)
        qpos[0:3] = q[0:3]
        qpos[3] = q[6]
        qpos[4:7] = q[3:6]
        qpos[jm.mj_qpos] = q[jm.pin_q]
        rotation = np.zeros(9)
        mujoco.mju_quat2Mat(rotation, qpos[3:7])
        rotation_base_in_world = rotation.reshape(3, 3)
        qvel[0:3] = rotation_base_in_world @ v[0:3]
        qvel[3:6] = v[3:6]
        qvel[jm.mj_dof] = v[jm.pin_v]
        return qpos, qvel
