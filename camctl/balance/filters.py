"""First-order low-pass filter in the authors' backward-Euler form."""

from __future__ import annotations

import math

import numpy as np


class LowPass:
    """y <- (y + a x) / (1 + a), a = 2 pi f dt: a first-order low-pass at cutoff f.

    Args:
        cutoff_hz: Cutoff frequency.
        dt_s: Sample time.
        size: Length of the filtered vector.
    """

    def __init__(self, cutoff_hz: float, dt_s: float, size: int) -> None:
        self._a = 2.0 * math.pi * cutoff_hz * dt_s
        self.y = np.zeros(size)

    def reset(self, value: np.ndarray) -> None:
        """Start the filter at a value."""
        self.y[:] = value

    def update(self, x: np.ndarray) -> np.ndarray:
        """Filter one sample; the returned array is the filter state."""
        self.y += self._a * x
        self.y /= 1.0 + self._a
        return self.y
