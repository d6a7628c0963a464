"""The half-sine pulse: an impact-like push that rises and falls smoothly, peak at mid-duration."""

from __future__ import annotations

import numpy as np


def half_sine(u: np.ndarray) -> np.ndarray:
    """Force over peak force at normalised times ``u`` in [0, 1): sin(pi u)."""
    return np.sin(np.pi * u)
