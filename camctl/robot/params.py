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
class BodyGroupError:
    """How one group of bodies of the simulated robot differs from the controller's model.

    Attributes:
        mass_scale: Scale of each body's mass and, with it, its inertia (a uniform density
            change).
        com_offset_m: Added to each body's CoM, in the body's frame (x, y, z).
    """

    mass_scale: float = field(default=1.0, metadata=allowed(gt=0.0, le=10.0))
    com_offset_m: list[float] = field(
        default_factory=lambda: [0.0, 0.0, 0.0], metadata=allowed(ge=-0.5, le=0.5, length=3)
    )


@dataclass(frozen=True, slots=True)
class MismatchConfig:
    """``robot.mismatch.*``: the simulated robot's errors; the controller's model stays nominal.

    Every key changes the MuJoCo model only (``camctl.robot.mismatch``); Pinocchio, the joint
    PD's torque limits and the mass the controllers use are the nominal model's.

    Attributes:
        torso: The pelvis, waist, upper body, neck and head.
        arms: Both arms, from the first shoulder link.
        legs: Both legs, from the hip roll link.
        inertia_scale: Scale of every body's rotational inertia about its CoM.
        payload_kg: A point mass fixed to the upper body (``Upperbody_Link``).
        payload_pos_m: Where, in the upper body's frame (x, y, z).
        friction_scale: Scale of the sliding friction of the floor and the soles.
        damping_scale: Scale of every joint's damping.
        frictionloss_scale: Scale of every joint's friction loss (dry friction).
        armature_kgm2: Added to every actuated joint's armature (reflected rotor inertia).
        torque_limit_scale: Scale of the motors' torque limits.
    """

    torso: BodyGroupError = field(default_factory=BodyGroupError)
    arms: BodyGroupError = field(default_factory=BodyGroupError)
    legs: BodyGroupError = field(default_factory=BodyGroupError)
    inertia_scale: float = field(default=1.0, metadata=allowed(gt=0.0, le=10.0))
    payload_kg: float = field(default=0.0, metadata=allowed(ge=0.0, le=200.0))
    payload_pos_m: list[float] = field(
        default_factory=lambda: [0.0, 0.0, 0.0], metadata=allowed(ge=-1.0, le=1.0, length=3)
    )
    friction_scale: float = field(default=1.0, metadata=allowed(gt=0.0, le=10.0))
    damping_scale: float = field(default=1.0, metadata=allowed(ge=0.0, le=100.0))
    frictionloss_scale: float = field(default=1.0, metadata=allowed(ge=0.0, le=100.0))
    armature_kgm2: float = field(default=0.0, metadata=allowed(ge=0.0, le=10.0))
    torque_limit_scale: float = field(default=1.0, metadata=allowed(gt=0.0, le=10.0))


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
        mismatch: How the simulated robot differs from the controller's model.
    """

    model: str = "tocabi"
    foot_scale: float = field(
        default=1.0, metadata=allowed(gt=0.25, le=2.0, hint="the paper's study: 1.0, 0.85, 0.7")
    )
    actuators: str = field(default="paper_era", metadata=allowed(choices=ACTUATOR_SETS))
    keyframe: str = "front"
    inertials: str = field(default="paper_era", metadata=allowed(choices=INERTIAL_SETS))
    mismatch: MismatchConfig = field(default_factory=MismatchConfig)
