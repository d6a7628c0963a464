"""The sensor-to-actuator latency: the torque of tick t acts from tick t + k."""

from __future__ import annotations

import numpy as np


class TorqueDelay:
    """A ring of the last k + 1 torque commands; ``delayed`` returns the one of k ticks ago.

    Before k commands exist the first one acts: the robot starts at rest, held by it.

    Args:
        delay_ticks: k (ticks).
        n_joints: Torques per command.
    """

    def __init__(self, delay_ticks: int, n_joints: int) -> None:
        self.delay_ticks = delay_ticks
        self._ring = np.zeros((delay_ticks + 1, n_joints))
        self._count = 0  # commands seen

    def delayed(self, torque_nm: np.ndarray) -> np.ndarray:
        """Store this tick's command; the command that acts now (N m; a view of the ring)."""
        k, ring = self.delay_ticks, self._ring
        if self._count == 0:
            ring[:] = torque_nm
        else:
            ring[self._count % (k + 1)] = torque_nm
        self._count += 1
        return ring[(self._count - 1 - k) % (k + 1)] if self._count > k else ring[0]
