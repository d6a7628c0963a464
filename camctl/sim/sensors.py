"""Everything the controllers read each tick, from one Pinocchio pass and MuJoCo's sensors.

Foot wrenches come from MuJoCo's force/torque sensors at ``LF_FT``/``RF_FT``. MuJoCo reports the
force and torque that the sensor's body (the foot) receives from its parent (the leg), in the site
frame, so in stance ``F_z`` is negative. The ground reaction seen at the sensor is its negative.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np
import pinocchio as pin

from camctl.robot.model import Robot
from camctl.robot.state import StateConverter

GRAVITY_MPS2 = 9.80665
CONTACT_FORCE_MIN_N = 5.0
"""A foot with less vertical ground reaction than this does not enter the measured ZMP."""


def _zeros(*shape: int) -> np.ndarray:
    return np.zeros(shape)


@dataclass(slots=True)
class RobotState:
    """The measured state of one tick. Arrays are overwritten in place every tick.

    World frame: z up, origin on the floor. Foot index 0 is left, 1 right.

    Attributes:
        t_s: Simulation time.
        q_rad: Actuated joint positions (actuator order).
        qd_rad_s: Actuated joint velocities.
        base_pos_in_world_m: Pelvis origin.
        base_rot_in_world: Pelvis orientation (3x3).
        com_in_world_m: Centre of mass.
        com_vel_in_world_m_s: Centre-of-mass velocity (true floating-base velocity).
        cp_in_world_m: Capture point xi = c + c_dot / omega (x, y).
        cam_in_world_nms: Centroidal angular momentum about the CoM, world axes.
        grf_at_ft_n: Ground reaction force seen at each F/T sensor, sensor frame (2x3).
        grm_at_ft_nm: Ground reaction moment about each F/T sensor, sensor frame (2x3).
        fz_n: Vertical ground reaction per foot, world z, positive up.
        cop_in_world_m: Centre of pressure per foot on its sole plane (2x3).
        zmp_in_world_m: Measured ZMP, the fz-weighted mean of the feet's CoPs (NaN in flight).
        sole_pos_in_world_m: Sole frame origin (ankle projected on the sole) per foot (2x3).
        sole_rot_in_world: Sole frame orientation per foot (2x3x3).
    """

    t_s: float = 0.0
    q_rad: np.ndarray = field(default_factory=lambda: _zeros(0))
    qd_rad_s: np.ndarray = field(default_factory=lambda: _zeros(0))
    base_pos_in_world_m: np.ndarray = field(default_factory=lambda: _zeros(3))
    base_rot_in_world: np.ndarray = field(default_factory=lambda: np.eye(3))
    com_in_world_m: np.ndarray = field(default_factory=lambda: _zeros(3))
    com_vel_in_world_m_s: np.ndarray = field(default_factory=lambda: _zeros(3))
    cp_in_world_m: np.ndarray = field(default_factory=lambda: _zeros(2))
    cam_in_world_nms: np.ndarray = field(default_factory=lambda: _zeros(3))
    grf_at_ft_n: np.ndarray = field(default_factory=lambda: _zeros(2, 3))
    grm_at_ft_nm: np.ndarray = field(default_factory=lambda: _zeros(2, 3))
    fz_n: np.ndarray = field(default_factory=lambda: _zeros(2))
    cop_in_world_m: np.ndarray = field(default_factory=lambda: _zeros(2, 3))
    zmp_in_world_m: np.ndarray = field(default_factory=lambda: _zeros(3))
    sole_pos_in_world_m: np.ndarray = field(default_factory=lambda: _zeros(2, 3))
    sole_rot_in_world: np.ndarray = field(default_factory=lambda: np.tile(np.eye(3), (2, 1, 1)))


class Sensors:
    """Fill a ``RobotState`` from MuJoCo data with one Pinocchio pass per tick.

    The Pinocchio pass (``ccrba`` plus frame placements) leaves the centroidal momentum matrix in
    ``pin_data.Ag`` for the CAM controllers.

    Args:
        robot: The loaded robot.
        omega_rad_s: LIPM natural frequency used for the capture point.
    """

    def __init__(self, robot: Robot, omega_rad_s: float) -> None:
        self.robot = robot
        self.omega_rad_s = omega_rad_s
        self.pin_data = robot.pin_model.createData()
        self.converter = StateConverter(robot.joints, robot.mj_model.nq, robot.mj_model.nv)
        n = robot.joints.n
        self.state = RobotState(q_rad=np.zeros(n), qd_rad_s=np.zeros(n))
        m = robot.mj_model
        # Height of each F/T site above its sole plane, in the foot frame (m).
        self._cop_in_site = np.zeros(3)
        self.ft_height_m = np.array(
            [
                m.site_pos[ft][2] - m.site_pos[sole][2]
                for ft, sole in zip(robot.ft_sites, robot.sole_sites, strict=True)
            ]
        )

    def read(self, data: mujoco.MjData) -> RobotState:
        """Update and return the state (the same object every call)."""
        robot, s = self.robot, self.state
        jm = robot.joints
        s.t_s = float(data.time)
        s.q_rad[:] = data.qpos[jm.mj_qpos]
        s.qd_rad_s[:] = data.qvel[jm.mj_dof]
        s.base_pos_in_world_m[:] = data.qpos[0:3]

        q, v = self.converter.to_pinocchio(data.qpos, data.qvel)
        pm, pd = robot.pin_model, self.pin_data
        pin.ccrba(pm, pd, q, v)
        pin.updateFramePlacements(pm, pd)
        s.base_rot_in_world[:] = pd.oMi[1].rotation
        s.com_in_world_m[:] = pd.com[0]
        s.com_vel_in_world_m_s[:] = pd.hg.linear / robot.mass_kg
        s.cam_in_world_nms[:] = pd.hg.angular
        s.cp_in_world_m[:] = s.com_in_world_m[:2] + s.com_vel_in_world_m_s[:2] / self.omega_rad_s
        for foot, frame in enumerate(robot.sole_frames):
            placement = pd.oMf[frame]
            s.sole_pos_in_world_m[foot] = placement.translation
            s.sole_rot_in_world[foot] = placement.rotation
        self._read_feet(data)
        return s

    def _read_feet(self, data: mujoco.MjData) -> None:
        """Foot wrenches, per-foot CoP and measured ZMP from the F/T sensors."""
        robot, s = self.robot, self.state
        sd = data.sensordata
        for foot in range(2):
            fa, ta = robot.ft_force_adr[foot], robot.ft_torque_adr[foot]
            f = s.grf_at_ft_n[foot]
            mo = s.grm_at_ft_nm[foot]
            np.negative(sd[fa : fa + 3], out=f)
            np.negative(sd[ta : ta + 3], out=mo)
            site = robot.ft_sites[foot]
            rot = data.site_xmat[site].reshape(3, 3)
            s.fz_n[foot] = rot[2] @ f
            d = self.ft_height_m[foot]
            cop = self._cop_in_site
            if f[2] > CONTACT_FORCE_MIN_N:
                cop[0] = -(mo[1] + d * f[0]) / f[2]
                cop[1] = (mo[0] - d * f[1]) / f[2]
            else:
                cop[0:2] = 0.0
            cop[2] = -d
            s.cop_in_world_m[foot] = data.site_xpos[site] + rot @ cop
        weights = np.where(s.fz_n > CONTACT_FORCE_MIN_N, s.fz_n, 0.0)
        total = weights.sum()
        if total > 0.0:
            s.zmp_in_world_m[:] = weights @ s.cop_in_world_m / total
        else:
            s.zmp_in_world_m[:] = np.nan
