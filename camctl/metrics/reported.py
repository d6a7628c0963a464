"""Records of the metrics other blocks report as dicts: the push as resolved, the controller's.

``Push.metrics`` and ``Controller.metrics`` return plain dicts; ``from_columns`` turns them into
these records and fails on a metric it does not know or one it misses.
"""

from __future__ import annotations

from dataclasses import dataclass

from camctl.metrics.record import MetricRecord


@dataclass(frozen=True, slots=True)
class PendulumMetrics(MetricRecord):
    """A pendulum push as it went (``PendulumPush.metrics``).

    Attributes:
        pendulum_release_s: When the bob was released (s, trial time).
        pendulum_nominal_ns: The bob's momentum at its lowest point, m sqrt(2 g h) (N s): the
            paper's "impact assuming the weight stops".
        pendulum_received_ratio: The impulse the robot received over the nominal one (1).
        pendulum_impact_speed_m_s: The bob's speed in the step before its first contact (m/s).
        pendulum_contact_start_s: The first step with a bob-robot contact (s), NaN if none.
        pendulum_contact_s: From the first to the last step with contact (s), NaN if none.
        pendulum_strikes: Separate contacts (1: one strike; more when the bob is not caught).
    """

    pendulum_release_s: float
    pendulum_nominal_ns: float
    pendulum_received_ratio: float
    pendulum_impact_speed_m_s: float
    pendulum_contact_start_s: float
    pendulum_contact_s: float
    pendulum_strikes: float


@dataclass(frozen=True, slots=True)
class PushMetrics(MetricRecord):
    """The push as resolved (``Push.metrics``), or as received (``PendulumPush.metrics``).

    Attributes:
        push_start_s: Onset (s, trial time); a pendulum's: when its bob is to reach its
            lowest point.
        push_peak_n: Largest force magnitude of any tick (N).
        push_impulse_ns: Magnitude of the impulse the robot received (N s): the applied one,
            or the sum of the bob's contact forces over the ticks.
        pendulum: A pendulum push's own metrics; None for a force pulse.
    """

    push_start_s: float
    push_peak_n: float
    push_impulse_ns: float
    pendulum: PendulumMetrics | None = None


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
class StepStats(MetricRecord):
    """What the step adjuster did over the trial (``Stepper``).

    Attributes:
        steps_adjusted: Steps whose landing or touchdown was re-planned (a count, as a float).
        step_replans: Re-plans of the walk (a count, as a float).
        step_move_max_m: The farthest a re-planned landing moved from its nominal one (m).
        steps_at_length_bound: Re-planned steps whose last solution lands at the reach's
            length bound, ahead or behind (a count, as a float).
        steps_at_width_bound: Re-planned steps whose last solution lands at a width bound
            (a count, as a float).
        steps_at_shortest: Re-planned steps whose last solution's single support is the
            shortest allowed, ``ssp_min_s`` (a count, as a float).
    """

    steps_adjusted: float
    step_replans: float
    step_move_max_m: float
    steps_at_length_bound: float
    steps_at_width_bound: float
    steps_at_shortest: float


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
        stepping: The step adjuster's; None for a controller that does not step.
    """

    walker: WalkerTiming | None
    qp: QpStats | None
    stepping: StepStats | None = None
