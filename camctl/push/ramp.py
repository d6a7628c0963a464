"""The ramp: a push that grows linearly from zero to its peak and then stops."""

from __future__ import annotations

import numpy as np


def ramp(u: np.ndarray) -> np.ndarray:
    """Force over peak force at normalised times ``u`` in [0, 1): u."""
    return np.asarray(u, dtype=float)
