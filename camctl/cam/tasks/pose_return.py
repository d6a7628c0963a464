"""The pose return: q_dot ~ q_dot_init = K_init (q_init - q_cmd), weight w_init (eqs. 12, 14)."""

from __future__ import annotations

import numpy as np

from camctl.cam.tasks import CamSetup, CamTick
from camctl.hqp import Task


class PoseReturn:
    """A velocity that brings the CAM joints back to their initial pose at rate K_init (1/s)."""

    vanishes_at_rest = True  # b = K_init (q_init - q_cmd)

    def __init__(self, setup: CamSetup) -> None:
        self.q_init_rad = setup.q_init_rad
        self.k_init_per_s = setup.params.k_init_per_s
        self.task = Task(None, np.zeros(len(self.q_init_rad)), setup.params.w_init)

    def compute(self, tick: CamTick) -> Task:
        """The target b = K_init (q_init - q_cmd) (rad/s)."""
        b = self.task.b
        np.subtract(self.q_init_rad, tick.q_cmd_rad, out=b)
        b *= self.k_init_per_s
        return self.task
