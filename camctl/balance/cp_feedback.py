"""Capture-point feedback (paper eqs. 6-9): dp_c = (1 - k_p / omega) (xi - xi_ref) per axis."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camctl.balance.filters import LowPass


@dataclass(frozen=True, slots=True)
class CpFeedbackOutput:
    """What the CP feedback gives each tick; its arrays are rewritten in place (x, y, m).

    Attributes:
        cp_in_plan_m: The measured CP xi = c + c_dot / omega, c_dot low-passed, in the
            coordinates of the CoM it was given (plan coordinates in the walker).
        cp_error_m: xi - xi_ref.
        dp_c_m: The CMP correction dp_c = (1 - k_p / omega) (xi - xi_ref).
    """

    cp_in_plan_m: np.ndarray
    cp_error_m: np.ndarray
    dp_c_m: np.ndarray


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
        self.out = CpFeedbackOutput(np.zeros(2), np.zeros(2), np.zeros(2))
        """This tick's output (the same object every tick)."""

    def reset(self, com_vel_m_s: np.ndarray) -> None:
        """Start the velocity filter at the measured CoM velocity (x, y)."""
        self._velocity.reset(com_vel_m_s)

    def update(
        self, com_m: np.ndarray, com_vel_m_s: np.ndarray, cp_ref_m: np.ndarray
    ) -> CpFeedbackOutput:
        """The measured CP and the CMP correction dp_c (m, x and y) for this tick."""
        vel, out = self._velocity.update(com_vel_m_s), self.out
        np.add(com_m, vel / self.omega_rad_s, out=out.cp_in_plan_m)
        np.subtract(out.cp_in_plan_m, cp_ref_m, out=out.cp_error_m)
        np.multiply(self.gain, out.cp_error_m, out=out.dp_c_m)
        return out
