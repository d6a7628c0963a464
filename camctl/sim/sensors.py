"""The one computed state of a tick (``ModelState``), from one Pinocchio pass and MuJoCo's sensors.

Foot wrenches come from MuJoCo's force/torque sensors at ``LF_FT``/``RF_FT``. MuJoCo reports the
force and torque that the sensor's body (the foot) receives from its parent (the leg), in the site
frame, so in stance ``F_z`` is negative. The ground reaction seen at the sensor is its negative.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import Any

import mujoco
import numpy as np
import pinocchio as pin

from camctl.robot.model import Robot
from camctl.robot.rotations import point_in_world
from camctl.robot.state import StateConverter
from camctl.sensing.measured import Readings

GRAVITY_MPS2 = 9.80665
_WORLD_ALIGNED = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
CONTACT_FORCE_MIN_N = 5.0
"""A foot with less vertical ground reaction than this does not enter the measured ZMP."""


def _zeros(*shape: int) -> np.ndarray:
    return np.zeros(shape)


def lipm_omega_rad_s(com_z_m: float, sole_z_m: np.ndarray, ankle_height_m: float) -> float:
    """LIPM natural frequency sqrt(g / z), z the CoM height above the mean ankle height (rad/s)."""
    ankle_z_m = float(np.mean(sole_z_m)) + ankle_height_m
    return math.sqrt(GRAVITY_MPS2 / (com_z_m - ankle_z_m))


@dataclass(slots=True)
class ModelState:
    """Everything the blocks of a tick read: measured state, centroidal quantities, feet.

    Built by ``Sensors`` once per tick and handed to every block. ``Sensors`` owns it: its
    arrays are read-only views of buffers that only ``Sensors`` writes, overwritten in place
    every tick (a block that writes into one gets a ``ValueError``).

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
        moment_at_sole_nm: Ground-reaction moment about each foot's sole point (the F/T site
            projected on the sole), F/T-sensor axes, [m_x, m_y] per foot (2x2).
        moment_at_ft_nm: Ground-reaction moment about each F/T site (the raw sensor moment,
            negated), F/T-sensor axes, [m_x, m_y] per foot (2x2).
        fz_n: Vertical ground reaction per foot, world z, positive up.
        cop_in_world_m: Centre of pressure per foot on its sole plane (2x3).
        zmp_in_world_m: Measured ZMP, the fz-weighted mean of the feet's CoPs (NaN in flight).
        sole_pos_in_world_m: Sole frame origin (ankle projected on the sole) per foot (2x3).
        cmm: Centroidal momentum matrix A_g (6 x nv, Pinocchio's v order): [linear (N s per
            unit of v); angular about the CoM (N m s per unit of v)], world axes.
        sole_jacobian_in_world: Each sole frame's Jacobian (2 x 6 x nv), LOCAL_WORLD_ALIGNED:
            the sole's linear (m/s) and angular (rad/s) velocity in world axes per unit of v.
        lipm_omega_rad_s: LIPM natural frequency of the trial, fixed from its initial state
            (``lipm_omega_rad_s``); the capture point uses it.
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
    moment_at_sole_nm: np.ndarray = field(default_factory=lambda: _zeros(2, 2))
    moment_at_ft_nm: np.ndarray = field(default_factory=lambda: _zeros(2, 2))
    fz_n: np.ndarray = field(default_factory=lambda: _zeros(2))
    cop_in_world_m: np.ndarray = field(default_factory=lambda: _zeros(2, 3))
    zmp_in_world_m: np.ndarray = field(default_factory=lambda: _zeros(3))
    sole_pos_in_world_m: np.ndarray = field(default_factory=lambda: _zeros(2, 3))
    cmm: np.ndarray = field(default_factory=lambda: _zeros(6, 0))
    sole_jacobian_in_world: np.ndarray = field(default_factory=lambda: _zeros(2, 6, 0))
    lipm_omega_rad_s: float = math.nan


def read_only_views(state: ModelState) -> ModelState:
    """A ``ModelState`` whose arrays are read-only views of ``state``'s, its floats copied."""
    values: dict[str, Any] = {}
    for f in fields(state):
        value = getattr(state, f.name)
        if isinstance(value, np.ndarray):
            value = value.view()
            value.flags.writeable = False
        values[f.name] = value
    return ModelState(**values)


