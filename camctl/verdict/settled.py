"""The outcome at a trial's end: fell, survived if its state settled, undecided if not."""

from __future__ import annotations

import numpy as np
import pandas as pd

from camctl.verdict.outcome import Outcome, Verdict


def settled_at_end(ts: pd.DataFrame, window_s: float, cp_error_m: float) -> bool:
    """Whether |xi - xi_ref| stayed below ``cp_error_m`` over the last ``window_s`` of ``ts``.

    Args:
        ts: A trial's time series (``t_s``, ``cp_*_m`` and the plan's ``cp_ref_*_m``).
        window_s: The window at the end (s); a shorter series is judged over all of it.
        cp_error_m: The largest CP error of a settled state (m).
    """
    if ts.empty:
        return False
    t_s = ts["t_s"].to_numpy()
    tail = ts[t_s >= t_s[-1] - window_s]
    error_m = np.hypot(tail["cp_x_m"] - tail["cp_ref_x_m"], tail["cp_y_m"] - tail["cp_ref_y_m"])
    return bool(np.all(error_m < cp_error_m))


def final_outcome(
    fell: bool, stopped_by: Verdict | None, reached_end: bool, settled: bool
) -> Outcome:
    """How a trial ended.

    Args:
        fell: The fall detector fired.
        stopped_by: The early verdict that ended the trial, if one did.
        reached_end: The trial ran to ``sim.duration_s``.
        settled: ``settled_at_end`` of its time series.
    """
    if stopped_by is not None:
        return stopped_by.outcome
    if fell:
        return Outcome.FELL
    return Outcome.SURVIVED if reached_end and settled else Outcome.UNDECIDED
