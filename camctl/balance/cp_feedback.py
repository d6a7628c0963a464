"""Capture-point feedback (paper eqs. 6-9): dp_c = (1 - k_p / omega) (xi - xi_ref) per axis."""

from __future__ import annotations

import numpy as np

from camctl.balance.filters import LowPass


class CpFeedback:
    """The measured CP from the CoM and a low-passed CoM velocity, and the CMP correction.

    Args:
        gain: (1 - k_p / omega) per axis (x, y); the authors' 1.4 and 1.3.
        omega_rad_s: LIPM natural frequency.
        velocity_cutoff_hz: Cutoff of the CoM-velocity low-pass (6 Hz).
        dt_s: Tick.
    """

    def __init__(
        self, gain: np.ndarray, omega_rad_s: float, velocity_cutoff_hz: float, dt_s: float
    ) -> None:
        self.gain = np.asarray(gain, dtype=float)
        self.omega_rad_s = omega_rad_s
        self._velocity = LowPass(velocity_cutoff_hz, dt_s, np.zeros(2))
        self.cp_m = np.zeros(2)
        self.cp_error_m = np.zeros(2)
        self.dp_c_m = np.zeros(2)

    def reset(self, com_vel_m_s: np.ndarray) -> None:
        """Start the velocity filter at the measured CoM velocity (x, y)."""
        self._velocity.reset(com_vel_m_s)

    def update(
        self, com_m: np.ndarray, com_vel_m_s: np.ndarray, cp_ref_m: np.ndarray
    ) -> np.ndarray:
        """The CMP correction dp_c (m, x and y) for this tick."""
        vel = self._velocity.update(com_vel_m_s)
        np.add(com_m, vel / self.omega_rad_s, out=self.cp_m)
        np.subtract(self.cp_m, cp_ref_m, out=self.cp_error_m)
        np.multiply(self.gain, self.cp_error_m, out=self.dp_c_m)
        return self.dp_c_m
