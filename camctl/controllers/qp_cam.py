"""qp_cam, the paper's eq. 12: one weighted QP trading CAM tracking against the pose return.

min   w_cam |A_cam q_dot - h_des|^2 + w_init |q_dot - q_dot_init|^2 (+ w_q |q_dot|^2)
s.t.  the velocity limit (from the soft ranges)
"""

from __future__ import annotations

from functools import partial

from camctl.cam.controller import CamParts
from camctl.cam.params import CamParams
from camctl.controllers.cam_walking import build_cam_walking
from camctl.hqp import Item


def levels(parts: CamParts, params: CamParams) -> list[list[Item]]:
    """One level: CAM, pose return and (when w_q > 0) the posture regulariser, weighted."""
    level: list[Item] = [parts.task("cam"), parts.task("pose_return")]
    if params.w_q > 0.0:
        level.append(parts.task("posture"))
    level.append(parts.limit("velocity_limit"))
    return [level]


build = partial(build_cam_walking, levels)
