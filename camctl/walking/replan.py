"""Re-planning the walk mid-step: a new landing point and time for the swing foot.

The pattern is computed once, before the first tick (``walking/pattern.py``). A new step moves
the current step's touchdown and the footholds after it. camctl keeps every reference a function
of the walk's own clock: each tick has a *plan time*, the nominal pattern's time it stands for.
Before a re-plan, plan time is time. A re-plan at tick k stretches or shrinks the rest of the
current single support, so that its end (the nominal touchdown) falls on the new touchdown
tick, and shifts every later tick by the same whole number of ticks. The footholds after the
step keep the nominal plan's placement relative to each stance foot, so the walk goes on in
place around the new stance. Then every reference after k is recomputed from the new plan at
the ticks' plan times (``gait_references``): the ZMP reference, the support phase, the ankle
targets and the weight share. The swing foot's path is re-targeted from its position and
velocity at k (``SwingPath.retarget``), and the preview's CoM follows the new ZMP reference
tick by tick (``LivePreview``).
"""

from __future__ import annotations

import numpy as np

from camctl.walking.live_preview import LivePreview
from camctl.walking.pattern import WalkingPattern, gait_references, walking_preview_gains
from camctl.walking.plan import FootstepPlan, WalkingParams
from camctl.walking.swing import SwingPath

MIN_LIFT_PIECE_S = 0.05
"""A re-targeted swing still climbs to its height only if its new mid-swing is this far off."""

CHUNK_STEPS = 2
"""The references are recomputed this many steps (plus the preview's horizon) ahead at a time."""


class Replanner:
    """Moves the current step's landing and touchdown in a walking pattern, in place.

    Args:
        params: Walking parameters.
        pattern: The pattern to re-plan (its arrays are rewritten).
        initial_feet_m: Measured initial ankle positions, (2, 3), left then right.
        initial_com_xy_m: Measured initial CoM (x, y).

    Attributes:
        nominal_feet_xy_m: The footholds as first planned, (n_steps + 1, 2, 2).
        nominal_cp_ref_m: The CP reference as first planned, (N, 2).
        swing: The current step's swing path, once re-planned (plan coordinates).
        replan_ticks: The tick of every re-plan.
    """

    def __init__(
        self,
        params: WalkingParams,
        pattern: WalkingPattern,
        initial_feet_m: np.ndarray,
        initial_com_xy_m: np.ndarray,
    ) -> None:
        self.params = params
        self.pattern = pattern
        self.initial_feet_m = initial_feet_m.copy()
        self.initial_com_xy_m = initial_com_xy_m.copy()
        self.dt_s = pattern.dt_s
        self.n_ticks = len(pattern.support)
        self.horizon = round(params.preview_horizon_s / self.dt_s)
        self.plan_t_s = np.arange(self.n_ticks + self.horizon) * self.dt_s
        self.nominal_feet_xy_m = pattern.feet_xy_plan.copy()
        self.nominal_cp_ref_m = pattern.cp_ref_m.copy()
        self.swing: SwingPath | None = None
        self.replan_ticks: list[int] = []
        self._preview: LivePreview | None = None
        self._chunk = self.horizon + CHUNK_STEPS * round(params.step_s / self.dt_s)
        self._valid_until = len(self.plan_t_s)  # references are valid before this tick

    def advance(self, tick: int) -> None:
        """The references of ``tick``, once the walk has been re-planned.

        The references ahead are recomputed in chunks (``CHUNK_STEPS``): when the preview's
        horizon reaches the end of the last chunk, the next one is computed.
        """
        if self._preview is None:
            return
        while tick + self.horizon + 1 >= self._valid_until < len(self.plan_t_s):
            self._rewrite_references(self._valid_until)
        self._preview.advance(tick, self.pattern)

    def restart_preview(self, com_xy_m: np.ndarray, com_vel_xy_m_s: np.ndarray) -> None:
        """The preview goes on from the measured CoM (plan coordinates, m) and velocity (m/s).

        After a re-planned step has landed, the preview's own CoM is where the first plan's
        walk had it, not where the robot is: left alone, the CP feedback keeps reading an error
        that the next steps answer again, and the walk drifts.
        """
        assert self._preview is not None, "a re-planned walk has its live preview"
        self._preview.restart(com_xy_m, com_vel_xy_m_s)

    def start_swing(self, step: int, tick: int) -> None:
        """The planned swing of ``step``, whose single support has begun by ``tick``.

        Its times are the pattern's: the nominal single support, moved by the whole ticks
        earlier re-plans shifted the walk by.
        """
        pat, p = self.pattern, self.params
        swing = 1 - int(pat.footstep_support[step])
        shift_s = tick * self.dt_s - self.plan_t_s[tick]
        start_s = p.step_start_s(step) + p.dsp_start_s
        self.swing = SwingPath.nominal(
            pat.feet_xy_plan[step, swing],
            pat.feet_xy_plan[step + 1, swing],
            start_s + shift_s,
            self.params.touchdown_s(step) + shift_s,
            p.swing_height_m,
        )

    def replan(self, tick: int, step: int, landing_xy_m: np.ndarray, touchdown_tick: int) -> None:
        """Land ``step``'s swing foot at ``landing_xy_m`` (plan coordinates) at ``touchdown_tick``.

        Args:
            tick: This tick, inside the step's single support; its references stay.
            step: The current step.
            landing_xy_m: The new landing of the swing ankle (m).
            touchdown_tick: The tick its single support ends at (> ``tick``).
        """
        assert self.swing is not None and touchdown_tick > tick
        if self._preview is None:
            self._preview = replayed_preview(self, tick)
        end_s = self.params.touchdown_s(step)
        retime(self.plan_t_s, tick, end_s, touchdown_tick, self.dt_s)
        move_footholds(self.pattern, self.nominal_feet_xy_m, step, landing_xy_m)
        self._rewrite_references(tick)
        self._retarget_swing(tick, step, touchdown_tick)
        self.replan_ticks.append(tick)

    def _rewrite_references(self, tick: int) -> None:
        """Every reference but the CoM's, at the ticks' plan times, for a chunk from ``tick``."""
        pat, n = self.pattern, self.n_ticks
        end = min(tick + self._chunk, len(self.plan_t_s))
        stop = max(min(end, n), tick)  # the chunk's last tick of the trial, plus one
        inside = slice(tick, stop)
        refs = gait_references(
            self.params,
            pat.plan,
            self.plan_t_s[tick:end],
            stop - tick,
            self.initial_feet_m,
            self.initial_com_xy_m,
        )
        assert self._preview is not None
        self._preview.zmp_ref_m[tick:end] = refs.zmp_ref_m
        self._preview.reference_changed(tick, end)
        pat.zmp_ref_m[inside] = refs.zmp_ref_m[: stop - tick]
        pat.zmp_ref_plain_m[inside] = refs.zmp_ref_plain_m
        pat.support[inside] = refs.phase.support
        pat.step_support[inside] = refs.phase.step_support
        pat.step_index[inside] = refs.phase.step
        pat.feet_m[inside] = refs.feet_m
        pat.alpha[inside] = refs.alpha
        self._valid_until = end

    def _retarget_swing(self, tick: int, step: int, touchdown_tick: int) -> None:
        """The swing foot from its state at ``tick`` to the new landing at touchdown."""
        assert self.swing is not None
        pat = self.pattern
        swing = 1 - int(pat.footstep_support[step])
        self.swing = self.swing.retarget(
            tick * self.dt_s,
            pat.feet_xy_plan[step + 1, swing],
            touchdown_tick * self.dt_s,
            self.params.swing_height_m,
            MIN_LIFT_PIECE_S,
        )
        end = min(touchdown_tick, self.n_ticks)
        pos, _ = self.swing.at(np.arange(tick, end) * self.dt_s)
        pat.feet_m[tick:end, swing, :2] = pos[:, :2]
        pat.feet_m[tick:end, swing, 2] = self.initial_feet_m[swing, 2] + pos[:, 2]


