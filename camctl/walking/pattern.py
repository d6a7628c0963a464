"""The whole walking pattern of a trial, computed once before the first tick.

The authors' pattern is open loop (the preview state is its own previous output), so every
reference is a function of time only: it is computed for all ticks at the start, and the 2 kHz
loop only indexes arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camctl.walking.plan import FootstepPlan, WalkingParams, in_place_plan, zmp_reference
from camctl.walking.preview import PreviewGains, preview_gains, preview_trajectory
from camctl.walking.swing import smoothstep, swing_height

DOUBLE_SUPPORT = -1


@dataclass(frozen=True, slots=True)
class WalkingPattern:
    """Per-tick references of the whole trial (world frame).

    Attributes:
        dt_s: Tick.
        omega_rad_s: LIPM natural frequency used for the CP reference.
        zmp_ref_m: Reference ZMP with the inward offset, (N, 2).
        zmp_ref_plain_m: Reference ZMP without the offset, (N, 2).
        com_ref_m: Preview CoM reference, (N, 2).
        com_vel_ref_m_s: Preview CoM velocity, (N, 2).
        cp_ref_m: CP reference xi = c + c_dot / omega, (N, 2).
        support: Support foot per tick (0 left, 1 right) or DOUBLE_SUPPORT.
        step_support: Support foot of the current step (left while standing).
        alpha: Share of the weight on the left foot from the plain reference ZMP, in [0, 1].
        feet_m: Ankle targets per tick, (N, 2 feet, 3).
        step_index: Step per tick (-1 standing, n_steps after the walk).
        feet_xy_plan: Footstep plan positions, (n_steps + 1, 2, 2).
        footstep_support: Support foot of each step of the plan, (n_steps,).
    """

    dt_s: float
    omega_rad_s: float
    zmp_ref_m: np.ndarray
    zmp_ref_plain_m: np.ndarray
    com_ref_m: np.ndarray
    com_vel_ref_m_s: np.ndarray
    cp_ref_m: np.ndarray
    support: np.ndarray
    step_support: np.ndarray
    alpha: np.ndarray
    feet_m: np.ndarray
    step_index: np.ndarray
    feet_xy_plan: np.ndarray
    footstep_support: np.ndarray

    @property
    def plan(self) -> FootstepPlan:
        """The footstep plan (its arrays are the pattern's)."""
        return FootstepPlan(self.footstep_support, self.feet_xy_plan)


@dataclass(frozen=True, slots=True)
class _GaitPhase:
    """Where in the gait each tick is (arrays of length N, one per tick).

    Attributes:
        step: Step per tick (-1 standing, n_steps after the walk).
        walking: Whether the tick is inside a step.
        tau: Progress through the step's single support (0 at its start, 1 at its end).
        in_ssp: Whether the tick is in single support.
        step_support: Support foot of the current step (left while standing).
        support: Support foot per tick (0 left, 1 right) or DOUBLE_SUPPORT.
    """

    step: np.ndarray
    walking: np.ndarray
    tau: np.ndarray
    in_ssp: np.ndarray
    step_support: np.ndarray
    support: np.ndarray


def walking_preview_gains(params: WalkingParams, dt_s: float, horizon: int) -> PreviewGains:
    """The preview controller's gains for the walk's cart-table (``preview_*``)."""
    return preview_gains(
        dt_s,
        params.preview_com_height_m,
        horizon,
        params.preview_gravity_mps2,
        q_e=params.preview_q_e,
        r=params.preview_r,
    )


def _preview_com(
    gains: PreviewGains, p_ref: np.ndarray, com_xy: np.ndarray, n_ticks: int
) -> tuple[np.ndarray, np.ndarray]:
    """The preview controller's CoM position (m) and velocity (m/s) per tick, each (N, 2).

    Args:
        gains: The preview controller's gains.
        p_ref: Reference ZMP (m) for ticks 0..n_ticks + horizon - 1, (N + horizon, 2).
        com_xy: Initial CoM (x, y) (m), at rest.
        n_ticks: Number of ticks N.
    """
    com = np.zeros((n_ticks, 2))
    com_vel = np.zeros((n_ticks, 2))
    for axis in range(2):
        xs = preview_trajectory(gains, p_ref[:, axis], np.array([com_xy[axis], 0.0, 0.0]))
        com[:, axis] = xs[:, 0]
        com_vel[:, axis] = xs[:, 1]
    return com, com_vel


def _gait_phase(params: WalkingParams, plan: FootstepPlan, t: np.ndarray) -> _GaitPhase:
    """The step, single-support progress and support foot at times t (s)."""
    n_ticks = len(t)
    step = np.floor((t - params.stand_s) / params.step_s).astype(np.intp)
    step[t < params.stand_s] = -1
    step = np.minimum(step, params.n_steps)
    walking = (step >= 0) & (step < params.n_steps)
    t_in_step = t - params.stand_s - step * params.step_s
    tau = (t_in_step - params.dsp_start_s) / params.ssp_s
    in_ssp = walking & (tau >= 0.0) & (tau < 1.0)
    step_support = np.zeros(n_ticks, dtype=np.intp)
    step_support[walking] = plan.support[step[walking]]
    support = np.full(n_ticks, DOUBLE_SUPPORT, dtype=np.intp)
    support[in_ssp] = step_support[in_ssp]
    return _GaitPhase(step, walking, tau, in_ssp, step_support, support)


def _ankle_targets(
    params: WalkingParams, plan: FootstepPlan, phase: _GaitPhase, initial_feet_m: np.ndarray
) -> np.ndarray:
    """Ankle targets per tick (m), (N, 2 feet, 3).

    The support foot stays on its foothold; the swing foot blends (smoothstep) from one
    foothold to the next over its step and lifts by ``swing_height_m`` in single support.
    Heights are the measured initial ankle heights (m) plus the lift.
    """
    step, tau = phase.step, phase.tau
    feet = np.zeros((len(step), 2, 3))
    feet[:, :, 2] = initial_feet_m[:, 2]
    before = np.clip(step, 0, params.n_steps)  # feet positions before the current step
    feet[:, :, :2] = plan.feet_xy[before]
    after_walk = step >= params.n_steps
    feet[after_walk, :, :2] = plan.feet_xy[-1]
    idx = np.nonzero(phase.walking)[0]
    swing = 1 - phase.step_support[idx]
    blend = smoothstep(tau[idx])
    start_xy = plan.feet_xy[step[idx], swing]
    end_xy = plan.feet_xy[step[idx] + 1, swing]
    feet[idx, swing, :2] = start_xy + blend[:, None] * (end_xy - start_xy)
    lift = np.where(
        phase.in_ssp[idx], swing_height(np.clip(tau[idx], 0.0, 1.0), params.swing_height_m), 0.0
    )
    feet[idx, swing, 2] += lift
    return feet


def _left_weight_share(p_plain: np.ndarray, feet: np.ndarray, support: np.ndarray) -> np.ndarray:
    """Share of the weight on the left foot per tick, in [0, 1].

    In double support, where the plain reference ZMP (m) lies laterally between the ankles
    (1 at the left one, 0 at the right one); all of it on the support foot in single support.
    """
    y_l, y_r = feet[:, 0, 1], feet[:, 1, 1]
    alpha = np.clip((p_plain[:, 1] - y_r) / (y_l - y_r), 0.0, 1.0)
    alpha[support == 0] = 1.0
    alpha[support == 1] = 0.0
    return alpha


@dataclass(frozen=True, slots=True)
class GaitReferences:
    """The references a footstep plan gives at a run of times (world frame, m).

    Attributes:
        zmp_ref_m: Reference ZMP with the inward offset at every time, (M, 2).
        zmp_ref_plain_m: Without the offset, at the first N times, (N, 2).
        phase: The gait phase at the first N times.
        feet_m: Ankle targets at the first N times, (N, 2 feet, 3).
        alpha: The left foot's weight share at the first N times.
    """

    zmp_ref_m: np.ndarray
    zmp_ref_plain_m: np.ndarray
    phase: _GaitPhase
    feet_m: np.ndarray
    alpha: np.ndarray


def gait_references(
    params: WalkingParams,
    plan: FootstepPlan,
    t_s: np.ndarray,
    n_ticks: int,
    initial_feet_m: np.ndarray,
    initial_com_xy_m: np.ndarray,
) -> GaitReferences:
    """Every reference but the preview's CoM, at times ``t_s`` (s; the walk's own clock).

    Args:
        params: Walking parameters.
        plan: Footstep plan.
        t_s: Times (s); the ZMP reference covers all of them (the preview's horizon included),
            the rest the first ``n_ticks``.
        n_ticks: How many of ``t_s`` are ticks of the trial.
        initial_feet_m: Measured initial ankle positions, (2, 3), left then right.
        initial_com_xy_m: Measured initial CoM (x, y).
    """
    p_ref = zmp_reference(t_s, params, plan, initial_com_xy_m, params.zmp_inward_offset_m)
    p_plain = zmp_reference(t_s[:n_ticks], params, plan, initial_com_xy_m, 0.0)
    phase = _gait_phase(params, plan, t_s[:n_ticks])
    feet = _ankle_targets(params, plan, phase, initial_feet_m)
    alpha = _left_weight_share(p_plain, feet, phase.support)
    return GaitReferences(p_ref, p_plain, phase, feet, alpha)


def build_pattern(
    params: WalkingParams,
    n_ticks: int,
    dt_s: float,
    initial_feet_m: np.ndarray,
    initial_com_m: np.ndarray,
    omega_rad_s: float,
) -> WalkingPattern:
    """Compute every reference of the walk for ticks 0..n_ticks-1.

    Args:
        params: Walking parameters.
        n_ticks: Number of ticks of the trial.
        dt_s: Tick.
        initial_feet_m: Measured initial ankle positions, (2, 3), left then right.
        initial_com_m: Measured initial CoM.
        omega_rad_s: LIPM natural frequency for the CP reference.
    """
    plan = in_place_plan(initial_feet_m[:, :2], params.n_steps)
    horizon = round(params.preview_horizon_s / dt_s)
    t_all = np.arange(n_ticks + horizon) * dt_s
    com_xy = initial_com_m[:2]
    refs = gait_references(params, plan, t_all, n_ticks, initial_feet_m, com_xy)
    gains = walking_preview_gains(params, dt_s, horizon)
    com, com_vel = _preview_com(gains, refs.zmp_ref_m, com_xy, n_ticks)
    return WalkingPattern(
        dt_s=dt_s,
        omega_rad_s=omega_rad_s,
        zmp_ref_m=refs.zmp_ref_m[:n_ticks],
        zmp_ref_plain_m=refs.zmp_ref_plain_m,
        com_ref_m=com,
        com_vel_ref_m_s=com_vel,
        cp_ref_m=com + com_vel / omega_rad_s,
        support=refs.phase.support,
        step_support=refs.phase.step_support,
        alpha=refs.alpha,
        feet_m=refs.feet_m,
        step_index=refs.phase.step,
        feet_xy_plan=plan.feet_xy,
        footstep_support=plan.support,
    )
