"""What the commanded CAM from the push on bought, in the LIPM (see ``camctl.budget``)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from camctl.metrics.record import MetricRecord


@dataclass(frozen=True, slots=True)
class CamIntegralMetrics(MetricRecord):
    """The commanded CAM's integral from the push start and its LIPM-equivalent impulse.

    Attributes:
        cam_cmd_y_integral_nms2: The running integral of A q_dot* in y from the push start at
            its largest magnitude, signed (N m s^2): what the upper body delivered before it
            returned (the return to the initial pose brings the whole integral back near 0).
        j_eq_x_ns: -(omega / c_z) * integral of (h_y - h_y(t_push)) exp(-omega (t - t_push)) dt
            (N s): the x impulse at the CoM with the same effect on the capture point
            (positive forward, so positive against the paper's backward push).
        cam_cmd_x_integral_nms2: As cam_cmd_y_integral_nms2, in x (N m s^2).
        j_eq_y_ns: +(omega / c_z) * integral of (h_x - h_x(t_push)) exp(...) dt (N s).
    """

    cam_cmd_y_integral_nms2: float
    j_eq_x_ns: float
    cam_cmd_x_integral_nms2: float
    j_eq_y_ns: float


def _peak_running_integral(values: np.ndarray, t_s: np.ndarray) -> float:
    """The running trapezoid integral of values over t_s at its largest magnitude, signed."""
    running = np.concatenate([[0.0], np.cumsum(0.5 * (values[1:] + values[:-1]) * np.diff(t_s))])
    return float(running[int(np.abs(running).argmax())])


def cam_integral_metrics(
    ts: pd.DataFrame, push_start_s: float, omega_rad_s: float, gravity_mps2: float
) -> CamIntegralMetrics:
    """The integral of the commanded CAM from the push start and its J_eq.

    Args:
        ts: The trial's time series (``cam_cmd_x_nms``, ``cam_cmd_y_nms``).
        push_start_s: Start of the push (s).
        omega_rad_s: The LIPM frequency sqrt(g / c_z) (rad/s).
        gravity_mps2: Gravity (m/s^2).
    """
    after = ts[ts["t_s"] >= push_start_s]
    t = after["t_s"].to_numpy()
    if len(t) < 2:
        return CamIntegralMetrics(math.nan, math.nan, math.nan, math.nan)
    decay = np.exp(-omega_rad_s * (t - push_start_s))
    gain = omega_rad_s**3 / gravity_mps2  # omega / c_z with c_z = g / omega^2
    h_x, h_y = after["cam_cmd_x_nms"].to_numpy(), after["cam_cmd_y_nms"].to_numpy()
    # Integrating the CMP shift dh/dt / (m g) by parts gives h - h(t_push) under the integral.
    return CamIntegralMetrics(
        cam_cmd_y_integral_nms2=_peak_running_integral(h_y, t),
        j_eq_x_ns=float(-gain * np.trapezoid((h_y - h_y[0]) * decay, t)),
        cam_cmd_x_integral_nms2=_peak_running_integral(h_x, t),
        j_eq_y_ns=float(gain * np.trapezoid((h_x - h_x[0]) * decay, t)),
    )
