"""Contact-consistent gravity compensation for a humanoid on one or two feet.

The joint torques that hold the robot still against gravity, with the weight carried by the
feet in given shares: the floating-base rows of g(q) = sum_i J_i' f_i fix the foot wrenches
(least weighted norm when both feet carry weight), and the joint rows give the torques.

Everything comes from the tick's ``ModelState`` (the sensors' one Pinocchio pass): the
generalised gravity is g(q) = g0 * m * J_com,z' = g0 * Ag[2]' (the gradient of m g0 z_com), and
the sole Jacobians are the state's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from scipy.linalg import lapack

from camctl.sim.sensors import ModelState


def lu_solve(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """The solution x of matrix x = rhs by LAPACK's LU (dgesv), as ``numpy.linalg.solve`` does.

    Without NumPy's per-call checks and wrapping: about 5x faster on the 6x6 systems here.

    Raises:
        numpy.linalg.LinAlgError: The matrix is singular.
    """
    _, _, x, info = lapack.dgesv(matrix, rhs)
    if info != 0:
        raise np.linalg.LinAlgError("singular matrix")
    return x


@dataclass(frozen=True, slots=True)
class GravityTorques:
    """What gravity compensation gives each tick; its arrays are rewritten in place.

    Attributes:
        tau_nm: The joint torques that hold the robot against gravity (actuator order, N m).
        foot_wrench_in_world: The contact wrench each foot carries in that balance (left, right;
            force in N then moment in N m about the sole point, world axes; 2x6); zero for a
            free foot.
    """

    tau_nm: np.ndarray
    foot_wrench_in_world: np.ndarray


class GravityCompensation:
    """tau = g_joints - sum_i J_joints,i' f_i with sum_i J_base,i' f_i = g_base.

    Args:
        model: Pinocchio model (free-flyer root).
        joint_v: Index of each actuated joint in Pinocchio's v (actuator order).
        min_share: Smallest contact share that still counts as a contact.
    """

    def __init__(
        self,
        model: pin.Model,
        joint_v: np.ndarray,
        min_share: float = 1e-3,
    ) -> None:
        self.gravity_mps2 = float(-model.gravity.linear[2])
        self.joint_v = joint_v
        self.min_share = min_share
        self.out = GravityTorques(np.zeros(len(joint_v)), np.zeros((2, 6)))
        """This tick's output (the same object every tick)."""

    def compute(self, state: ModelState, shares: np.ndarray) -> GravityTorques:
        """Gravity torques and foot wrenches for shares (left, right) of the weight.

        Args:
            state: This tick's state (its CMM and sole Jacobians).
            shares: Fraction of the weight on each foot; below ``min_share`` a foot is free.
        """
        g, out = self.gravity_mps2 * state.cmm[2], self.out
        feet = [
            (w, J, wrench)
            for w, J, wrench in zip(
                shares, state.sole_jacobian_in_world, out.foot_wrench_in_world, strict=True
            )
            if w > self.min_share
        ]
        normal = feet[0][0] * feet[0][1][:, :6].T @ feet[0][1][:, :6]
        for w, J, _ in feet[1:]:
            normal += w * J[:, :6].T @ J[:, :6]
        try:
            lam = lu_solve(normal, g[:6])
        except np.linalg.LinAlgError as exc:
            raise np.linalg.LinAlgError("the feet's base Jacobians are singular") from exc
        out.foot_wrench_in_world[:] = 0.0
        for w, J, wrench in feet:
            np.multiply(w, J[:, :6] @ lam, out=wrench)
            g -= J.T @ wrench
        out.tau_nm[:] = g[self.joint_v]
        return out
