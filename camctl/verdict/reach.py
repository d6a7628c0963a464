"""Early fall: the capture point past any recovery the feet, the steps and the CAM allow."""

from __future__ import annotations

import math

import numpy as np

from camctl.walking.step_params import StepAdjustmentParams


def outside_feet_m(cp_xy_m: np.ndarray, soles_xy_m: np.ndarray, reach_m: float) -> np.ndarray:
    """How far the capture point is outside the box that holds both feet, per axis (x, y; m).

    The box is the world-axis bounding box of both sole origins grown by ``reach_m`` on every
    side: it holds both soles at any yaw, so the support polygon of either foot, of both, and
    of any step in place. Each axis's distance is 0 inside the box's extent on that axis.

    Args:
        cp_xy_m: Capture point (x, y), world frame.
        soles_xy_m: Sole origins (2 feet x (x, y)), world frame.
        reach_m: Farthest a sole's edge is from its origin (m).
    """
    low = soles_xy_m.min(axis=0) - reach_m
    high = soles_xy_m.max(axis=0) + reach_m
    return np.maximum(np.maximum(low - cp_xy_m, cp_xy_m - high), 0.0)


def cam_reach_m(
    cam_xy_nms: np.ndarray,
    cam_cap_nms: float,
    weight_n: float,
    omega_rad_s: float,
) -> np.ndarray:
    """How far outside the ZMP's region the CAM can still catch the CP, per axis (x, y; m).

    With the CMP ``p = z -+ dL/dt / (m g)`` (z the ZMP; the CP's x moves with the CAM about y,
    its y with the CAM about x) the CP ``xi' = omega (xi - p)`` stays bounded only if
    ``xi(0) = omega * integral(exp(-omega s) p(s) ds)``. Integrating the CAM term by parts, its
    share is ``omega / (m g) * (L(0) - omega * integral(exp(-omega s) L(s) ds))``, at most
    ``2 omega L_max / (m g)`` in size while ``|L| <= L_max``. ``L_max`` is the budget, or the
    CAM the robot has now if that is more: a CP farther outside than this on an axis diverges
    whatever the ZMP and a CAM within ``L_max`` do.

    Args:
        cam_xy_nms: The centroidal angular momentum now (x, y), world frame (N m s).
        cam_cap_nms: The CAM budget (N m s).
        weight_n: The robot's weight m g (N).
        omega_rad_s: The LIPM's natural frequency (rad/s).
    """
    about_y, about_x = abs(float(cam_xy_nms[1])), abs(float(cam_xy_nms[0]))
    l_max = np.maximum(cam_cap_nms, np.array([about_y, about_x]))
    return 2.0 * omega_rad_s * l_max / weight_n


def sole_reach_m(toe_m: float, heel_m: float, half_width_m: float) -> float:
    """Farthest a point of a rectangular sole is from the sole origin (m)."""
    return math.hypot(max(toe_m, heel_m), half_width_m)


def stepping_reach_m(steps: StepAdjustmentParams, omega_rad_s: float) -> float:
    """How far past the feet steps can still catch the CP (m): any number of them.

    Each step lands at most ``L`` (the longest bound) from the stance foot, one single
    support of at least ``ssp_min_s`` after the last, while the CP's distance from the stance
    grows by exp(omega T); the CP is caught by no number of steps beyond
    L / (1 - exp(-omega T_min)) (the N-step capture region of the LIPM as N grows; Koolen et
    al., "Capturability-based analysis and control of legged locomotion", 2012).
    """
    longest = max(steps.length_fwd_m, steps.length_back_m, steps.width_max_m)
    return longest / (1.0 - math.exp(-omega_rad_s * steps.ssp_min_s))
