"""The metrics of a CAM controller: its peak CAM, its tracking error, the return to the pose."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from camctl.metrics.record import MetricRecord

POSE_RETURNED_RAD = math.radians(1.0)
"""Every CAM joint within this of its initial command counts as returned to the initial pose."""


@dataclass(frozen=True, slots=True)
class CamMetrics(MetricRecord):
    """The metrics of a CAM controller's trial (world axes).

    Attributes:
        peak_cam_cmd_y_nms: The commanded CAM A q_dot* in y of largest magnitude, signed (N m s).
        peak_cam_des_y_nms: The same of h_des in y (N m s).
        peak_cam_y_nms: The same of the robot's measured CAM in y, from the push start on.
        peak_cam_cmd_x_nms: As peak_cam_cmd_y_nms, in x (N m s).
        peak_cam_cmd_xy_nms: The largest horizontal magnitude of A q_dot* (N m s).
        rms_cam_error_nms: RMS of h_des - A q_dot* in y over a window from the push start
            (N m s).
        pose_return_time_s: From the push start until every CAM joint command is back within
            ``POSE_RETURNED_RAD`` of its initial value for good (s); NaN if it is not.
    """

    peak_cam_cmd_y_nms: float
    peak_cam_des_y_nms: float
    peak_cam_y_nms: float
    peak_cam_cmd_x_nms: float
    peak_cam_cmd_xy_nms: float
    rms_cam_error_nms: float
    pose_return_time_s: float


def _peak(values: pd.Series) -> float:
    """The value of largest magnitude, with its sign."""
    return float(values.iloc[int(values.abs().to_numpy().argmax())]) if len(values) else math.nan


def _pose_return_time_s(ts: pd.DataFrame, push_start_s: float) -> float:
    """From the push start until every ``q_cmd_*`` is back near its first value for good (s)."""
    q_cols = [c for c in ts.columns if c.startswith("q_cmd_")]
    q = ts[q_cols].to_numpy()
    away = np.any(np.abs(q - q[:1]) > POSE_RETURNED_RAD, axis=1)
    after = ts["t_s"].to_numpy() >= push_start_s
    moved = np.nonzero(away & after)[0]
    if len(ts) == 0:  # a fall on the first tick
        return math.nan
    if len(moved) == 0:
        return 0.0
    if moved[-1] == len(ts) - 1:
        return math.nan
    return float(ts["t_s"].iloc[moved[-1] + 1] - push_start_s)


def cam_metrics(ts: pd.DataFrame, push_start_s: float, window_s: float = 0.5) -> CamMetrics:
    """The metrics of a CAM controller (needs the CAM columns).

    Args:
        ts: The trial's time series.
        push_start_s: Start of the push (s).
        window_s: Length of the window of rms_cam_error_nms from the push start (s).
    """
    window = ts[(ts["t_s"] >= push_start_s) & (ts["t_s"] < push_start_s + window_s)]
    err = window["cam_des_y_nms"] - window["cam_cmd_y_nms"]
    return CamMetrics(
        peak_cam_cmd_y_nms=_peak(ts["cam_cmd_y_nms"]),
        peak_cam_des_y_nms=_peak(ts["cam_des_y_nms"]),
        peak_cam_y_nms=_peak(ts.loc[ts["t_s"] >= push_start_s, "cam_y_nms"]),
        peak_cam_cmd_x_nms=_peak(ts["cam_cmd_x_nms"]),
        peak_cam_cmd_xy_nms=float(np.hypot(ts["cam_cmd_x_nms"], ts["cam_cmd_y_nms"]).max())
        if len(ts)
        else math.nan,
        rms_cam_error_nms=float(np.sqrt(np.mean(err**2))) if len(err) else math.nan,
        pose_return_time_s=_pose_return_time_s(ts, push_start_s),
    )
