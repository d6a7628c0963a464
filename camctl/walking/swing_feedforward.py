"""Joint velocity targets for a re-planned swing leg: the rate of its IK targets.

A re-targeted swing moves much faster than a planned one; with a zero velocity target the joint
PD's damping holds it back. Every other tick and leg keeps zero, and so does the first tick of a
re-planned swing: its IK switches from the target pelvis to the measured one
(``LegTargets.update``'s ``measured_leg``), and that difference is no rate.
"""

from __future__ import annotations

import numpy as np


class SwingFeedforward:
    """The legs' velocity targets from the change of their joint targets between ticks.

    Args:
        leg_joints: The 12 leg joints' actuator indices, left leg then right (``LegTargets``).
        dt_s: The tick (s).
    """

    def __init__(self, leg_joints: np.ndarray, dt_s: float) -> None:
        self.leg_joints = leg_joints
        self.dt_s = dt_s
        self._q_prev_rad: np.ndarray | None = None
        self._swing: int | None = None

    def apply(self, swing: int | None, q_legs_rad: np.ndarray, qd_des_rad_s: np.ndarray) -> None:
        """Write this tick's leg velocity targets (rad/s) into ``qd_des_rad_s`` (actuator order).

        Args:
            swing: The re-planned swing leg (0 left, 1 right) this tick, or None.
            q_legs_rad: This tick's 12 leg joint targets (rad).
            qd_des_rad_s: The joint command's velocity targets, rewritten for the legs.
        """
        qd_des_rad_s[self.leg_joints] = 0.0
        if swing is not None and swing == self._swing and self._q_prev_rad is not None:
            leg = slice(6 * swing, 6 * swing + 6)
            rate = (q_legs_rad[leg] - self._q_prev_rad[leg]) / self.dt_s
            qd_des_rad_s[self.leg_joints[leg]] = rate
        self._swing = swing
        self._q_prev_rad = q_legs_rad.copy()
