"""The rectangular pulse: the paper's push, at its peak over the whole duration."""

from __future__ import annotations

import numpy as np


def rect(u: np.ndarray) -> np.ndarray:
    """Force over peak force at normalised times ``u`` in [0, 1): 1 throughout."""
    return np.ones_like(u)
