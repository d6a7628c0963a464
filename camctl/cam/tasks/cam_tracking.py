"""CAM tracking: A_cam q_dot ~ h_des, weight w_cam (eqs. 12-13).

A_cam is the x, y angular rows of the centroidal momentum matrix at the CAM joints' columns
(N m s per rad/s): the state's CMM, or the authors' mass-matrix formula
(``controller.cam.a_cam=authors``, ``camctl.cam.a_cam``).
"""

from __future__ import annotations

import numpy as np

from camctl.cam.a_cam import ACamForm, AuthorsCmm, CmmColumns
from camctl.cam.tasks import CamSetup, CamTick
from camctl.hqp import Task


class CamTracking:
    """The CAM task; its tolerance is 0 (a level builder relaxes it, ``Task.relaxed``)."""

    vanishes_at_rest = True  # b = h_des

    def __init__(self, setup: CamSetup) -> None:
        robot, self.pin_v = setup.robot, setup.pin_v
        self._form: ACamForm = (
            AuthorsCmm(robot.pin_model, robot.joints.pin_q, self.pin_v)
            if setup.params.a_cam == "authors"
            else CmmColumns(self.pin_v)
        )
        self.a_cam = np.zeros((2, len(self.pin_v)))
        """A_cam (N m s per rad/s), rewritten every tick."""
        self.task = Task(self.a_cam, np.zeros(2), setup.params.w_cam, 0.0)

    def compute(self, tick: CamTick) -> Task:
        """A_cam of this tick's state and b = h_des."""
        self._form.write(tick.state, self.a_cam)
        self.task.b[:] = tick.h_des_nms
        return self.task
