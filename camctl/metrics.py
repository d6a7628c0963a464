"""Per-trial metrics, pure functions of the logged time series."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

CP_RECOVERED_M = 0.01
"""|xi - xi_ref| below this counts as recovered."""


def walking_metrics(
    ts: pd.DataFrame, walk_start_s: float, walk_end_s: float, push_start_s: float, dt_log_s: float
) -> dict[str, float]:
    """Metrics of a walking trial (needs the walking controller's columns).

    Returns:
        rms_cp_tracking_m and rms_zmp_tracking_m over the walk; min_cp_x_m and
        cp_recovery_time_s (from the push start until |xi - xi_ref| is back under 1 cm after its
        peak; NaN if never) after the push; zmp_saturated_time_s (time any axis saturated).
    """
    walk = ts[(ts["t_s"] >= walk_start_s) & (ts["t_s"] < walk_end_s)]
    cp_err = np.hypot(walk["cp_x_m"] - walk["cp_ref_x_m"], walk["cp_y_m"] - walk["cp_ref_y_m"])
    zmp_err = np.hypot(walk["zmp_x_m"] - walk["zmp_des_x_m"], walk["zmp_y_m"] - walk["zmp_des_y_m"])
    after = ts[ts["t_s"] >= push_start_s]
    err_after = np.hypot(
        after["cp_x_m"] - after["cp_ref_x_m"], after["cp_y_m"] - after["cp_ref_y_m"]
    )
    err = err_after.to_numpy()
    if len(err) == 0:
        recovery = math.nan
    else:
        peak = int(np.argmax(err))
        back = np.nonzero(err[peak:] < CP_RECOVERED_M)[0]
        recovery = (
            float(after["t_s"].iloc[peak + back[0]] - push_start_s) if len(back) else math.nan
        )
    saturated = (ts["zmp_saturated_x"] > 0) | (ts["zmp_saturated_y"] > 0)
    return {
        "rms_cp_tracking_m": float(np.sqrt(np.nanmean(cp_err**2))) if len(walk) else math.nan,
        "rms_zmp_tracking_m": float(np.sqrt(np.nanmean(zmp_err**2))) if len(walk) else math.nan,
        "min_cp_x_m": float(after["cp_x_m"].min()) if len(after) else math.nan,
        "cp_recovery_time_s": recovery,
        "zmp_saturated_time_s": float(saturated.sum() * dt_log_s),
    }


POSE_RETURNED_RAD = math.radians(1.0)
"""Every CAM joint within this of its initial command counts as returned to the initial pose."""


def _peak(values: pd.Series) -> float:
    """The value of largest magnitude, with its sign."""
    return float(values.iloc[int(values.abs().to_numpy().argmax())]) if len(values) else math.nan


SOFT_LIMIT_REACHED_RAD = math.radians(0.5)
"""A CAM joint command within this of a soft-range end counts as at its soft limit."""


def _peak_running_integral(values: np.ndarray, t_s: np.ndarray) -> float:
    """The running trapezoid integral of values over t_s at its largest magnitude, signed."""
    running = np.concatenate([[0.0], np.cumsum(0.5 * (values[1:] + values[:-1]) * np.diff(t_s))])
    return float(running[int(np.abs(running).argmax())])


def cam_integral_metrics(
    ts: pd.DataFrame, push_start_s: float, omega_rad_s: float, gravity_mps2: float
) -> dict[str, float]:
    """What the commanded CAM from the push on bought, in the LIPM (see ``camctl.budget``).

    Returns:
        cam_cmd_y_integral_nms2: the running integral of A q_dot* in y from the push start at
        its largest magnitude, signed (N m s^2): what the upper body delivered before it
        returned (the return to the initial pose brings the whole integral back near 0); and
        j_eq_x_ns = -(omega / c_z) * integral of (h_y - h_y(t_push)) exp(-omega (t - t_push)) dt
        (N s): the
        x impulse at the CoM with the same effect on the capture point (positive forward, so
        positive against the paper's backward push); the same for x: cam_cmd_x_integral_nms2 and
        j_eq_y_ns = +(omega / c_z) * integral of h_x exp(...) dt.
    """
    after = ts[ts["t_s"] >= push_start_s]
    t = after["t_s"].to_numpy()
    if len(t) < 2:
        return {
            k: math.nan
            for k in (
                "cam_cmd_y_integral_nms2",
                "j_eq_x_ns",
                "cam_cmd_x_integral_nms2",
                "j_eq_y_ns",
            )
        }
    decay = np.exp(-omega_rad_s * (t - push_start_s))
    gain = omega_rad_s**3 / gravity_mps2  # omega / c_z with c_z = g / omega^2
    h_x, h_y = after["cam_cmd_x_nms"].to_numpy(), after["cam_cmd_y_nms"].to_numpy()
    # Integrating the CMP shift dh/dt / (m g) by parts gives h - h(t_push) under the integral.
    return {
        "cam_cmd_y_integral_nms2": _peak_running_integral(h_y, t),
        "j_eq_x_ns": float(-gain * np.trapezoid((h_y - h_y[0]) * decay, t)),
        "cam_cmd_x_integral_nms2": _peak_running_integral(h_x, t),
        "j_eq_y_ns": float(gain * np.trapezoid((h_x - h_x[0]) * decay, t)),
    }


def soft_limit_times(
    ts: pd.DataFrame, push_start_s: float, soft_limits_rad: dict[str, tuple[float, float]]
) -> dict[str, float]:
    """Each CAM joint's first time (s, trial time) at or past a soft-range end from the push on.

    Args:
        ts: Time series with ``q_cmd_<joint>_rad`` columns.
        push_start_s: Push start (s).
        soft_limits_rad: Joint name (``..._Joint``) -> (min, max) in rad.

    Returns:
        soft_limit_time_<joint>_s (joint without ``_Joint``), NaN if never reached.
    """
    after = ts[ts["t_s"] >= push_start_s]
    out = {}
    for name, (lo, hi) in soft_limits_rad.items():
        short = name.removesuffix("_Joint")
        q = after[f"q_cmd_{short}_rad"].to_numpy()
        at = np.nonzero((q <= lo + SOFT_LIMIT_REACHED_RAD) | (q >= hi - SOFT_LIMIT_REACHED_RAD))[0]
        out[f"soft_limit_time_{short}_s"] = float(after["t_s"].iloc[at[0]]) if len(at) else math.nan
    return out


def cam_metrics(ts: pd.DataFrame, push_start_s: float, window_s: float = 0.5) -> dict[str, float]:
    """Metrics of a CAM controller (needs the CAM columns).

    Returns:
        peak_cam_cmd_y_nms and peak_cam_des_y_nms (signed values of largest magnitude of the
        commanded CAM A q_dot* and of h_des, y), peak_cam_y_nms (the same of the robot's
        measured CAM), rms_cam_error_nms (RMS of h_des - A q_dot* in y over ``window_s`` from
        the push start), peak_cam_cmd_x_nms (the same as peak_cam_cmd_y_nms, in x),
        peak_cam_cmd_xy_nms (the largest horizontal magnitude of A q_dot*),
        pose_return_time_s (from the push start until every CAM joint
        command is back within 1 deg of its initial value for good; NaN if not).
    """
    window = ts[(ts["t_s"] >= push_start_s) & (ts["t_s"] < push_start_s + window_s)]
    err = window["cam_des_y_nms"] - window["cam_cmd_y_nms"]
    q_cols = [c for c in ts.columns if c.startswith("q_cmd_")]
    q = ts[q_cols].to_numpy()
    away = np.any(np.abs(q - q[:1]) > POSE_RETURNED_RAD, axis=1)
    after = ts["t_s"].to_numpy() >= push_start_s
    moved = np.nonzero(away & after)[0]
    if len(ts) == 0:  # a fall on the first tick
        pose_return = math.nan
    elif len(moved) == 0:
        pose_return = 0.0
    elif moved[-1] == len(ts) - 1:
        pose_return = math.nan
    else:
        pose_return = float(ts["t_s"].iloc[moved[-1] + 1] - push_start_s)
    return {
        "peak_cam_cmd_y_nms": _peak(ts["cam_cmd_y_nms"]),
        "peak_cam_des_y_nms": _peak(ts["cam_des_y_nms"]),
        "peak_cam_y_nms": _peak(ts.loc[ts["t_s"] >= push_start_s, "cam_y_nms"]),
        "peak_cam_cmd_x_nms": _peak(ts["cam_cmd_x_nms"]),
        "peak_cam_cmd_xy_nms": float(np.hypot(ts["cam_cmd_x_nms"], ts["cam_cmd_y_nms"]).max())
        if len(ts)
        else math.nan,
        "rms_cam_error_nms": float(np.sqrt(np.mean(err**2))) if len(err) else math.nan,
        "pose_return_time_s": pose_return,
    }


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
