"""Step 7 of the tick: the pelvis target and the legs' joint targets by closed-form IK.

The pelvis target is the measured pelvis moved by a kinematic CoM feedback, at a constant
height above the ground ankles, pitched by an integrated IMU pitch feedback. The legs reach the
planned ankles (lifted or lowered by the ZMP controller's height offset, oriented by its foot
pitch and roll) from the hips, on Python floats (3-vectors: a NumPy call each would cost more
than the arithmetic). Over the first ``leg_blend_s`` the targets blend from the initial joints.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from camctl.balance.leg_ik import leg_ik
from camctl.balance.zmp_control import ZmpOutput
from camctl.robot.model import Robot
from camctl.robot.rotations import Matrix3, Vector3, pitch_of, rot_y, rot_y_x
from camctl.sim.sensors import ModelState
from camctl.walking.support_frame import PlanFrame
from camctl.walking.swing import smoothstep

if TYPE_CHECKING:
    from camctl.balance.params import BalanceConfig

PELVIS_PITCH_LIMIT_RAD = math.radians(5.0)
"""Clip of the integrated pelvis pitch target."""


LEG_NAMES = ("HipYaw", "HipRoll", "HipPitch", "Knee", "AnklePitch", "AnkleRoll")
"""The six joints of each leg, hip to ankle (``L_<name>_Joint``, ``R_<name>_Joint``)."""


class LegCommand(NamedTuple):
    """Step 7's output for one tick: the pelvis and ankle targets and the leg joints reaching them.

    Attributes:
        pelvis_in_plan_m: Pelvis target position (x, y, z), plan coordinates (m).
        pelvis_pitch_rad: Pelvis target pitch (rad); its roll and yaw are 0.
        ankles_in_plan_m: Each ankle's target position (left, right; x, y, z), plan coordinates
            (m): the planned ankle raised or lowered by the ZMP controller's ankle lift.
        q_legs_rad: The 12 leg joints' targets (rad), left then right, ``LEG_NAMES`` order (the
            order of ``LegTargets.joints``).
    """

    pelvis_in_plan_m: Vector3
    pelvis_pitch_rad: float
    ankles_in_plan_m: tuple[Vector3, Vector3]
    q_legs_rad: np.ndarray


class LegTargets:
    """The pelvis target and the 12 leg joint targets of each tick.

    Args:
        robot: The loaded robot (leg joints, hip positions in the pelvis frame).
        balance: ``balance``: thigh and shank lengths (m), the CoM feedback gain, the pelvis
            height above the ground ankles (m), the IMU pitch feedback gain (1/s), the blend
            time from the initial joints (s).
        dt_s: Tick.

    Attributes:
        joints: The 12 leg joints' actuator indices (left then right, ``LEG_NAMES`` order).
        ankle_joints: Ankle pitch and roll of each foot (the order of
            ``ZmpOutput.ankle_torque_nm``).
    """

    def __init__(self, robot: Robot, balance: BalanceConfig, dt_s: float) -> None:
        legs = [robot.joints.index([f"{s}_{n}_Joint" for n in LEG_NAMES]) for s in ("L", "R")]
        self.joints = np.concatenate(legs)
        self.ankle_joints = np.array([legs[0][4], legs[0][5], legs[1][4], legs[1][5]])
        m = robot.mj_model
        self.hip_offsets_m = [tuple(m.body(f"{s}_HipRoll_Link").pos.tolist()) for s in ("L", "R")]
        b = balance
        self.thigh_m, self.shank_m = b.thigh_m, b.shank_m
        self.com_feedback_gain = b.com_feedback_gain
        self.pelvis_height_m = b.pelvis_height_m
        self.pitch_gain_per_s = b.pelvis_pitch_gain_per_s
        self.dt_s = dt_s
        self.blend_ticks = max(1, round(b.leg_blend_s / dt_s))
        self.pelvis_pitch_rad = 0.0
        self.q_start_rad = np.zeros(12)
        self.ground_ankle_z_m = 0.0

    def reset(self, q_start_rad: np.ndarray, ground_ankle_z_m: float) -> None:
        """Start from these leg joints (rad) with the ankles at this height (m)."""
        self.q_start_rad = q_start_rad.copy()
        self.ground_ankle_z_m = ground_ankle_z_m
        self.pelvis_pitch_rad = 0.0

    def update(
        self,
        state: ModelState,
        frame: PlanFrame,
        com_ref_in_plan_m: np.ndarray,
        zmp: ZmpOutput,
        tick: int,
        measured_leg: int | None = None,
    ) -> LegCommand:
        """The pelvis and ankle targets and the leg joint targets of this tick.

        Args:
            state: The measured state (world frame).
            frame: This tick's plan frame (offset, measured CoM and planned ankles, plan
                coordinates).
            com_ref_in_plan_m: The preview CoM reference, plan coordinates (x, y).
            zmp: The ZMP controller's output of this tick (CoM shift, ankle lifts, foot angles).
            tick: Ticks since the start.
            measured_leg: A leg (0 left, 1 right) to reach its ankle target from the measured
                pelvis pose instead of the pelvis target: a re-planned swing foot lands where
                it is planned in the world whatever the trunk's tilt.
        """
        pelvis_m, pitch_rad = self._pelvis_target(state, frame, com_ref_in_plan_m, zmp)
        rot_pelvis = rot_y(pitch_rad)
        p_x, p_y, p_z = pelvis_m
        c_p, s_p = rot_pelvis[0][0], rot_pelvis[0][2]
        q_legs: list[float] = []
        ankles: list[Vector3] = []
        for leg, ((o_x, o_y, o_z), (a_x, a_y, a_z), lift, f_pitch, f_roll) in enumerate(
            zip(
                self.hip_offsets_m,
                frame.feet.tolist(),
                zmp.ankle_lift_m.tolist(),
                zmp.foot_pitch_rad.tolist(),
                zmp.foot_roll_rad.tolist(),
                strict=True,
            )
        ):
            ankle = (a_x, a_y, a_z + lift)
            rot_foot = rot_y_x(f_pitch, f_roll)
            if leg == measured_leg:
                hip, rot = measured_hip(state, frame, (o_x, o_y, o_z))
            else:
                hip = (p_x + c_p * o_x + s_p * o_z, p_y + o_y, p_z - s_p * o_x + c_p * o_z)
                rot = rot_pelvis
            q_legs += leg_ik(hip, rot, ankle, rot_foot, self.thigh_m, self.shank_m)
            ankles.append(ankle)
        blend = smoothstep(min(1.0, tick / self.blend_ticks))
        q_start = self.q_start_rad
        q_legs_rad = q_start + blend * (np.array(q_legs) - q_start)
        return LegCommand(pelvis_m, pitch_rad, (ankles[0], ankles[1]), q_legs_rad)

    def _pelvis_target(
        self,
        state: ModelState,
        frame: PlanFrame,
        com_ref_in_plan_m: np.ndarray,
        zmp: ZmpOutput,
    ) -> tuple[Vector3, float]:
        """The pelvis target position (plan coordinates, m) and pitch (rad).

        The pitch integrates the IMU pitch feedback, clipped to +-5 deg.
        """
        pitch_meas = pitch_of(state.base_rot_in_world)
        pitch = self.pelvis_pitch_rad + self.dt_s * self.pitch_gain_per_s * (-pitch_meas)
        pitch = min(max(pitch, -PELVIS_PITCH_LIMIT_RAD), PELVIS_PITCH_LIMIT_RAD)
        self.pelvis_pitch_rad = pitch
        pelvis_xy = (
            state.base_pos_in_world_m[:2]
            - frame.offset_m
            + self.com_feedback_gain * (com_ref_in_plan_m - zmp.com_shift_m - frame.com)
        )
        p_x, p_y = pelvis_xy.tolist()
        return (p_x, p_y, self.ground_ankle_z_m + self.pelvis_height_m), pitch


def measured_hip(
    state: ModelState, frame: PlanFrame, hip_offset_m: Vector3
) -> tuple[Vector3, Matrix3]:
    """A hip joint's centre (plan coordinates, m) and the pelvis rotation, as measured."""
    rot = state.base_rot_in_world
    hip = state.base_pos_in_world_m + rot @ np.asarray(hip_offset_m)
    hip[:2] -= frame.offset_m
    r = rot.tolist()
    return (hip[0], hip[1], hip[2]), ((*r[0],), (*r[1],), (*r[2],))  # type: ignore[return-value]
