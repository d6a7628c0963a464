"""Swing-foot trajectories: cubic blends with zero end velocities."""

from __future__ import annotations

from typing import Any

import numpy as np


def smoothstep(tau: Any) -> Any:
    """The cubic 3 tau^2 - 2 tau^3 on [0, 1] (clipped outside): 0 -> 1 with zero end slopes.

    ``tau`` is an array or a float (a float is clipped without a NumPy call).
    """
    tau = min(max(tau, 0.0), 1.0) if isinstance(tau, float) else np.clip(tau, 0.0, 1.0)
    return tau * tau * (3.0 - 2.0 * tau)


def swing_height(tau: np.ndarray, height_m: float) -> np.ndarray:
    """Swing-foot lift over single support: a cubic up to height_m at mid-swing, then down.

    Args:
        tau: Fraction of the single-support phase elapsed, in [0, 1].
        height_m: Peak lift.
    """
    up = smoothstep(2.0 * tau)
    down = smoothstep(2.0 * tau - 1.0)
    return height_m * np.where(tau < 0.5, up, 1.0 - down)
