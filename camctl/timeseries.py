"""A trial's recording: preallocated time-series rows and full-state snapshots."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

if TYPE_CHECKING:
    import mujoco


class TimeSeriesLog:
    """One row every ``log_every`` ticks, and the full MuJoCo qpos at chosen ticks.

    The log holds values only (no getters), so a trial that holds it pickles; the blocks'
    ``LogSpec`` write the rows.

    Args:
        columns: The column names of a row.
        n_ticks: Ticks of the trial.
        log_every: Ticks between rows.
        snapshot_ticks: Ticks at which the full qpos is kept.
    """

    def __init__(
        self, columns: tuple[str, ...], n_ticks: int, log_every: int, snapshot_ticks: set[int]
    ) -> None:
        self.columns = columns
        self.log_every = log_every
        self.rows = np.full((n_ticks // log_every + 1, len(columns)), np.nan)
        self.n_rows = 0
        self.snapshot_ticks = snapshot_ticks
        self.snapshots: list[np.ndarray] = []

    def row_for(self, tick: int) -> np.ndarray | None:
        """The row to fill at this tick (every ``log_every`` ticks), else None."""
        if tick % self.log_every:
            return None
        row = self.rows[self.n_rows]
        self.n_rows += 1
        return row

    def snapshot(self, tick: int, t_s: float, data: mujoco.MjData) -> None:
        """Keep qpos and the mocap positions with the time (s) if this is a snapshot tick."""
        if tick in self.snapshot_ticks:
            self.snapshots.append(np.concatenate([[t_s], data.qpos, data.mocap_pos.ravel()]))

    def timeseries(self) -> pd.DataFrame:
        """The rows so far."""
        return pd.DataFrame(self.rows[: self.n_rows], columns=list(self.columns))

    def snapshot_frame(self, nq: int, nmocap: int = 0) -> pd.DataFrame:
        """The snapshots so far: t_s, the nq values of qpos, each mocap body's position (m).

        A scene's mocap bodies (a pendulum's pivot) come as ``mocap_<i>_x``, ``_y``, ``_z``.
        """
        mocap = [f"mocap_{i}_{axis}" for i in range(nmocap) for axis in "xyz"]
        qpos = [f"qpos_{i}" for i in range(nq)]
        return pd.DataFrame(self.snapshots, columns=["t_s", *qpos, *mocap])
