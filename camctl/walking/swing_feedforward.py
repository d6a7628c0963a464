"""Feed-forward for a re-planned swing leg: its joint velocities and its inertia's torques.

A re-targeted swing moves much faster than a planned one. With only the joint PD the foot lags
while the path accelerates and overshoots while it brakes (about 3 cm at hqp_cam_step's 400 N
steps): the PD's error is what drives the leg's inertia. Two feed-forward terms take that over:

- velocity targets, the rate of the leg's IK targets between ticks;
- torques M_leg(q) qdd, the leg's joint-space inertia (its 6 x 6 block of the mass matrix, which
  depends on the leg's own joints alone) times the joint accelerations along the planned ankle
  path. Those come from the IK at the previous, this and the next tick's planned ankle, all
  from this tick's measured hip: a central second difference of a smooth path, free of the
  measured pelvis's tick-to-tick jitter.

Every other tick and leg keeps zero, and so does the velocity of a re-planned swing's first
tick: its IK switches from the target pelvis to the measured one (``LegTargets.update``'s
``measured_leg``), and that difference is no rate.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from camctl.balance.leg_ik import leg_ik
from camctl.balance.leg_targets import LegTargets, measured_hip
from camctl.robot.model import Robot
from camctl.robot.rotations import rot_y_x
from camctl.sim.pd import JointCommand
from camctl.sim.sensors import ModelState
from camctl.walking.support_frame import PlanFrame

if TYPE_CHECKING:
    from camctl.balance.zmp_control import ZmpOutput


class LegInertia:
    """A leg's joint-space inertia: its block of the mass matrix, from Pinocchio's CRBA.

    The block of a leg's joints depends only on those joints (the leg is its own subtree), so
    the rest of the configuration stays neutral. The feed-forward it gives is M_leg qdd alone:
    the leg's coupling with the moving base and its Coriolis terms are left to the PD.

    Args:
        model: The controller's Pinocchio model (free-flyer root).
        pin_q: Each leg joint's index in Pinocchio's q (``LegTargets.joints`` order, 12).
        pin_v: Each leg joint's index in Pinocchio's v (the same order).
    """

    def __init__(self, model: pin.Model, pin_q: np.ndarray, pin_v: np.ndarray) -> None:
        self.model = model
        self.data = model.createData()
        self.configuration = pin.neutral(model)
        self.pin_q, self.pin_v = pin_q, pin_v

    def matrix(self, leg: int, q_leg_rad: np.ndarray) -> np.ndarray:
        """The 6 x 6 inertia (kg m^2) of leg 0 (left) or 1 (right) at its joints (rad)."""
        rows = slice(6 * leg, 6 * leg + 6)
        self.configuration[self.pin_q[rows]] = q_leg_rad
        mass = pin.crba(self.model, self.data, self.configuration)
        v = self.pin_v[rows]  # ascending: the block's upper triangle is the matrix's
        block = np.triu(mass[np.ix_(v, v)])  # CRBA fills at least the upper triangle
        return block + np.triu(block, 1).T


def path_acceleration_rad_s2(
    legs: LegTargets,
    state: ModelState,
    frame: PlanFrame,
    zmp: ZmpOutput,
    leg: int,
    path_in_plan_m: np.ndarray,
    dt_s: float,
) -> np.ndarray:
    """The leg's joint accelerations (rad/s^2) along its planned ankle path.

    Args:
        legs: The leg IK's geometry.
        state: The measured state: the hip is where it is measured, for all three IK calls.
        frame: This tick's plan frame.
        zmp: The ZMP controller's output (this tick's ankle lift and foot angles).
        leg: 0 left, 1 right.
        path_in_plan_m: The planned ankle at the previous, this and the next tick, (3, 3),
            plan coordinates (m).
        dt_s: The tick (s).
    """
    hip, rot = measured_hip(state, frame, legs.hip_offsets_m[leg])
    foot = rot_y_x(float(zmp.foot_pitch_rad[leg]), float(zmp.foot_roll_rad[leg]))
    lift = float(zmp.ankle_lift_m[leg])
    q = [
        np.array(leg_ik(hip, rot, (x, y, z + lift), foot, legs.thigh_m, legs.shank_m))
        for x, y, z in path_in_plan_m.tolist()
    ]
    return (q[2] - 2.0 * q[1] + q[0]) / (dt_s * dt_s)


class SwingFeedforward:
    """A re-planned swing leg's velocity targets and inertial torques, each tick.

    Args:
        legs: The leg targets (their joints, in actuator order, and the IK's geometry).
        robot: The robot: its Pinocchio model gives the legs' inertia.
        dt_s: The tick (s).
    """

    def __init__(self, legs: LegTargets, robot: Robot, dt_s: float) -> None:
        self.legs = legs
        jm = robot.joints
        self.inertia = LegInertia(robot.pin_model, jm.pin_q[legs.joints], jm.pin_v[legs.joints])
        self.dt_s = dt_s
        self._q_prev_rad: np.ndarray | None = None
        self._swing: int | None = None

    def apply(
        self,
        swing: int | None,
        q_legs_rad: np.ndarray,
        state: ModelState,
        frame: PlanFrame,
        zmp: ZmpOutput,
        feet_in_plan_m: np.ndarray,
        command: JointCommand,
    ) -> None:
        """Write this tick's leg feed-forward into the joint command (actuator order).

        Args:
            swing: The re-planned swing leg (0 left, 1 right) this tick, or None.
            q_legs_rad: This tick's 12 leg joint targets (rad).
            state: The measured state.
            frame: This tick's plan frame.
            zmp: This tick's ZMP controller output.
            feet_in_plan_m: The planned ankles of every tick, (ticks, 2, 3), plan coordinates (m).
            command: The merged joint command: its leg velocity targets are rewritten, and
                the swing leg's torques get its inertia's.
        """
        joints = self.legs.joints
        command.qd_des_rad_s[joints] = 0.0
        if swing is not None:
            leg = slice(6 * swing, 6 * swing + 6)
            if swing == self._swing and self._q_prev_rad is not None:
                rate = (q_legs_rad[leg] - self._q_prev_rad[leg]) / self.dt_s
                command.qd_des_rad_s[joints[leg]] = rate
            k = min(max(frame.k, 1), len(feet_in_plan_m) - 2)
            path = feet_in_plan_m[k - 1 : k + 2, swing]
            qdd = path_acceleration_rad_s2(self.legs, state, frame, zmp, swing, path, self.dt_s)
            inertia = self.inertia.matrix(swing, state.q_rad[joints[leg]])
            command.tau_ff_nm[joints[leg]] += inertia @ qdd
        self._swing = swing
        self._q_prev_rad = q_legs_rad.copy()
