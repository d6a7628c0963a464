"""A trial's metrics: the one row of metrics.csv, as a typed record."""

from __future__ import annotations

from dataclasses import dataclass

from camctl.metrics.base import BaseMetrics
from camctl.metrics.cam import CamMetrics
from camctl.metrics.cam_integral import CamIntegralMetrics
from camctl.metrics.record import MetricRecord
from camctl.metrics.reported import ControllerMetrics, PushMetrics
from camctl.metrics.soft_limits import SoftLimitTimes
from camctl.metrics.walking import WalkingMetrics


@dataclass(frozen=True, slots=True)
class TrialMetrics(MetricRecord):
    """Every metric of a trial; ``columns()`` is metrics.csv's row, in this order.

    Attributes:
        base: The metrics of any trial (outcome first).
        walking: A walking controller's; None for ``stand``.
        cam: A CAM controller's peaks, tracking error and pose return; None for the others.
        cam_integral: A CAM controller's integral of commanded CAM and J_eq; None likewise.
        soft_limits: A CAM controller's soft-limit times; None likewise.
        push: The push as resolved.
        foot_slip_max_m: The largest slip of a loaded foot over the trial (m).
        controller: What the controller reports (block timing, QP statistics).
        fall_reason: Why the trial ended early, "" if it did not.
    """

    base: BaseMetrics
    walking: WalkingMetrics | None
    cam: CamMetrics | None
    cam_integral: CamIntegralMetrics | None
    soft_limits: SoftLimitTimes | None
    push: PushMetrics
    foot_slip_max_m: float
    controller: ControllerMetrics
    fall_reason: str
