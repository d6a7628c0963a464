"""The step adjuster: where the next foot lands and when, from the measured capture point.

The DCM-offset formulation of Khadiv, Herzog, Moosavian and Righetti, "Walking Control Based on
Step Timing Adaptation" (IEEE T-RO 2020, arXiv 1704.01271); iCub's step adaptation controller
(robotology/walking-controllers, StepAdaptationController) is the same idea with the ZMP in the
next foot. In single support with the ZMP at the stance point u0, the LIPM's capture point
xi obeys xi(T) = (xi(t) - u0) exp(omega (T - t)) + u0. Its variables are the next step u (the
swing ankle's landing, plan frame), tau = exp(omega T) with T the single support's duration,
and the DCM offset b = xi(T) - u:

    u + b - (xi - u0) exp(-omega t) tau = u0,

    min  w_step |u - u_nom|^2 + w_timing (tau - tau_nom)^2 + w_offset |b - b_nom|^2
    s.t. u_lo <= u <= u_hi,  tau_lo <= tau <= tau_hi.

Khadiv et al. bound b too and add slacks to keep the problem feasible; camctl leaves b free and
substitutes the equality, b = c tau + u0 - u with c = (xi - u0) exp(-omega t). That leaves three
variables (u, tau) with box bounds, always feasible, solved by DAQP's own API
(``camctl.hqp.daqp_level``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from camctl.hqp.daqp_level import DaqpLevel
from camctl.walking.step_params import StepAdjustmentParams


@dataclass(frozen=True, slots=True)
class StepProblem:
    """One tick's step-adjustment problem (plan frame; m, s).

    Attributes:
        cp_m: The measured capture point xi (x, y).
        stance_zmp_m: The stance ZMP u0 (x, y).
        nominal_step_m: The nominal landing of the swing ankle u_nom (x, y).
        nominal_offset_m: The nominal DCM offset at touchdown b_nom (x, y).
        elapsed_s: Time since the single support began, t.
        nominal_ssp_s: The nominal single support's duration T_nom.
        step_lo_m: Least landing (x, y).
        step_hi_m: Largest landing (x, y).
        ssp_lo_s: Shortest single support T.
        ssp_hi_s: Longest single support T.
        omega_rad_s: The LIPM's natural frequency.
    """

    cp_m: np.ndarray
    stance_zmp_m: np.ndarray
    nominal_step_m: np.ndarray
    nominal_offset_m: np.ndarray
    elapsed_s: float
    nominal_ssp_s: float
    step_lo_m: np.ndarray
    step_hi_m: np.ndarray
    ssp_lo_s: float
    ssp_hi_s: float
    omega_rad_s: float

    @property
    def growth(self) -> np.ndarray:
        """The CP's divergence per unit tau, c = (xi - u0) exp(-omega t) (m)."""
        return (self.cp_m - self.stance_zmp_m) * math.exp(-self.omega_rad_s * self.elapsed_s)


@dataclass(frozen=True, slots=True)
class StepSolution:
    """Where and when the swing foot lands.

    Attributes:
        step_m: The landing of the swing ankle u (x, y; plan frame, m).
        ssp_s: The single support's duration T (s), from its start.
        offset_m: The DCM offset b at touchdown (x, y; m).
        found: DAQP solved the problem; if not, the rest is NaN and the plan stays as it is.
    """

    step_m: np.ndarray
    ssp_s: float
    offset_m: np.ndarray
    found: bool


def step_qp(problem: StepProblem, params: StepAdjustmentParams) -> tuple[np.ndarray, np.ndarray]:
    """The QP's Hessian (3 x 3) and gradient (3,) in z = (u_x, u_y, tau): min 1/2 z'Hz + f'z."""
    c = problem.growth
    r = problem.stance_zmp_m - problem.nominal_offset_m  # b - b_nom = c tau + r - u
    tau_nom = math.exp(problem.omega_rad_s * problem.nominal_ssp_s)
    w_u, w_t, w_b = params.w_step, params.w_timing, params.w_offset
    H = np.empty((3, 3))
    H[:2, :2] = np.eye(2) * (w_u + w_b)
    H[:2, 2] = H[2, :2] = -w_b * c
    H[2, 2] = w_t + w_b * float(c @ c)
    f = np.empty(3)
    f[:2] = -w_u * problem.nominal_step_m - w_b * r
    f[2] = -w_t * tau_nom + w_b * float(c @ r)
    return 2.0 * H, 2.0 * f


class StepAdjuster:
    """Solves ``StepProblem`` each tick, warm-started from its last solution.

    Args:
        params: The weights (``walking.step_adjustment``).
    """

    def __init__(self, params: StepAdjustmentParams) -> None:
        self.params = params
        self._level = DaqpLevel()
        self._last: np.ndarray | None = None

    def solve(self, problem: StepProblem) -> StepSolution:
        """The step and the timing of the least cost within the bounds."""
        H, f = step_qp(problem, self.params)
        w = problem.omega_rad_s
        lb = np.array([*problem.step_lo_m, math.exp(w * problem.ssp_lo_s)])
        ub = np.array([*problem.step_hi_m, math.exp(w * problem.ssp_hi_s)])
        z, found = self._level.solve(H, f, None, None, lb, ub, self._last)
        if not found:
            return StepSolution(np.full(2, np.nan), math.nan, np.full(2, np.nan), False)
        self._last = z
        u, tau = z[:2].copy(), float(z[2])
        offset = problem.growth * tau + problem.stance_zmp_m - u
        return StepSolution(u, math.log(tau) / w, offset, found)