def retime(plan_t_s: np.ndarray, tick: int, end_s: float, touchdown_tick: int, dt_s: float) -> None:
    """Plan times (s, rewritten): the single support ends on ``touchdown_tick``, later ticks shift.

    The rest of the single support from ``tick`` is stretched to end at its nominal touchdown
    ``end_s`` (plan time) on ``touchdown_tick``; every later tick is shifted by the same whole
    number of ticks.
    """
    shift = touchdown_tick - round(end_s / dt_s)
    ramp = np.arange(touchdown_tick - tick) / (touchdown_tick - tick)
    plan_t_s[tick:touchdown_tick] = plan_t_s[tick] + ramp * (end_s - plan_t_s[tick])
    plan_t_s[touchdown_tick:] = (np.arange(touchdown_tick, len(plan_t_s)) - shift) * dt_s


def move_footholds(
    pattern: WalkingPattern, nominal_feet_xy_m: np.ndarray, step: int, landing_xy_m: np.ndarray
) -> None:
    """``step`` lands at ``landing_xy_m``; later steps keep their nominal placement (in place).

    Each later step's swing foot lands where the nominal plan puts it relative to that step's
    stance foot (``pattern.feet_xy_plan`` is rewritten; plan coordinates, m).
    """
    feet, supports = pattern.feet_xy_plan, pattern.footstep_support
    feet[step + 1, 1 - supports[step]] = landing_xy_m
    for later in range(step + 1, len(supports)):
        stance, swing = supports[later], 1 - supports[later]
        feet[later + 1] = feet[later]
        relative = nominal_feet_xy_m[later + 1, swing] - nominal_feet_xy_m[later + 1, stance]
        feet[later + 1, swing] = feet[later + 1, stance] + relative


def replayed_preview(replanner: Replanner, tick: int) -> LivePreview:
    """The preview on a not yet re-planned pattern's reference, replayed up to ``tick``."""
    r, pattern = replanner, replanner.pattern
    refs = gait_references(
        r.params,
        FootstepPlan(pattern.footstep_support, pattern.feet_xy_plan.copy()),
        r.plan_t_s,
        r.n_ticks,
        r.initial_feet_m,
        r.initial_com_xy_m,
    )
    gains = walking_preview_gains(r.params, r.dt_s, r.horizon)
    preview = LivePreview(gains, refs.zmp_ref_m, r.initial_com_xy_m)
    preview.advance(tick)
    return preview
