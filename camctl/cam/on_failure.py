"""What the CAM upper body commands when its first QP level has no solution.

``controller.cam.on_failure`` names a policy of ``FAILURE_POLICIES``; the upper body picks it
when it is built. A policy sets this tick's CAM-joint velocity command q_dot* (rad/s) in place
from the last tick's; q_cmd then integrates it as on any tick.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

FailurePolicy = Callable[[np.ndarray], None]
"""policy(qd_cmd_rad_s): this tick's q_dot* (rad/s, ``CAM_JOINTS`` order), written in place."""


def hold(qd_cmd_rad_s: np.ndarray) -> None:
    """Keep the last tick's q_dot*: the CAM joints go on moving as they did."""


def zero(qd_cmd_rad_s: np.ndarray) -> None:
    """q_dot* = 0: the CAM joints stop where they are commanded."""
    qd_cmd_rad_s[:] = 0.0


FAILURE_POLICIES: dict[str, FailurePolicy] = {"hold": hold, "zero": zero}
"""The policies by name (``controller.cam.on_failure``)."""
