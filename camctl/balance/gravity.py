"""Contact-consistent gravity compensation for a humanoid on one or two feet.

The joint torques that hold the robot still against gravity, with the weight carried by the
feet in given shares: the floating-base rows of g(q) = sum_i J_i' f_i fix the foot wrenches
(least weighted norm when both feet carry weight), and the joint rows give the torques.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin


class GravityCompensation:
    """tau = g_joints - sum_i J_joints,i' f_i with sum_i J_base,i' f_i = g_base.

    Args:
        model: Pinocchio model (free-flyer root).
        sole_frames: Pinocchio frame ids of the left and right soles.
        joint_v: Index of each actuated joint in Pinocchio's v (actuator order).
        min_share: Smallest contact share that still counts as a contact.
    """

    def __init__(
        self,
        model: pin.Model,
        sole_frames: tuple[int, int],
        joint_v: np.ndarray,
        min_share: float = 1e-3,
    ) -> None:
        self.model = model
        self.data = model.createData()
        self.frames = sole_frames
        self.joint_v = joint_v
        self.min_share = min_share
        self.tau_nm = np.zeros(len(joint_v))

    def compute(self, q: np.ndarray, shares: np.ndarray) -> np.ndarray:
        """Gravity torques in actuator order (N m) for Pinocchio q and shares (left, right)."""
        model, data = self.model, self.data
        g = pin.computeGeneralizedGravity(model, data, q)
        pin.computeJointJacobians(model, data, q)
        jacobians = [
            pin.getFrameJacobian(model, data, f, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
            for f in self.frames
        ]
        weights = np.where(shares > self.min_share, shares, 0.0)
        normal = sum(
            w * J[:, :6].T @ J[:, :6] for w, J in zip(weights, jacobians, strict=True) if w > 0
        )
        lam = np.linalg.solve(normal, g[:6])
        tau = g.copy()
        for w, J in zip(weights, jacobians, strict=True):
            if w > 0:
                tau -= J.T @ (w * (J[:, :6] @ lam))
        self.tau_nm[:] = tau[self.joint_v]
        return self.tau_nm
