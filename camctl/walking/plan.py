"""In-place walking: gait timing, footstep plan and the piecewise-linear ZMP reference.

All positions are in the world frame; for in-place walking with zero yaw the authors'
support-foot frame is the world frame translated, so nothing linear changes.

Within each step of ``step_s`` (1.1 s): a double-support part of ``dsp_start_s`` (0.23 s), the
single-support phase (0.64 s), a double-support part of ``dsp_end_s`` (0.23 s).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from camctl.validation import allowed
from camctl.walking.step_params import StepAdjustmentParams

LEFT, RIGHT = 0, 1


@dataclass(frozen=True, slots=True)
class WalkingParams:
    """Parameters of the in-place walk: timing (s), swing, ZMP offset, preview control.

    Attributes:
        stand_s: Initial standing time before the first step.
        step_s: Duration of one step.
        dsp_start_s: Double support at the start of each step.
        dsp_end_s: Double support at the end of each step.
        n_steps: Number of steps.
        swing_height_m: Swing-foot lift.
        zmp_inward_offset_m: Lateral offset of the support ZMP towards the other foot.
        preview_com_height_m: Cart-table height of the preview controller.
        preview_horizon_s: Preview horizon.
        preview_gravity_mps2: Gravity in the preview model.
        preview_q_e: ZMP-error weight.
        preview_r: Jerk-increment weight.
        step_adjustment: Step position and timing adapted from the measured CP (not in the
            paper; off unless a ``*_step`` controller turns it on).
    """

    stand_s: float = field(default=4.0, metadata=allowed(gt=0.0, le=60.0))
    step_s: float = field(default=1.1, metadata=allowed(gt=0.0, le=10.0))
    dsp_start_s: float = field(default=0.23, metadata=allowed(ge=0.0))
    dsp_end_s: float = field(default=0.23, metadata=allowed(ge=0.0))
    n_steps: int = field(default=16, metadata=allowed(ge=0, le=200))
    swing_height_m: float = field(default=0.055, metadata=allowed(ge=0.0, le=0.3))
    zmp_inward_offset_m: float = field(default=0.01, metadata=allowed(ge=-0.1, le=0.1))
    preview_com_height_m: float = field(default=0.71, metadata=allowed(gt=0.1, lt=2.0))
    preview_horizon_s: float = field(default=1.6, metadata=allowed(gt=0.0, le=5.0))
    preview_gravity_mps2: float = field(default=9.81, metadata=allowed(gt=0.0))
    preview_q_e: float = field(default=1.0, metadata=allowed(gt=0.0))
    preview_r: float = field(default=1e-6, metadata=allowed(gt=0.0))
    step_adjustment: StepAdjustmentParams = field(default_factory=StepAdjustmentParams)

    @property
    def ssp_s(self) -> float:
        """Single-support duration of each step."""
        return self.step_s - self.dsp_start_s - self.dsp_end_s

    @property
    def walk_end_s(self) -> float:
        """End of the last step."""
        return self.stand_s + self.n_steps * self.step_s

    def step_start_s(self, k: int) -> float:
        """Start time of step k (0-based)."""
        return self.stand_s + k * self.step_s

    def touchdown_s(self, k: int) -> float:
        """End of step k's single support, the swing foot's planned touchdown (s)."""
        return self.step_start_s(k) + self.dsp_start_s + self.ssp_s


@dataclass(frozen=True, slots=True)
class FootstepPlan:
    """Where each foot is, before and after every step.

    Attributes:
        support: Support foot of each step (LEFT or RIGHT); the other foot swings.
        feet_xy: Foot (ankle) positions after each step, shape (n_steps + 1, 2 feet, 2); row 0 is
            the initial stance.
    """

    support: np.ndarray
    feet_xy: np.ndarray


def in_place_plan(
    initial_feet_xy: np.ndarray,
    n_steps: int,
    first_swing: int = RIGHT,
    initial_half_width_m: float = 0.1025,
    first_step_half_width_m: float = 0.1125,
    half_width_m: float = 0.1225,
) -> FootstepPlan:
    """The authors' in-place plan: the stance widens over the first two steps, then holds.

    Args:
        initial_feet_xy: Measured initial ankle positions, shape (2, 2), left then right.
        n_steps: Number of steps.
        first_swing: Which foot swings first.
        initial_half_width_m: Half stance width the plan assumes at the start.
        first_step_half_width_m: Half width the first swing foot lands at.
        half_width_m: Half width of every later step.
    """
    mid = initial_feet_xy.mean(axis=0)
    sign = np.array([1.0, -1.0])  # left foot at +y, right at -y
    feet = np.zeros((n_steps + 1, 2, 2))
    feet[0, :, 0] = initial_feet_xy[:, 0]
    feet[0, :, 1] = mid[1] + sign * initial_half_width_m
    support = np.zeros(n_steps, dtype=np.intp)
    for k in range(n_steps):
        swing = first_swing if k % 2 == 0 else 1 - first_swing
        support[k] = 1 - swing
        feet[k + 1] = feet[k]
        width = first_step_half_width_m if k == 0 else half_width_m
        feet[k + 1, swing, 1] = mid[1] + sign[swing] * width
    return FootstepPlan(support=support, feet_xy=feet)


def zmp_reference(
    t_s: np.ndarray,
    params: WalkingParams,
    plan: FootstepPlan,
    initial_com_xy: np.ndarray,
    inward_offset_m: float,
) -> np.ndarray:
    """The reference ZMP at times t_s, shape (len(t_s), 2).

    Standing: at the initial CoM for 1 s, x ramps to the ankles over 1-2 s and holds until the
    walk. Each step: linear from the midpoint of the feet to the support foot over the first
    double support, constant in single support, linear to the midpoint of the support foot and
    the next foothold over the last double support. After the walk: the midpoint of the feet.

    Args:
        t_s: Times (s).
        params: Walking parameters (timing).
        plan: Footstep plan.
        initial_com_xy: Initial CoM (x, y).
        inward_offset_m: Lateral offset of each support ZMP towards the other foot.
    """
    offset = np.array([[0.0, -inward_offset_m], [0.0, inward_offset_m]])  # left, right
    ankle_x = plan.feet_xy[0, :, 0].mean()
    p = np.zeros((len(t_s), 2))
    stand_x = np.interp(t_s, [0.0, 1.0, 2.0], [initial_com_xy[0], initial_com_xy[0], ankle_x])
    p[:, 0] = stand_x
    p[:, 1] = initial_com_xy[1]
    start_point = np.array([ankle_x, initial_com_xy[1]])
    for k, s in enumerate(plan.support):
        t0 = params.step_start_s(k)
        feet = plan.feet_xy[k + 1]
        z_support = feet[s] + offset[s]
        if k + 1 < len(plan.support):
            s_next = plan.support[k + 1]
            z_next = plan.feet_xy[k + 2, s_next] + offset[s_next]
            z_end = 0.5 * (z_support + z_next)
        else:
            z_end = feet.mean(axis=0)
        knots = [
            t0,
            t0 + params.dsp_start_s,
            t0 + params.step_s - params.dsp_end_s,
            t0 + params.step_s,
        ]
        in_step = (t_s >= t0) & (t_s < t0 + params.step_s)
        for axis in range(2):
            values = [start_point[axis], z_support[axis], z_support[axis], z_end[axis]]
            p[in_step, axis] = np.interp(t_s[in_step], knots, values)
        start_point = z_end
    after = t_s >= params.walk_end_s
    p[after] = start_point
    return p