class Sensors:
    """Fill the ``ModelState`` from MuJoCo data with one Pinocchio pass per tick.

    The Pinocchio pass is ``ccrba`` (CoM, centroidal momentum and its matrix, the joint
    placements), the two sole frames' placements and, from the same placements, the joint
    Jacobians for the two sole Jacobians. The few-element quantities (feet, CoP, ZMP, CP) are
    computed on Python floats: on 2- and 3-vectors that is several times cheaper than a NumPy
    call per operation.

    ``state`` is what the blocks read: its arrays are read-only views of ``_buffers``, the
    arrays ``read`` writes. A copy of the sensors (``copy.deepcopy``, pickle) makes its views
    again on its own buffers.

    Args:
        robot: The loaded robot.
        initial: MuJoCo data at the trial's start; fixes the LIPM omega of the capture point.
    """

    def __init__(self, robot: Robot, initial: mujoco.MjData | Readings) -> None:
        self.robot = robot
        self._pin_data = robot.pin_model.createData()
        self.converter = StateConverter(robot.joints, robot.pin_model.nq, robot.pin_model.nv)
        jm, nv = robot.joints, robot.pin_model.nv
        self._buffers = ModelState(
            q_rad=np.zeros(jm.n),
            qd_rad_s=np.zeros(jm.n),
            cmm=np.zeros((6, nv)),
            sole_jacobian_in_world=np.zeros((2, 6, nv)),
        )
        self.state = read_only_views(self._buffers)
        """This tick's state, read-only; its floats are set on it, its arrays in ``_buffers``."""
        m = robot.mj_model
        # Height of each F/T site above its sole plane, in the foot frame (m).
        self.ft_height_m = np.array(
            [
                m.site_pos[ft][2] - m.site_pos[sole][2]
                for ft, sole in zip(robot.ft_sites, robot.sole_sites, strict=True)
            ]
        )
        self._feet = [
            (foot, robot.ft_sites[foot], robot.ft_force_adr[foot], robot.ft_torque_adr[foot], d)
            for foot, d in enumerate(self.ft_height_m.tolist())
        ]
        first = self.read(initial)
        self.state.lipm_omega_rad_s = lipm_omega_rad_s(
            first.com_in_world_m[2], first.sole_pos_in_world_m[:, 2], robot.ankle_height_m
        )
        self.read(initial)

    def __setstate__(self, copied: dict[str, Any]) -> None:
        """Restore a copy (``copy.deepcopy``, pickle) with the views made on its own buffers."""
        self.__dict__.update(copied)
        floats = self.state  # its arrays were copied as arrays: they no longer follow the buffers
        self.state = read_only_views(self._buffers)
        self.state.t_s, self.state.lipm_omega_rad_s = floats.t_s, floats.lipm_omega_rad_s

    def read(self, data: mujoco.MjData | Readings) -> ModelState:
        """Update and return the state (the same object every call)."""
        robot, s = self.robot, self._buffers
        self.state.t_s = data.time
        qpos = data.qpos
        converter = self.converter
        s.q_rad[:] = qpos[converter.mj_qpos]
        s.qd_rad_s[:] = data.qvel[converter.mj_dof]
        s.base_pos_in_world_m[:] = qpos[0:3]

        q, v = converter.to_pinocchio(qpos, data.qvel)
        pm, pd = robot.pin_model, self._pin_data
        pin.ccrba(pm, pd, q, v)
        s.cmm[:] = pd.Ag
        s.base_rot_in_world[:] = converter.base_rot_in_world
        com = pd.com[0]
        s.com_in_world_m[:] = com
        hg = pd.hg
        vel = s.com_vel_in_world_m_s
        np.multiply(hg.linear, 1.0 / robot.mass_kg, out=vel)
        s.cam_in_world_nms[:] = hg.angular
        s.cp_in_world_m[:] = com[:2] + vel[:2] / self.state.lipm_omega_rad_s
        pin.computeJointJacobians(pm, pd)  # from the placements ccrba computed
        for foot, frame in enumerate(robot.sole_frames):  # only the two frames read, not all
            s.sole_pos_in_world_m[foot] = pin.updateFramePlacement(pm, pd, frame).translation
            s.sole_jacobian_in_world[foot] = pin.getFrameJacobian(pm, pd, frame, _WORLD_ALIGNED)
        self._read_feet(data)
        return self.state

    def _read_feet(self, data: mujoco.MjData | Readings) -> None:
        """Foot moments, vertical forces, per-foot CoP and the measured ZMP from the F/T sensors.

        The sensors report the wrench the foot receives from the leg; the ground reaction at
        the sensor is its negative. With f, m that reaction in the site frame and d the site's
        height above the sole, the moment about the sole point is (m_x - d f_y, m_y + d f_x) and
        the CoP in the site frame is (-(m_y + d f_x) / f_z, (m_x - d f_y) / f_z, -d).
        """
        s = self._buffers
        sd = data.sensordata.tolist()
        xmat, xpos = data.site_xmat, data.site_xpos
        moment, moment_ft = s.moment_at_sole_nm, s.moment_at_ft_nm
        fz_w, cop_w = s.fz_n, s.cop_in_world_m
        total = zx = zy = zz = 0.0
        for foot, site, fa, ta, d in self._feet:
            fx, fy, fz = -sd[fa], -sd[fa + 1], -sd[fa + 2]
            m_x_ft, m_y_ft = -sd[ta], -sd[ta + 1]
            m_x = m_x_ft - d * fy
            m_y = m_y_ft + d * fx
            moment[foot] = (m_x, m_y)
            moment_ft[foot] = (m_x_ft, m_y_ft)
            r = xmat[site].tolist()
            fz_world = r[6] * fx + r[7] * fy + r[8] * fz
            fz_w[foot] = fz_world
            if fz > CONTACT_FORCE_MIN_N:
                cx, cy = -m_y / fz, m_x / fz
            else:
                cx = cy = 0.0
            x, y, z = point_in_world(r, xpos[site].tolist(), (cx, cy, -d))
            cop_w[foot] = (x, y, z)
            if fz_world > CONTACT_FORCE_MIN_N:
                total += fz_world
                zx += fz_world * x
                zy += fz_world * y
                zz += fz_world * z
        if total > 0.0:
            s.zmp_in_world_m[:] = (zx / total, zy / total, zz / total)
        else:
            s.zmp_in_world_m[:] = np.nan
