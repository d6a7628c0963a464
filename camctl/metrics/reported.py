"""Records of the metrics other blocks report as dicts: the push as resolved, the controller's.

``Push.metrics`` and ``Controller.metrics`` return plain dicts; ``from_columns`` turns them into
these records and fails on a metric it does not know or one it misses.
"""

from __future__ import annotations

from dataclasses import dataclass

from camctl.metrics.record import MetricRecord


@dataclass(frozen=True, slots=True)
class PushMetrics(MetricRecord):
    """The push as resolved (``Push.metrics``).

    Attributes:
        push_start_s: Onset (s, trial time).
        push_peak_n: Largest force magnitude of any tick (N).
        push_impulse_ns: Magnitude of the applied impulse (N s).
    """

    push_start_s: float
    push_peak_n: float
    push_impulse_ns: float


@dataclass(frozen=True, slots=True)
class WalkerTiming(MetricRecord):
    """Wall time in the walking controller's blocks over the trial (``WalkingController``).

    Attributes:
        walking_s: In the walking block: plan frame, pelvis target, leg IK (s).
        balance_s: In the balance block: CP feedback, Algorithm 1, ZMP control, gravity (s).
        upper_body_s: In the upper body: CAM tasks and QP (s).
    """

    walking_s: float
    balance_s: float
    upper_body_s: float


@dataclass(frozen=True, slots=True)
class QpStats(MetricRecord):
    """The CAM upper body's QP statistics over the trial (``CamUpperBody``).

    Attributes:
        qp_failures: Ticks whose QP was not solved (a count, as a float).
        qp_solve_us_mean: Mean solve time (us); NaN without a solve.
        qp_solve_us_p99: 99th percentile of the solve time (us); NaN without a solve.
    """

    qp_failures: float
    qp_solve_us_mean: float
    qp_solve_us_p99: float


@dataclass(frozen=True, slots=True)
class ControllerMetrics(MetricRecord):
    """What a controller reports (``Controller.metrics``); each group only where it applies.

    Attributes:
        walker: The walking controllers' block timing; None for ``stand``.
        qp: The CAM controllers' QP statistics; None for the others.
    """

    walker: WalkerTiming | None
    qp: QpStats | None
