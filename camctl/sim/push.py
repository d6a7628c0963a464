"""External pushes: a constant force on a body over a time window, through ``xfrc_applied``.

The window is counted in ticks, not compared in floating-point seconds, so a push of 0.1 s at
2 kHz acts for exactly 200 ticks.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True)
class Push:
    """A constant force in world axes applied at a body's centre of mass.

    Attributes:
        force_in_world_n: Force vector (N).
        start_tick: First tick the push acts on.
        end_tick: First tick after the push.
        body: MuJoCo body id it acts on.
    """

    force_in_world_n: np.ndarray
    start_tick: int
    end_tick: int
    body: int

    @classmethod
    def from_seconds(
        cls, force_in_world_n: np.ndarray, start_s: float, duration_s: float, dt_s: float, body: int
    ) -> Push:
        """A push acting for start_s <= t < start_s + duration_s, at ticks of dt_s."""
        start = round(start_s / dt_s)
        return cls(
            np.asarray(force_in_world_n, dtype=float), start, start + round(duration_s / dt_s), body
        )

    def apply(self, xfrc_applied: np.ndarray, tick: int) -> float:
        """Write the push into MuJoCo's ``xfrc_applied`` for this tick.

        Returns:
            The x component of the applied force (N), for logging.
        """
        row = xfrc_applied[self.body]
        if self.start_tick <= tick < self.end_tick:
            row[0:3] = self.force_in_world_n
            return float(self.force_in_world_n[0])
        row[0:3] = 0.0
        return 0.0
