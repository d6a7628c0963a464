"""The metrics of a walking trial: CP and ZMP tracking over the walk, recovery after the push."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from camctl.metrics.record import MetricRecord

CP_RECOVERED_M = 0.01
"""|xi - xi_ref| below this counts as recovered."""
EXCURSION_WINDOW_S = 1.5
"""After the push's onset, the window the CP's furthest excursion is taken over (s)."""


@dataclass(frozen=True, slots=True)
class WalkingMetrics(MetricRecord):
    """The metrics of a walking controller's trial.

    Attributes:
        rms_cp_tracking_m: RMS of |xi - xi_ref| over the walk (m).
        rms_zmp_tracking_m: RMS of |p - p_z_des| (measured ZMP) over the walk (m).
        min_cp_x_m: Smallest CP x from the push start on (m, world).
        cp_excursion_x_m: How far the CP x moved back from its value at the push's onset, at
            its furthest within ``EXCURSION_WINDOW_S`` (m; negative: backward).
        cp_recovery_time_s: From the push start until |xi - xi_ref| is back under
            ``CP_RECOVERED_M`` after its peak (s); NaN if never.
        zmp_saturated_time_s: Time either ZMP axis was saturated (s).
    """

    rms_cp_tracking_m: float
    rms_zmp_tracking_m: float
    min_cp_x_m: float
    cp_excursion_x_m: float
    cp_recovery_time_s: float
    zmp_saturated_time_s: float


def _recovery_time_s(after: pd.DataFrame, push_start_s: float) -> float:
    """From the push start until the CP error is back under CP_RECOVERED_M after its peak (s)."""
    err = np.hypot(
        after["cp_x_m"] - after["cp_ref_x_m"], after["cp_y_m"] - after["cp_ref_y_m"]
    ).to_numpy()
    if len(err) == 0:
        return math.nan
    peak = int(np.argmax(err))
    back = np.nonzero(err[peak:] < CP_RECOVERED_M)[0]
    return float(after["t_s"].iloc[peak + back[0]] - push_start_s) if len(back) else math.nan


def cp_excursion_x_m(ts: pd.DataFrame, push_start_s: float) -> float:
    """The CP x's furthest move back from its value at the onset, within the window (m).

    The onset's row is the one nearest it (an onset in ticks need not equal a row's time to
    the last bit). NaN without rows, or when the trial ended (fell) before the onset.
    """
    if len(ts) < 2:
        return math.nan
    t_s = ts["t_s"].to_numpy()
    start = t_s[int(abs(t_s - push_start_s).argmin())]
    if abs(start - push_start_s) > t_s[1] - t_s[0]:  # no row at the onset: it never came
        return math.nan
    window = ts[(t_s >= start) & (t_s < start + EXCURSION_WINDOW_S)]
    return float(window["cp_x_m"].min() - window["cp_x_m"].iloc[0])


def walking_metrics(
    ts: pd.DataFrame, walk_start_s: float, walk_end_s: float, push_start_s: float, dt_log_s: float
) -> WalkingMetrics:
    """The metrics of a walking trial (needs the walking controller's columns).

    Args:
        ts: The trial's time series.
        walk_start_s: Start of the walk (s): the tracking errors are over [start, end).
        walk_end_s: End of the walk (s).
        push_start_s: Start of the push (s).
        dt_log_s: Time between two rows of ``ts`` (s).
    """
    walk = ts[(ts["t_s"] >= walk_start_s) & (ts["t_s"] < walk_end_s)]
    cp_err = np.hypot(walk["cp_x_m"] - walk["cp_ref_x_m"], walk["cp_y_m"] - walk["cp_ref_y_m"])
    zmp_err = np.hypot(walk["zmp_x_m"] - walk["zmp_des_x_m"], walk["zmp_y_m"] - walk["zmp_des_y_m"])
    after = ts[ts["t_s"] >= push_start_s]
    saturated = (ts["zmp_saturated_x"] > 0) | (ts["zmp_saturated_y"] > 0)
    return WalkingMetrics(
        rms_cp_tracking_m=float(np.sqrt(np.nanmean(cp_err**2))) if len(walk) else math.nan,
        rms_zmp_tracking_m=float(np.sqrt(np.nanmean(zmp_err**2))) if len(walk) else math.nan,
        min_cp_x_m=float(after["cp_x_m"].min()) if len(after) else math.nan,
        cp_excursion_x_m=cp_excursion_x_m(ts, push_start_s),
        cp_recovery_time_s=_recovery_time_s(after, push_start_s),
        zmp_saturated_time_s=float(saturated.sum() * dt_log_s),
    )
