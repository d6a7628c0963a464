"""The metrics every trial has: outcome, CP error after the push, pelvis height, speed."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from camctl.metrics.record import MetricRecord


@dataclass(frozen=True, slots=True)
class BaseMetrics(MetricRecord):
    """The metrics of any trial.

    Attributes:
        survived: Whether the robot did not fall.
        fall_time_s: Trial time of the fall (s), NaN if it did not fall.
        peak_cp_error_m: Largest |xi - xi_ref| from the push start on (m).
        pelvis_z_settled_m: Median pelvis height (m, world z).
        pelvis_z_max_dev_m: Largest deviation of the pelvis height from its median (m).
        simulated_s: Simulated time reached (s).
        wall_time_s: Wall-clock time of the simulation loop (s).
        real_time_factor: simulated_s / wall_time_s.
    """

    survived: bool
    fall_time_s: float
    peak_cp_error_m: float
    pelvis_z_settled_m: float
    pelvis_z_max_dev_m: float
    simulated_s: float
    wall_time_s: float
    real_time_factor: float


def base_metrics(
    ts: pd.DataFrame,
    *,
    fall_time_s: float,
    push_start_s: float,
    simulated_s: float,
    wall_time_s: float,
) -> BaseMetrics:
    """The metrics of any trial from its time series.

    Args:
        ts: The trial's time series (``camctl.trial.BASE_COLUMNS`` at least).
        fall_time_s: Time of the fall (s), NaN if the robot did not fall.
        push_start_s: Start of the push (s); the CP error peak is taken from there on.
        simulated_s: Simulated time reached (s).
        wall_time_s: Wall-clock time of the simulation loop (s).
    """
    cp_err = np.hypot(ts["cp_x_m"] - ts["cp_ref_x_m"], ts["cp_y_m"] - ts["cp_ref_y_m"])
    after_push = cp_err[ts["t_s"] >= push_start_s]
    pelvis_z = ts["pelvis_z_m"]
    settled = float(pelvis_z.median()) if len(pelvis_z) else math.nan
    return BaseMetrics(
        survived=not math.isfinite(fall_time_s),
        fall_time_s=fall_time_s,
        peak_cp_error_m=float(after_push.max()) if len(after_push) else math.nan,
        pelvis_z_settled_m=settled,
        pelvis_z_max_dev_m=float((pelvis_z - settled).abs().max()) if len(pelvis_z) else math.nan,
        simulated_s=simulated_s,
        wall_time_s=wall_time_s,
        real_time_factor=simulated_s / wall_time_s if wall_time_s > 0 else math.nan,
    )
