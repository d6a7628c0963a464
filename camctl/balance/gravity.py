"""Contact-consistent gravity compensation for a humanoid on one or two feet.

The joint torques that hold the robot still against gravity, with the weight carried by the
feet in given shares: the floating-base rows of g(q) = sum_i J_i' f_i fix the foot wrenches
(least weighted norm when both feet carry weight), and the joint rows give the torques.

Everything comes from the tick's one Pinocchio pass (``ccrba`` with its forward kinematics):
the generalised gravity is g(q) = g0 * m * J_com,z' = g0 * Ag[2]' (the gradient of m g0 z_com),
and the sole Jacobians are assembled from the joint placements that pass left in ``data``.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from scipy.linalg import lapack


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
        self.gravity_mps2 = float(-model.gravity.linear[2])
        self.frames = sole_frames
        self.joint_v = joint_v
        self.min_share = min_share
        self.tau_nm = np.zeros(len(joint_v))

    def compute(self, data: pin.Data, shares: np.ndarray) -> np.ndarray:
        """Gravity torques in actuator order (N m) for shares (left, right) of the weight.

        Args:
            data: Pinocchio data on which ``ccrba`` has run at the current configuration.
            shares: Fraction of the weight on each foot; below ``min_share`` a foot is free.
        """
        model = self.model
        g = self.gravity_mps2 * data.Ag[2]
        pin.computeJointJacobians(model, data)  # from the placements ccrba computed
        feet = [
            (w, pin.getFrameJacobian(model, data, f, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED))
            for w, f in zip(shares, self.frames, strict=True)
            if w > self.min_share
        ]
        normal = feet[0][0] * feet[0][1][:, :6].T @ feet[0][1][:, :6]
        for w, J in feet[1:]:
            normal += w * J[:, :6].T @ J[:, :6]
        # LAPACK's LU solve as numpy.linalg.solve does, without its per-call checks (5x faster).
        _, _, lam, info = lapack.dgesv(normal, g[:6])
        if info != 0:
            raise np.linalg.LinAlgError("the feet's base Jacobians are singular")
        for w, J in feet:
            g -= J.T @ (w * (J[:, :6] @ lam))
        self.tau_nm[:] = g[self.joint_v]
        return self.tau_nm
