"""A trial's recording: preallocated time-series rows and full-state snapshots."""

from __future__ import annotations

import copy

import mujoco
import numpy as np
import pandas as pd

SNAPSHOT, POSE = 1, 2
"""What a kept tick's pose is for: the snapshot strip, the video frames (or both)."""


class TimeSeriesLog:
    """One row every ``log_every`` ticks, and the full scene pose at chosen ticks.

    The log holds values only (no getters), so a trial that holds it pickles; the blocks'
    ``LogSpec`` write the rows.

    Args:
        columns: The column names of a row.
        n_ticks: Ticks of the trial.
        log_every: Ticks between rows.
        snapshot_ticks: Ticks at which the pose is kept for the snapshot strip.
        pose_ticks: Ticks at which it is kept for a video (``camctl render``).
    """

    def __init__(
        self,
        columns: tuple[str, ...],
        n_ticks: int,
        log_every: int,
        snapshot_ticks: set[int],
        pose_ticks: set[int] | None = None,
    ) -> None:
        self.columns = columns
        self.log_every = log_every
        self.rows = np.full((n_ticks // log_every + 1, len(columns)), np.nan)
        self.n_rows = 0
        self.kept: dict[int, int] = dict.fromkeys(pose_ticks or (), POSE)
        for tick in snapshot_ticks:
            self.kept[tick] = self.kept.get(tick, 0) | SNAPSHOT
        self.snapshots: list[np.ndarray] = []
        self.poses: list[np.ndarray] = []

    def row_for(self, tick: int) -> np.ndarray | None:
        """The row to fill at this tick (every ``log_every`` ticks), else None."""
        if tick % self.log_every:
            return None
        row = self.rows[self.n_rows]
        self.n_rows += 1
        return row

    def snapshot(self, tick: int, t_s: float, data: mujoco.MjData) -> None:
        """Keep the scene's pose (``pose_of``) with the time (s) if this tick is kept."""
        kind = self.kept.get(tick)
        if kind is None:
            return
        pose = np.concatenate([[t_s], pose_of(data)])
        if kind & SNAPSHOT:
            self.snapshots.append(pose)
        if kind & POSE:
            self.poses.append(pose)

    def with_columns(self, columns: tuple[str, ...], filled: dict[str, float]) -> TimeSeriesLog:
        """A copy with these columns, those of ``filled`` at one value in every row so far.

        Every other column is copied by name.

        Raises:
            KeyError: A column neither filled nor in this log.
        """
        other = copy.copy(self)
        other.columns = columns
        other.rows = np.full((len(self.rows), len(columns)), np.nan)
        index = {name: i for i, name in enumerate(self.columns)}
        for j, name in enumerate(columns):
            if name in filled:
                other.rows[: self.n_rows, j] = filled[name]
            else:
                other.rows[:, j] = self.rows[:, index[name]]
        other.snapshots, other.poses = list(self.snapshots), list(self.poses)
        return other

    def timeseries(self) -> pd.DataFrame:
        """The rows so far."""
        return pd.DataFrame(self.rows[: self.n_rows], columns=list(self.columns))

    def snapshot_frame(self, nq: int, nmocap: int = 0) -> pd.DataFrame:
        """The snapshots so far: t_s, then the pose's columns (``pose_columns``)."""
        return _pose_frame(self.snapshots, nq, nmocap)

    def pose_frame(self, nq: int, nmocap: int = 0) -> pd.DataFrame:
        """The video's poses so far, with the columns of ``snapshot_frame``."""
        return _pose_frame(self.poses, nq, nmocap)


def _pose_frame(poses: list[np.ndarray], nq: int, nmocap: int) -> pd.DataFrame:
    """Poses as a frame: t_s, then ``pose_columns``."""
    return pd.DataFrame(poses, columns=["t_s", *pose_columns(nq, nmocap)])


def pose_of(data: mujoco.MjData) -> np.ndarray:
    """A scene's pose: qpos, then each mocap body's position (m) and quaternion (w, x, y, z).

    The mocap bodies are a push rig's (a pendulum's pivot); the robot has none.
    """
    return np.concatenate([data.qpos, data.mocap_pos.ravel(), data.mocap_quat.ravel()])


def pose_columns(nq: int, nmocap: int) -> list[str]:
    """The columns of ``pose_of``: qpos_<i>, mocap_<i>_x/_y/_z, mocap_<i>_qw/_qx/_qy/_qz."""
    position = [f"mocap_{i}_{axis}" for i in range(nmocap) for axis in "xyz"]
    quat = [f"mocap_{i}_q{axis}" for i in range(nmocap) for axis in "wxyz"]
    return [*(f"qpos_{i}" for i in range(nq)), *position, *quat]


def set_pose(model: mujoco.MjModel, data: mujoco.MjData, pose: np.ndarray) -> None:
    """Put a scene in a pose of ``pose_of`` and compute its kinematics (``mj_forward``)."""
    nq, nmocap = model.nq, model.nmocap
    data.qpos[:] = pose[:nq]
    data.mocap_pos[:] = pose[nq : nq + 3 * nmocap].reshape(nmocap, 3)
    data.mocap_quat[:] = pose[nq + 3 * nmocap :].reshape(nmocap, 4)
    mujoco.mj_forward(model, data)
