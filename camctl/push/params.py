"""What ``push.*`` configures, how the onset, direction and magnitude resolve, and the checks.

A push is a profile (``registry.PROFILES``) scaled to a peak force or to an impulse, along a
direction given as a vector or as an azimuth, from an onset given in seconds or as a phase of a
step of the walking plan. When both forms of a quantity are set, the second wins and the trial
records what it resolved to (``push_start_s``, ``push_impulse_ns``, ``push_peak_n``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from camctl.errors import ConfigError
from camctl.push.pendulum_params import PendulumConfig, check_pendulum
from camctl.push.registry import PROFILES
from camctl.validation import allowed
from camctl.walking.plan import WalkingParams

PENDULUM = "pendulum"
"""The ``push.profile`` whose force is the contact of a swung bob (``push.pendulum``)."""

_AXES_OF_QUARTERS = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0))


@dataclass(frozen=True, slots=True)
class PushConfig:
    """A push at a body's centre of mass (``push.*``).

    Attributes:
        force_n: Peak force (N); the magnitude unless ``impulse_ns`` is set.
        impulse_ns: Impulse (N s), the time integral of the force over the push; when set it
            gives the magnitude (the peak follows from the profile) and ``force_n`` is unused.
        profile: Shape over the duration, a name of ``PROFILES`` (``rect``: the paper's), or
            ``pendulum``: a bob swung into the robot (``pendulum``), whose contact sets the
            force; ``force_n``, ``impulse_ns`` and ``duration_s`` are then unused.
        direction: Direction [x, y, z] in world axes, normalised; unused when ``azimuth_deg``
            is set.
        azimuth_deg: Horizontal direction (deg) from +x (forward) towards +y (left): 0
            forward, 90 left, 180 backward (the paper's push), 270 right. When set, it gives
            the direction.
        start_s: Onset (s of trial time); unused when ``step`` is set.
        step: Onset by gait phase: the step of the walking plan, counted from 1 (the paper's
            push comes before the lift-off of step 4, its "4th single support").
        phase: With ``step``: the fraction of a step period ``walking.step_s`` after that
            step's lift-off; [0, ssp / step_s) is its single support, the rest the double
            support into the next step.
        duration_s: Duration (s), a whole number of ticks.
        body: MuJoCo body the force acts at (its centre of mass); a pendulum strikes the
            robot's surface in front of it.
        pendulum: The rig of ``profile=pendulum``.
    """

    force_n: float = field(
        default=350.0, metadata=allowed(ge=0.0, le=1e5, hint="set the sign with push.direction")
    )
    impulse_ns: float | None = field(default=None, metadata=allowed(ge=0.0, le=1e4))
    profile: str = field(default="rect", metadata=allowed(choices=(*PROFILES, PENDULUM)))
    direction: list[float] = field(
        default_factory=lambda: [-1.0, 0.0, 0.0], metadata=allowed(length=3)
    )
    azimuth_deg: float | None = field(default=None, metadata=allowed(ge=-360.0, le=360.0))
    start_s: float = field(default=7.5, metadata=allowed(ge=0.0))
    step: int | None = field(default=None, metadata=allowed(ge=1, le=200))
    phase: float = field(default=0.0, metadata=allowed(ge=0.0, lt=1.0))
    duration_s: float = field(default=0.1, metadata=allowed(ge=0.0, le=10.0))
    body: str = "base_link"
    pendulum: PendulumConfig = field(default_factory=PendulumConfig)

    @property
    def is_pendulum(self) -> bool:
        """Whether the force comes from the pendulum rig (``profile=pendulum``)."""
        return self.profile == PENDULUM

    @property
    def scene(self) -> tuple[object, ...]:
        """What the push adds to the MuJoCo scene: pushes of equal ``scene`` share one model."""
        return (self.is_pendulum, self.pendulum.rig) if self.is_pendulum else (False,)

    @property
    def acts(self) -> bool:
        """Whether the configured magnitude (a pendulum's drop height) is non-zero."""
        if self.is_pendulum:
            return self.pendulum.drop_height_m > 0.0
        return (self.force_n if self.impulse_ns is None else self.impulse_ns) > 0.0

    def without_magnitude(self) -> PushConfig:
        """The same push with no magnitude: what it is without it (a pendulum stays parked)."""
        if self.is_pendulum:
            return replace(self, pendulum=replace(self.pendulum, drop_height_m=0.0))
        return replace(self, force_n=0.0, impulse_ns=None)


def horizontal_unit_vector(azimuth_deg: float) -> np.ndarray:
    """The unit vector in the horizontal plane at ``azimuth_deg`` from +x towards +y.

    Multiples of 90 deg give the axes exactly (180 deg is [-1, 0, 0], not [-1, 1.2e-16, 0]).
    """
    quarters, rest = divmod(azimuth_deg % 360.0, 90.0)
    if rest == 0.0:
        return np.array(_AXES_OF_QUARTERS[int(quarters)])
    angle_rad = math.radians(azimuth_deg)
    return np.array([math.cos(angle_rad), math.sin(angle_rad), 0.0])


def direction_in_world(push: PushConfig) -> np.ndarray:
    """The push's unit direction in world axes."""
    if push.azimuth_deg is not None:
        return horizontal_unit_vector(push.azimuth_deg)
    direction = np.asarray(push.direction, dtype=float)
    direction = direction / np.abs(direction).max()  # to order 1 first: no overflow in the norm
    return direction / np.linalg.norm(direction)


def onset_s(push: PushConfig, walking: WalkingParams) -> float:
    """The push's onset (s of trial time): ``start_s``, or the phase of a step's cycle."""
    if push.step is None:
        return push.start_s
    lift_off_s = walking.step_start_s(push.step - 1) + walking.dsp_start_s
    return lift_off_s + push.phase * walking.step_s


PAPERS_ONSET_S = 7.5
"""Onset of the paper's pushes (s)."""


def _is_backward(push: PushConfig) -> bool:
    """Whether a push points along -x, the paper's direction, by vector or azimuth."""
    by_vector = push.azimuth_deg is None and list(push.direction) == [-1.0, 0.0, 0.0]
    return by_vector or push.azimuth_deg == 180.0


def is_papers_push(push: PushConfig, onset: float) -> bool:
    """Whether a push is the paper's: 0.1 s, rectangular, by force, along -x at the pelvis.

    Args:
        push: The push.
        onset: Its onset as resolved (s); the paper's is 7.5 s.
    """
    return (
        _is_backward(push)
        and push.profile == "rect"
        and push.impulse_ns is None
        and push.duration_s == 0.1
        and push.body == "base_link"
        and abs(onset - PAPERS_ONSET_S) < 1e-9
    )


PAPERS_PENDULUM = {"mass_kg": 10.2, "drop_height_m": 0.33}
"""The paper's walking experiment (Section V-C): its weight (kg) and drop height (m)."""


def is_papers_pendulum(push: PushConfig, walking: WalkingParams) -> bool:
    """Whether a push is the paper's pendulum: 10.2 kg from 0.33 m, backward, 4th single support."""
    p = push.pendulum
    return (
        push.is_pendulum
        and _is_backward(push)
        and (p.mass_kg, p.drop_height_m) == tuple(PAPERS_PENDULUM.values())
        and push.body == "base_link"
        and push.step == 4
        and push.phase * walking.step_s < walking.ssp_s
    )


def check_push(push: PushConfig, dt_s: float, duration_s: float, walking: WalkingParams) -> None:
    """Relations between push values and the trial: a real direction, whole ticks, inside.

    Raises:
        ConfigError: The first relation that does not hold, naming its key.
    """
    if push.azimuth_deg is None:
        scale = max(abs(v) for v in push.direction)
        if not (scale > 0.0 and math.hypot(*(v / scale for v in push.direction)) > 0.0):
            raise ConfigError(
                "push.direction", f"must be a non-zero vector [x, y, z], got {list(push.direction)}"
            )
    if push.step is not None and push.step > walking.n_steps:
        raise ConfigError(
            "push.step", f"must be a step of the plan, 1 to {walking.n_steps}, got {push.step}"
        )
    if push.is_pendulum:
        _check_pendulum_push(push, dt_s)
    elif push.acts:
        _check_pulse(push, dt_s)
    if push.acts:
        start_s = onset_s(push, walking)
        if start_s >= duration_s:
            key = "push.start_s" if push.step is None else "push.phase"
            raise ConfigError(
                key,
                f"the push starts at {start_s:g} s, after the trial ends "
                f"(sim.duration_s={duration_s})",
            )


def _check_pendulum_push(push: PushConfig, dt_s: float) -> None:
    """A rig the bob can fall from, swung horizontally."""
    check_pendulum(push.pendulum, dt_s)
    direction = direction_in_world(push)
    if math.hypot(direction[0], direction[1]) < 1e-9:
        raise ConfigError(
            "push.direction", "a pendulum swings horizontally: give it an x or y part"
        )


def _check_pulse(push: PushConfig, dt_s: float) -> None:
    """A force pulse that lasts a whole number of ticks, at least one."""
    magnitude = "push.force_n" if push.impulse_ns is None else "push.impulse_ns"
    if push.duration_s <= 0.0:
        raise ConfigError(
            "push.duration_s", f"is 0, so {magnitude} would never act; set one (the paper: 0.1)"
        )
    ticks = push.duration_s / dt_s
    if round(ticks) < 1 or abs(ticks - round(ticks)) >= 1e-6:
        raise ConfigError(
            "push.duration_s",
            f"must be a whole number of ticks of sim.dt_s={dt_s} (at least one), "
            f"got {push.duration_s}",
        )
