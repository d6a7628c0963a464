"""Parameters of the CAM controllers (fact sheet section 7), all of them config values."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from camctl.cam.on_failure import FAILURE_POLICIES
from camctl.errors import ConfigError
from camctl.robot.joint_names import CAM_JOINTS
from camctl.validation import allowed

CAM_SOFT_RANGES_DEG: dict[str, list[float]] = {
    "Waist2_Joint": [-20.0, 20.0],
    "Upperbody_Joint": [-20.0, 20.0],
    "L_Shoulder2_Joint": [-40.0, 40.0],
    "L_Shoulder3_Joint": [30.0, 80.0],
    "L_Elbow_Joint": [-110.0, 40.0],
    "R_Shoulder2_Joint": [-40.0, 40.0],
    "R_Shoulder3_Joint": [-80.0, -30.0],
    "R_Elbow_Joint": [-40.0, 110.0],
}
"""The authors' soft position ranges of the 8 CAM joints in the HQP (deg)."""
A_CAM_FORMS = ("cmm", "authors")
"""Forms of A_cam (``controller.cam.a_cam``, ``camctl.cam.a_cam``)."""
ON_FAILURE = tuple(FAILURE_POLICIES)
"""What the CAM controller does when its first level fails (``controller.cam.on_failure``):
the names of ``camctl.cam.on_failure.FAILURE_POLICIES``."""


@dataclass(frozen=True, slots=True)
class CamParams:
    """Weights, gains, bounds and tolerance of the QP-CAM and HQP-CAM controllers.

    Attributes:
        w_cam: Weight of the CAM task |A q_dot - h_des|^2.
        w_q: Weight of the velocity regulariser |q_dot|^2 (level 1 of the HQP; QP if > 0).
        w_init: Weight of the return task |q_dot - q_dot_init|^2 (QP) or of level 2 (HQP).
        k_init_per_s: q_dot_init = k_init (q_init - q_cmd).
        k_q_per_s: Position-limit bounds K_q (q_lim - q_cmd).
        velocity_limit_rad_s: |q_dot| bound of every CAM joint.
        soft_ranges_deg: Position range of each CAM joint (deg).
        eps_max_nms: HQP tolerance for small |h_des|.
        eps_h_min_nms: |h_des| up to which the tolerance is eps_max.
        eps_h_max_nms: |h_des| from which the tolerance is 0.
        on_failure: "hold" (keep the last q_dot*) or "zero" (q_dot* = 0) when the first level
            fails (``camctl.cam.on_failure``).
        a_cam: "cmm" (Pinocchio's centroidal momentum matrix, the paper) or "authors" (the
            authors' mass-matrix formula), see ``camctl.cam.a_cam``.
    """

    w_cam: float = field(default=2500.0, metadata=allowed(gt=0.0))
    w_q: float = field(default=50.0, metadata=allowed(ge=0.0))
    w_init: float = field(default=2500.0, metadata=allowed(ge=0.0))
    k_init_per_s: float = field(default=20.0, metadata=allowed(ge=0.0))
    k_q_per_s: float = field(default=50.0, metadata=allowed(gt=0.0))
    velocity_limit_rad_s: float = field(default=3.0 * math.pi, metadata=allowed(gt=0.0))
    soft_ranges_deg: dict[str, list[float]] = field(
        default_factory=lambda: dict(CAM_SOFT_RANGES_DEG)
    )
    eps_max_nms: float = field(default=0.4, metadata=allowed(ge=0.0))
    eps_h_min_nms: float = field(default=1.0, metadata=allowed(ge=0.0))
    eps_h_max_nms: float = field(default=3.0, metadata=allowed(gt=0.0))
    on_failure: str = field(default="hold", metadata=allowed(choices=ON_FAILURE))
    a_cam: str = field(default="cmm", metadata=allowed(choices=A_CAM_FORMS))


def soft_limits_rad(params: CamParams) -> tuple[np.ndarray, np.ndarray]:
    """The CAM joints' soft position limits (rad), in ``CAM_JOINTS`` order.

    Raises:
        ConfigError: A CAM joint without a range, or one that is not [min, max] with min < max.
    """
    lo, hi = [], []
    for name in CAM_JOINTS:
        rng = params.soft_ranges_deg.get(name)
        if rng is None or len(rng) != 2 or not rng[0] < rng[1]:
            raise ConfigError(
                f"controller.cam.soft_ranges_deg.{name}",
                f"must be [min, max] in deg with min < max, got {rng}",
            )
        lo.append(math.radians(rng[0]))
        hi.append(math.radians(rng[1]))
    return np.array(lo), np.array(hi)
