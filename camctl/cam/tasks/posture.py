"""The posture regulariser q_dot ~ 0, weight w_q; lower levels do not preserve it (eq. 13)."""

from __future__ import annotations

import numpy as np

from camctl.cam.tasks import CamSetup, CamTick
from camctl.hqp import Task


class Posture:
    """A constant task: the same small velocity penalty every tick."""

    vanishes_at_rest = True  # b = 0

    def __init__(self, setup: CamSetup) -> None:
        self.task = Task(None, np.zeros(len(setup.q_init_rad)), setup.params.w_q, None)

    def compute(self, tick: CamTick) -> Task:
        """The constant task."""
        return self.task
