"""qp_cam, the paper's eq. 12: one weighted QP trading CAM tracking against the pose return.

min   w_cam |A_cam q_dot - h_des|^2 + w_init |q_dot - q_dot_init|^2 (+ w_q |q_dot|^2)
s.t.  the soft-range velocity bounds
"""

from __future__ import annotations

from functools import partial

from camctl.cam.controller import CamTasks
from camctl.cam.params import CamParams
from camctl.controllers.cam_walking import build_cam_walking
from camctl.hqp import Task


def levels(tasks: CamTasks, params: CamParams) -> list[list[Task]]:
    """One level: CAM, pose return and (when w_q > 0) the posture regulariser, weighted."""
    level = [tasks.cam(params.w_cam, 0.0), tasks.pose_return]
    if params.w_q > 0.0:
        level.append(tasks.posture)
    return [level]


build = partial(build_cam_walking, levels)
