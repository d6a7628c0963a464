"""First-order low-pass filter in the authors' backward-Euler form."""

from __future__ import annotations

import math
from typing import Any

import numpy as np


class LowPass:
    """y <- (y + a x) / (1 + a), a = 2 pi f dt: a first-order low-pass at cutoff f.

    The state is a float or an array (the shape of what ``reset`` was given); on a float the
    update costs two Python operations instead of two NumPy calls.

    Args:
        cutoff_hz: Cutoff frequency.
        dt_s: Sample time.
        initial: Initial state.
    """

    def __init__(self, cutoff_hz: float, dt_s: float, initial: float | np.ndarray = 0.0) -> None:
        self._a = 2.0 * math.pi * cutoff_hz * dt_s
        self.y: Any = np.array(initial, dtype=float) if np.ndim(initial) else float(initial)

    def reset(self, value: float | np.ndarray) -> None:
        """Start the filter at a value."""
        self.y = np.array(value, dtype=float) if np.ndim(value) else float(value)

    def update(self, x: Any) -> Any:
        """Filter one sample; returns the new state (a new array when the state is one)."""
        self.y = (self.y + self._a * x) / (1.0 + self._a)
        return self.y
