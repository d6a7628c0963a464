"""A trial's recording: the time-series rows (base columns, then the controller's) and snapshots."""

from __future__ import annotations

from typing import Protocol

import numpy as np
import pandas as pd

from camctl.log_spec import LogSpec


class LoggingBlock(Protocol):
    """A block that writes its own columns after the base ones (the controller)."""

    log_columns: tuple[str, ...]

    def log_values(self, out: np.ndarray) -> None:
        """Write the values of ``log_columns``."""


class TimeSeriesLog:
    """Preallocated rows, one every ``log_every`` ticks, and full-state snapshots.

    Args:
        base: The base columns' spec (what every trial logs).
        block: The controller, whose columns follow the base ones.
        n_ticks: Ticks of the trial.
        log_every: Ticks between rows.
        snapshot_ticks: Ticks at which the full MuJoCo qpos is kept.
    """

    def __init__(
        self,
        base: LogSpec,
        block: LoggingBlock,
        n_ticks: int,
        log_every: int,
        snapshot_ticks: set[int],
    ) -> None:
        self.base, self.block, self.log_every = base, block, log_every
        self.columns = base.headers + block.log_columns
        self.rows = np.full((n_ticks // log_every + 1, len(self.columns)), np.nan)
        self.n_rows = 0
        self.snapshot_ticks = snapshot_ticks
        self.snapshots: list[np.ndarray] = []

    def record(self, tick: int, t_s: float, base_source: object, qpos: np.ndarray) -> None:
        """Keep this tick's row (every ``log_every`` ticks) and snapshot (at the given ticks).

        Args:
            tick: The tick.
            t_s: Its time (s).
            base_source: What the base columns' getters read.
            qpos: MuJoCo's qpos at this tick.
        """
        if tick in self.snapshot_ticks:
            self.snapshots.append(np.concatenate([[t_s], qpos]))
        if tick % self.log_every == 0:
            row = self.rows[self.n_rows]
            self.base.write(base_source, row)
            self.block.log_values(row[len(self.base) :])
            self.n_rows += 1

    def timeseries(self) -> pd.DataFrame:
        """The rows so far."""
        return pd.DataFrame(self.rows[: self.n_rows], columns=list(self.columns))

    def snapshot_frame(self, nq: int) -> pd.DataFrame:
        """The snapshots so far: time_s and the nq values of qpos."""
        return pd.DataFrame(self.snapshots, columns=["t_s", *(f"qpos_{i}" for i in range(nq))])
