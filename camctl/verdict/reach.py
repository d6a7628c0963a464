"""Early fall: the capture point past any recovery the feet and the CAM budget allow."""

from __future__ import annotations

import math

import numpy as np


def outside_feet_m(cp_xy_m: np.ndarray, soles_xy_m: np.ndarray, reach_m: float) -> float:
    """How far the capture point is outside the box that holds both feet (m); 0 inside.

    The box is the world-axis bounding box of both sole origins grown by ``reach_m`` on every
    side: it holds both soles at any yaw, so the support polygon of either foot, of both, and
    of any step in place.

    Args:
        cp_xy_m: Capture point (x, y), world frame.
        soles_xy_m: Sole origins (2 feet x (x, y)), world frame.
        reach_m: Farthest a sole's edge is from its origin (m).
    """
    low = soles_xy_m.min(axis=0) - reach_m
    high = soles_xy_m.max(axis=0) + reach_m
    out = np.maximum(np.maximum(low - cp_xy_m, cp_xy_m - high), 0.0)
    return math.hypot(float(out[0]), float(out[1]))


def cam_reach_m(
    cam_cap_nms: float, mass_kg: float, omega_rad_s: float, gravity_mps2: float
) -> float:
    """How far outside the ZMP's region a CAM within ``cam_cap_nms`` can still catch the CP (m).

    With the CMP ``p = z - dL/dt / (m g)`` (z the ZMP), the CP ``xi' = omega (xi - p)`` stays
    bounded only if ``xi(0) = omega * integral(exp(-omega s) p(s) ds)``. Integrating the CAM
    term by parts, its share is ``omega / (m g) * (L(0) - omega * integral(exp(-omega s) L(s)
    ds))``, at most ``2 omega L_max / (m g)`` in size when ``|L| <= L_max``: a CP farther than
    that outside the ZMP's region diverges whatever the ZMP and the CAM do.
    """
    return 2.0 * omega_rad_s * cam_cap_nms / (mass_kg * gravity_mps2)


def sole_reach_m(toe_m: float, heel_m: float, half_width_m: float) -> float:
    """Farthest a point of a rectangular sole is from the sole origin (m)."""
    return math.hypot(max(toe_m, heel_m), half_width_m)
