"""The readings the controller gets: the simulator's, with each sensor's noise and bias.

A ``Measurement`` turns MuJoCo data into readings with the shape ``Sensors.read`` takes
(``camctl.sim.sensors.Readings``): the pelvis IMU (the free joint's orientation and angular
velocity), the joint encoders (positions; velocities from MuJoCo or differentiated) and the
two foot F/T sensors (``sensordata``). The pelvis position and linear velocity stay the
simulator's: the authors' simulation read them from the free joint (their "sim-virtual"
option), and camctl has no estimator of them.

The errors of one tick are one vector, laid out [IMU orientation (3), IMU angular velocity
(3), encoders (n), left F/T force (3), left moment (3), right force (3), right moment (3)]:
bias + noise * z, z a standard normal draw of the trial's generator, the bias drawn from it
once at the start. A trial's errors are so a function of its seed alone.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from camctl.balance.filters import LowPass
from camctl.robot.model import Robot
from camctl.sensing.params import ChannelNoise, SensingConfig


@dataclass(slots=True)
class Readings:
    """One tick's sensor readings in MuJoCo's layout.

    They are the fields of ``mujoco.MjData`` that ``Sensors.read`` reads, so it reads either.
    """

    time: float
    qpos: np.ndarray
    qvel: np.ndarray
    sensordata: np.ndarray
    site_xmat: np.ndarray
    site_xpos: np.ndarray


def _layout(cfg: SensingConfig, n_joints: int) -> list[tuple[ChannelNoise, int]]:
    """The channels of the error vector, in order, each with its number of axes."""
    return [
        (cfg.imu_orientation_rad, 3),
        (cfg.imu_angular_velocity_rad_s, 3),
        (cfg.encoder_position_rad, n_joints),
        *[(c, 3) for _ in range(2) for c in (cfg.ft_force_n, cfg.ft_moment_nm)],
    ]


class Measurement:
    """The controller's readings of MuJoCo data, tick by tick.

    Args:
        cfg: ``sensing.*``.
        seed: The trial's seed (``sim.seed``).
        robot: The loaded robot (its joint and sensor addresses).
        dt_s: Tick (s), for a differentiated joint velocity.
        initial: MuJoCo data at the trial's start, measured once here: the controller's first
            reading (the pose it holds, the difference's first sample).
    """

    def __init__(
        self, cfg: SensingConfig, seed: int, robot: Robot, dt_s: float, initial: mujoco.MjData
    ) -> None:
        self._rng = np.random.default_rng(seed)
        layout = _layout(cfg, robot.joints.n)
        self._noise = np.concatenate([np.full(n, c.noise) for c, n in layout])
        self._bias = np.concatenate([np.full(n, c.bias) for c, n in layout])
        self._bias *= self._rng.standard_normal(self._bias.size)
        self._qpos_adr = np.asarray(robot.joints.mj_qpos)
        self._dof_adr = np.asarray(robot.joints.mj_dof)
        self._ft_adr = np.concatenate(
            [
                np.arange(a, a + 3)
                for f, t in zip(robot.ft_force_adr, robot.ft_torque_adr, strict=True)
                for a in (f, t)
            ]
        )
        self._differentiate = cfg.joint_velocity == "difference"
        self._dt_s = dt_s
        self._velocity = LowPass(cfg.joint_velocity_cutoff_hz, dt_s, np.zeros(robot.joints.n))
        self.readings = Readings(
            0.0,
            initial.qpos.copy(),
            initial.qvel.copy(),
            initial.sensordata.copy(),
            initial.site_xmat,
            initial.site_xpos,
        )
        self._q_prev_rad: np.ndarray | None = None
        self.read(initial)  # the first measurement: the start's pose as the controller sees it

    def read(self, data: mujoco.MjData) -> Readings:
        """This tick's readings of ``data`` (the same object every call, overwritten)."""
        r, n = self.readings, len(self._qpos_adr)
        error = self._bias + self._noise * self._rng.standard_normal(self._bias.size)
        r.time, r.site_xmat, r.site_xpos = data.time, data.site_xmat, data.site_xpos
        r.qpos[:] = data.qpos
        r.qvel[:] = data.qvel
        r.sensordata[:] = data.sensordata
        mujoco.mju_quatIntegrate(r.qpos[3:7], error[0:3], 1.0)  # q (x) exp(e): pelvis frame
        r.qvel[3:6] += error[3:6]
        r.qpos[self._qpos_adr] += error[6 : 6 + n]
        r.sensordata[self._ft_adr] += error[6 + n :]
        if self._differentiate:
            q_rad = r.qpos[self._qpos_adr]
            previous = q_rad if self._q_prev_rad is None else self._q_prev_rad
            r.qvel[self._dof_adr] = self._velocity.update((q_rad - previous) / self._dt_s)
            self._q_prev_rad = q_rad
        return r
