"""busy_arms: hqp_cam with both hands held still in the pelvis frame, above everything else.

level 1: the hands (``hand_hold``), strict, with a tiny q_dot damping, s.t. the velocity limit;
level 2: min w_cam |A_cam q_dot - h_des|^2 + w_q |q_dot|^2, the hands preserved;
level 3: min w_init |q_dot - q_dot_init|^2, the hands preserved and the CAM within eps.
The arms carry something that must not move (the load's mass is not modelled); CAM comes from
the two directions the hands leave free: mostly the waist, the arms compensating its turn.
Not in the paper.
"""

from __future__ import annotations

from functools import partial

from camctl.cam.controller import CamParts
from camctl.cam.params import CamParams
from camctl.cam.tolerance import relaxed_cam
from camctl.controllers.cam_walking import build_cam_walking
from camctl.hqp import Item

HAND_LEVEL_DAMPING = 1e-8
"""Weight of |q_dot|^2 in the hand level, not preserved below. Six hand rows on eight joints
leave the level's Hessian singular but for the stack's 1e-12 regularisation (condition about
1e12), and DAQP then fails a few problems in a thousand with joints pinned at their bounds."""


def levels(parts: CamParts, params: CamParams) -> list[list[Item]]:
    """Three levels: the hands, then CAM with the regulariser, then the pose return."""
    damping = parts.task("posture").weighted(HAND_LEVEL_DAMPING)
    return [
        [parts.task("hand_hold"), damping, parts.limit("velocity_limit")],
        [relaxed_cam(parts.task("cam"), params), parts.task("posture")],
        [parts.task("pose_return")],
    ]


build = partial(build_cam_walking, levels)
