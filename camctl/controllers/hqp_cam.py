"""hqp_cam, the paper's eqs. 13-14: CAM tracking has strict priority over the pose return.

level 1: min w_cam |A_cam q_dot - h_des|^2 + w_q |q_dot|^2, s.t. the velocity limit;
level 2: min w_init |q_dot - q_dot_init|^2, s.t. the velocity limit and
         |A_cam q_dot - A_cam q_dot_1*| <= eps,
with the tolerance eps of level 1's CAM task from |h_des| (``camctl.cam.tolerance``).
"""

from __future__ import annotations

from functools import partial

from camctl.cam.controller import CamParts
from camctl.cam.params import CamParams
from camctl.cam.tolerance import relaxed_cam
from camctl.controllers.cam_walking import build_cam_walking
from camctl.hqp import Item


def levels(parts: CamParts, params: CamParams) -> list[list[Item]]:
    """Two levels: CAM (held within its tolerance) with the regulariser, then the pose return."""
    return [
        [
            relaxed_cam(parts.task("cam"), params),
            parts.task("posture"),
            parts.limit("velocity_limit"),
        ],
        [parts.task("pose_return")],
    ]


build = partial(build_cam_walking, levels)
