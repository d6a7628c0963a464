"""``sensing.*``: noise, bias and latency between the simulated robot and its controller."""

from __future__ import annotations

from dataclasses import dataclass, field, fields

from camctl.validation import allowed

JOINT_VELOCITIES = ("simulator", "difference")
"""``simulator``: the joint velocities MuJoCo integrates (the authors' simulation).
``difference``: the encoder positions' backward difference, low-passed
(``joint_velocity_cutoff_hz``)."""


@dataclass(frozen=True, slots=True)
class ChannelNoise:
    """The error of one sensor channel, the same for each of its axes (the channel's unit).

    Attributes:
        noise: Standard deviation of the Gaussian white noise added at every tick.
        bias: Standard deviation of the constant bias, drawn once per trial.
    """

    noise: float = field(default=0.0, metadata=allowed(ge=0.0, le=1e4))
    bias: float = field(default=0.0, metadata=allowed(ge=0.0, le=1e4))

    @property
    def zero(self) -> bool:
        """Whether the channel is exact."""
        return self.noise == 0.0 and self.bias == 0.0


@dataclass(frozen=True, slots=True)
class SensingConfig:
    """What the controller measures of the robot, and when its torques act.

    The draws come from a generator seeded by ``sim.seed``: a trial's noise is a function of
    its seed alone. The judge, the fall detector and the time series read the simulator's
    exact state; only the controller sees the measurement.

    Attributes:
        delay_ticks: Sensor-to-actuator latency: the torque computed from the measurement of
            tick t acts from tick t + k (ticks; 0: the same tick, as the authors ran it).
        imu_orientation_rad: The pelvis IMU's orientation error, a rotation vector in the
            pelvis frame (rad per axis).
        imu_angular_velocity_rad_s: The pelvis IMU's angular velocity error, pelvis axes.
        encoder_position_rad: Every joint encoder's position error.
        joint_velocity: How the joint velocities are measured, one of ``JOINT_VELOCITIES``.
        joint_velocity_cutoff_hz: The low-pass of a ``difference`` velocity.
        ft_force_n: Each foot F/T sensor's force error, per axis.
        ft_moment_nm: Each foot F/T sensor's moment error, per axis.
    """

    delay_ticks: int = field(default=0, metadata=allowed(ge=0, le=200))
    imu_orientation_rad: ChannelNoise = field(default_factory=ChannelNoise)
    imu_angular_velocity_rad_s: ChannelNoise = field(default_factory=ChannelNoise)
    encoder_position_rad: ChannelNoise = field(default_factory=ChannelNoise)
    joint_velocity: str = field(default="simulator", metadata=allowed(choices=JOINT_VELOCITIES))
    joint_velocity_cutoff_hz: float = field(default=100.0, metadata=allowed(gt=0.0, le=1e4))
    ft_force_n: ChannelNoise = field(default_factory=ChannelNoise)
    ft_moment_nm: ChannelNoise = field(default_factory=ChannelNoise)

    @property
    def exact(self) -> bool:
        """Whether the controller reads the simulator's state (the latency aside).

        No channel has noise or bias, and the joint velocities are the simulator's.
        """
        channels = [getattr(self, f.name) for f in fields(self)]
        noisy = [c for c in channels if isinstance(c, ChannelNoise) and not c.zero]
        return not noisy and self.joint_velocity == "simulator"
