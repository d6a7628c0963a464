"""Per-trial metrics, pure functions of the logged time series."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd


def trial_metrics(
    ts: pd.DataFrame,
    *,
    fall_time_s: float,
    push_start_s: float,
    simulated_s: float,
    wall_time_s: float,
) -> dict[str, float | bool | str]:
    """The one-row metrics of a trial.

    Args:
        ts: The trial's time series (``camctl.trial.BASE_COLUMNS`` at least).
        fall_time_s: Time of the fall, NaN if the robot did not fall.
        push_start_s: Start of the push (s); the CP error peak is taken from there on.
        simulated_s: Simulated time reached (s).
        wall_time_s: Wall-clock time of the simulation loop (s).

    Returns:
        survived, fall_time_s, peak_cp_error_m (max |xi - xi_ref| from the push start),
        pelvis_z_settled_m (median pelvis height), pelvis_z_max_dev_m (max deviation from it),
        simulated_s, wall_time_s, real_time_factor.
    """
    cp_err = np.hypot(ts["cp_x_m"] - ts["cp_ref_x_m"], ts["cp_y_m"] - ts["cp_ref_y_m"])
    after_push = cp_err[ts["t_s"] >= push_start_s]
    pelvis_z = ts["pelvis_z_m"]
    settled = float(pelvis_z.median()) if len(pelvis_z) else math.nan
    return {
        "survived": not math.isfinite(fall_time_s),
        "fall_time_s": fall_time_s,
        "peak_cp_error_m": float(after_push.max()) if len(after_push) else math.nan,
        "pelvis_z_settled_m": settled,
        "pelvis_z_max_dev_m": float((pelvis_z - settled).abs().max())
        if len(pelvis_z)
        else math.nan,
        "simulated_s": simulated_s,
        "wall_time_s": wall_time_s,
        "real_time_factor": simulated_s / wall_time_s if wall_time_s > 0 else math.nan,
    }
