"""Foot slip: how far a loaded foot's sole frame moves on the floor while it carries weight."""

from __future__ import annotations

import numpy as np

LOADED_N = 100.0
"""A foot carrying more vertical ground reaction than this counts as planted."""


class FootSlip:
    """Per foot, the horizontal distance from where it was planted, while it stays loaded.

    ``max_slip_m`` is the largest such distance over the trial, over both feet.
    """

    def __init__(self) -> None:
        self._anchor = np.zeros((2, 2))
        self._loaded = np.zeros(2, dtype=bool)
        self.max_slip_m = 0.0

    def update(self, fz_n: np.ndarray, sole_pos_in_world_m: np.ndarray) -> None:
        """Track one tick of both feet."""
        for foot in range(2):
            if fz_n[foot] > LOADED_N:
                xy = sole_pos_in_world_m[foot, :2]
                if not self._loaded[foot]:
                    self._loaded[foot] = True
                    self._anchor[foot] = xy
                else:
                    d = float(np.hypot(*(xy - self._anchor[foot])))
                    if d > self.max_slip_m:
                        self.max_slip_m = d
            else:
                self._loaded[foot] = False
