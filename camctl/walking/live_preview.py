"""The preview controller run tick by tick, for a walk whose footsteps change as it goes.

``preview_trajectory`` runs the whole reference at once, before the first tick. When the step
adjuster moves a footstep, the ZMP reference after it changes, and the preview's CoM from then
on has to follow the new one: this runs the same recursion one tick at a time, reading the
reference as it is at that tick. Its state is the preview's own (open loop, as the authors'),
replayed from the start of the trial on the reference the pattern was built from.
"""

from __future__ import annotations

import numpy as np

from camctl.walking.pattern import WalkingPattern
from camctl.walking.preview import PreviewGains


class LivePreview:
    """The cart-table preview of both axes, advanced one tick at a time.

    Args:
        gains: The preview gains (horizon NL = len(gains.Gd)).
        zmp_ref_m: Reference ZMP per tick, (N + NL, 2), read as it is at each tick (m).
        initial_com_xy_m: Initial CoM (x, y), at rest (m).

    Attributes:
        tick: The tick whose state ``x`` is.
        x: The state [c, c_dot, c_ddot] per axis, (3, 2) (m, m/s, m/s^2).
    """

    def __init__(
        self, gains: PreviewGains, zmp_ref_m: np.ndarray, initial_com_xy_m: np.ndarray
    ) -> None:
        self.gains = gains
        self.zmp_ref_m = zmp_ref_m
        self._dp = np.diff(zmp_ref_m, axis=0)
        self.tick = 0
        self.x = np.zeros((3, 2))
        self.x[0] = initial_com_xy_m
        self._x_prev = self.x.copy()
        self._jerk = np.zeros(2)

    def restart(self, com_xy_m: np.ndarray, com_vel_xy_m_s: np.ndarray) -> None:
        """Go on from a CoM (x, y; m) and its velocity (m/s), with no acceleration or jerk."""
        self.x[0], self.x[1], self.x[2] = com_xy_m, com_vel_xy_m_s, 0.0
        self._x_prev = self.x.copy()
        self._jerk[:] = 0.0

    def reference_changed(self, start_tick: int, end_tick: int) -> None:
        """The ZMP reference changed over ticks [start_tick, end_tick): take its increments."""
        a, b = max(start_tick - 1, 0), min(end_tick, len(self._dp))
        np.subtract(self.zmp_ref_m[a + 1 : b + 1], self.zmp_ref_m[a:b], out=self._dp[a:b])

    def advance(self, tick: int, pattern: WalkingPattern | None = None) -> None:
        """Step the preview up to ``tick``.

        Each new state's CoM, velocity and CP go into ``pattern``'s rows (com_ref_m,
        com_vel_ref_m_s, cp_ref_m) if it is given.
        """
        g = self.gains
        horizon = len(g.Gd)
        while self.tick < tick:
            k = self.tick
            error = g.C @ self.x - self.zmp_ref_m[k]
            preview = g.Gd @ self._dp[k : k + horizon]
            self._jerk += -g.Gi * error - g.Gx @ (self.x - self._x_prev) - preview
            self._x_prev = self.x
            self.x = g.A @ self.x + np.outer(g.B, self._jerk)
            self.tick = k + 1
            if pattern is not None:
                self._write(pattern)

    def _write(self, pattern: WalkingPattern) -> None:
        """This state into the pattern's row of its tick."""
        k, x = self.tick, self.x
        pattern.com_ref_m[k] = x[0]
        pattern.com_vel_ref_m_s[k] = x[1]
        pattern.cp_ref_m[k] = x[0] + x[1] / pattern.omega_rad_s
