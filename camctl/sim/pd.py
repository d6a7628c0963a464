"""Joint-space PD with per-joint gains, torques clipped to the actuator range."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from camctl.sim.sensors import ModelState


@dataclass(slots=True)
class JointCommand:
    """Joint-level targets for the PD, in actuator order, overwritten in place every tick.

    Attributes:
        q_des_rad: Desired joint positions.
        qd_des_rad_s: Desired joint velocities.
        tau_ff_nm: Feed-forward torques added to the PD output.
    """

    q_des_rad: np.ndarray
    qd_des_rad_s: np.ndarray
    tau_ff_nm: np.ndarray

    @classmethod
    def zeros(cls, n: int) -> JointCommand:
        """A command for n joints, all zero."""
        return cls(np.zeros(n), np.zeros(n), np.zeros(n))


class JointPD:
    """tau = kp (q_des - q) + kd (qd_des - qd) + tau_ff, clipped to +-torque_limit.

    All vectors are in actuator order.

    Args:
        kp_nm_per_rad: Proportional gain per joint.
        kd_nms_per_rad: Derivative gain per joint.
        torque_limit_nm: Symmetric torque limit per joint.
    """

    def __init__(
        self, kp_nm_per_rad: np.ndarray, kd_nms_per_rad: np.ndarray, torque_limit_nm: np.ndarray
    ) -> None:
        self.kp = np.asarray(kp_nm_per_rad, dtype=float).copy()
        self.kd = np.asarray(kd_nms_per_rad, dtype=float).copy()
        self.limit = np.asarray(torque_limit_nm, dtype=float).copy()
        self._neg_limit = -self.limit
        self.tau_nm = np.zeros_like(self.kp)
        self._damping = np.zeros_like(self.kp)

    def torques(self, command: JointCommand, state: ModelState) -> np.ndarray:
        """``compute`` of a command against the measured joint state (N m)."""
        return self.compute(
            command.q_des_rad, command.qd_des_rad_s, state.q_rad, state.qd_rad_s, command.tau_ff_nm
        )

    def compute(
        self,
        q_des: np.ndarray,
        qd_des: np.ndarray,
        q: np.ndarray,
        qd: np.ndarray,
        tau_ff_nm: np.ndarray,
    ) -> np.ndarray:
        """Clipped joint torques (N m); the returned array is reused per call."""
        tau, damping = self.tau_nm, self._damping
        np.subtract(q_des, q, out=tau)
        tau *= self.kp
        np.subtract(qd_des, qd, out=damping)
        damping *= self.kd
        tau += damping
        tau += tau_ff_nm
        # minimum/maximum: np.clip's result at a fraction of its cost
        np.minimum(np.maximum(tau, self._neg_limit, out=tau), self.limit, out=tau)
        return tau
