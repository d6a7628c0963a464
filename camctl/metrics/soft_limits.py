"""When each CAM joint reached a soft-range end after the push: one column per joint."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Self

import numpy as np
import pandas as pd

from camctl.metrics.record import Metric, MetricRecord, UnknownMetricError
from camctl.robot.joints import CAM_JOINTS

SOFT_LIMIT_REACHED_RAD = math.radians(0.5)
"""A CAM joint command within this of a soft-range end counts as at its soft limit."""


def _column(joint: str) -> str:
    """The column of a joint (``..._Joint``): ``soft_limit_time_<joint without _Joint>_s``."""
    return f"soft_limit_time_{joint.removesuffix('_Joint')}_s"


COLUMN_JOINTS = {_column(joint): joint for joint in CAM_JOINTS}
"""Column -> CAM joint."""


@dataclass(frozen=True, slots=True)
class SoftLimitTimes(MetricRecord):
    """Each CAM joint's first time at a soft-range end from the push on.

    Attributes:
        times_s: CAM joint name (``..._Joint``) -> its first trial time (s) within
            ``SOFT_LIMIT_REACHED_RAD`` of either end of its soft range from the push start on,
            NaN if never; the column is ``soft_limit_time_<joint without _Joint>_s``.

    Raises:
        UnknownMetricError: A joint that is not a CAM joint.
    """

    times_s: dict[str, float]

    def __post_init__(self) -> None:
        for joint in self.times_s:
            if joint not in CAM_JOINTS:
                raise UnknownMetricError(
                    f"SoftLimitTimes: '{joint}' is not a CAM joint; CAM joints: "
                    + ", ".join(CAM_JOINTS)
                )

    def columns(self) -> dict[str, Metric]:
        """``soft_limit_time_<joint>_s`` of each joint given, in its order."""
        return {_column(joint): t for joint, t in self.times_s.items()}

    @classmethod
    def column_names(cls) -> tuple[str, ...]:
        """The column of every CAM joint, in ``CAM_JOINTS`` order."""
        return tuple(COLUMN_JOINTS)

    @classmethod
    def _from_given(cls, values: Mapping[str, Metric]) -> Self:
        """The joints whose columns are given."""
        return cls({j: float(values[c]) for c, j in COLUMN_JOINTS.items() if c in values})

    def _absent(self, name: str) -> bool:
        """Never: a joint not given is missing, not of an absent group.

        Raises:
            UnknownMetricError: ``name`` is no CAM joint's column.
        """
        if name not in COLUMN_JOINTS:
            raise UnknownMetricError(f"SoftLimitTimes has no metric '{name}'")
        return False


def soft_limit_times(
    ts: pd.DataFrame, push_start_s: float, soft_limits_rad: dict[str, tuple[float, float]]
) -> SoftLimitTimes:
    """Each CAM joint's first time (s, trial time) at or past a soft-range end from the push on.

    Args:
        ts: Time series with ``q_cmd_<joint>_rad`` columns.
        push_start_s: Push start (s).
        soft_limits_rad: CAM joint name (``..._Joint``) -> (min, max) in rad.
    """
    after = ts[ts["t_s"] >= push_start_s]
    times_s = {}
    for name, (lo, hi) in soft_limits_rad.items():
        q = after[f"q_cmd_{name.removesuffix('_Joint')}_rad"].to_numpy()
        at = np.nonzero((q <= lo + SOFT_LIMIT_REACHED_RAD) | (q >= hi - SOFT_LIMIT_REACHED_RAD))[0]
        times_s[name] = float(after["t_s"].iloc[at[0]]) if len(at) else math.nan
    return SoftLimitTimes(times_s)
