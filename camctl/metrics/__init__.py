"""Per-trial metrics: typed records computed from the logged time series.

Each block's record sits beside the function that computes it; ``TrialMetrics`` holds them all
and gives metrics.csv's row (``TrialMetrics.columns``).
"""

from camctl.metrics.base import BaseMetrics, base_metrics
from camctl.metrics.cam import POSE_RETURNED_RAD, CamMetrics, cam_metrics
from camctl.metrics.cam_integral import CamIntegralMetrics, cam_integral_metrics
from camctl.metrics.record import Metric, MetricRecord, UnknownMetricError, check_metric_names
from camctl.metrics.reported import (
    ControllerMetrics,
    PushMetrics,
    QpStats,
    StepStats,
    WalkerTiming,
)
from camctl.metrics.row import TrialMetrics
from camctl.metrics.soft_limits import SOFT_LIMIT_REACHED_RAD, SoftLimitTimes, soft_limit_times
from camctl.metrics.walking import CP_RECOVERED_M, WalkingMetrics, walking_metrics

__all__ = [
    "CP_RECOVERED_M",
    "POSE_RETURNED_RAD",
    "SOFT_LIMIT_REACHED_RAD",
    "BaseMetrics",
    "CamIntegralMetrics",
    "CamMetrics",
    "ControllerMetrics",
    "Metric",
    "MetricRecord",
    "PushMetrics",
    "QpStats",
    "SoftLimitTimes",
    "StepStats",
    "TrialMetrics",
    "UnknownMetricError",
    "WalkerTiming",
    "WalkingMetrics",
    "base_metrics",
    "cam_integral_metrics",
    "cam_metrics",
    "check_metric_names",
    "soft_limit_times",
    "walking_metrics",
]
