"""Foot slip: how far a loaded foot's sole frame moves on the floor while it carries weight."""

from __future__ import annotations

import math

import numpy as np

LOADED_N = 100.0
"""A foot carrying more vertical ground reaction than this counts as planted."""


class FootSlip:
    """Per foot, the horizontal distance from where it was planted, while it stays loaded.

    ``max_slip_m`` is the largest such distance over the trial, over both feet.
    """

    def __init__(self) -> None:
        self._anchor: list[tuple[float, float] | None] = [None, None]
        self.max_slip_m = 0.0

    def update(self, fz_n: np.ndarray, sole_pos_in_world_m: np.ndarray) -> None:
        """Track one tick of both feet."""
        for foot, fz in enumerate(fz_n.tolist()):
            if fz <= LOADED_N:
                self._anchor[foot] = None
                continue
            x, y = sole_pos_in_world_m[foot, :2].tolist()
            anchor = self._anchor[foot]
            if anchor is None:
                self._anchor[foot] = (x, y)
            else:
                d = math.hypot(x - anchor[0], y - anchor[1])
                if d > self.max_slip_m:
                    self.max_slip_m = d
