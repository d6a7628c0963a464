"""The HQP's CAM tolerance eps(|h_des|), the cubic of the paper's Fig. 4."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from camctl.cam.params import CamParams
    from camctl.hqp import Task


def cam_tolerance(
    h_norm_nms: float, eps_max_nms: float, h_min_nms: float, h_max_nms: float
) -> float:
    """eps_max below h_min, 0 above h_max, a cubic with zero end slopes between (N m s).

    Args:
        h_norm_nms: |h_des|, the 2-norm of (h_x, h_y).
        eps_max_nms: Tolerance for small desired CAM (authors: 0.4).
        h_min_nms: |h_des| up to which the tolerance is eps_max (authors: 1).
        h_max_nms: |h_des| from which the tolerance is 0 (authors: 3).
    """
    if h_norm_nms <= h_min_nms:
        return eps_max_nms
    if h_norm_nms >= h_max_nms:
        return 0.0
    tau = (h_norm_nms - h_min_nms) / (h_max_nms - h_min_nms)
    return eps_max_nms * (1.0 - tau * tau * (3.0 - 2.0 * tau))


def relaxed_cam(cam: Task, params: CamParams) -> Task:
    """The CAM task held within eps(|h_des|) by the levels below it (eq. 14); arrays shared."""
    h = cam.b
    tolerance = cam_tolerance(
        math.hypot(h[0], h[1]), params.eps_max_nms, params.eps_h_min_nms, params.eps_h_max_nms
    )
    return cam.relaxed(tolerance)
