"""``robot.*``: which model is loaded and how it is modified at load time."""

from __future__ import annotations

from dataclasses import dataclass, field

from camctl.validation import allowed

ACTUATOR_SETS = ("paper_era", "catalog")
"""``paper_era``: every motor at +-300 N m, damping and friction loss as the paper's model.
``catalog``: per-joint torque limits and friction classes of the newest public model."""
INERTIAL_SETS = ("paper_era", "latest")
"""``paper_era``: the bodies as the paper's model. ``latest``: the newest public model's body
inertials where they differ (``camctl/models/<model>/inertials_latest.yaml``: a heavier head)."""


@dataclass(frozen=True, slots=True)
class RobotConfig:
    """Which robot model and how it is modified at load time.

    Attributes:
        model: Model folder under ``camctl/models/``.
        foot_scale: Scale of both sole boxes (length, width, forward offset); Algorithm 1's
            support margin follows the loaded soles.
        actuators: Actuator set, one of ``ACTUATOR_SETS``.
        keyframe: The MuJoCo keyframe of the initial state.
        inertials: Inertial set, one of ``INERTIAL_SETS``.
    """

    model: str = "tocabi"
    foot_scale: float = field(
        default=1.0, metadata=allowed(gt=0.25, le=2.0, hint="the paper's study: 1.0, 0.85, 0.7")
    )
    actuators: str = field(default="paper_era", metadata=allowed(choices=ACTUATOR_SETS))
    keyframe: str = "front"
    inertials: str = field(default="paper_era", metadata=allowed(choices=INERTIAL_SETS))
