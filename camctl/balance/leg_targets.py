"""Step 7 of the tick: the pelvis target and the legs' joint targets by closed-form IK.

The pelvis target is the measured pelvis moved by a kinematic CoM feedback, at a constant
height above the ground ankles, pitched by an integrated IMU pitch feedback. The legs reach the
planned ankles (lifted or lowered by the ZMP controller's height offset, oriented by its foot
pitch and roll) from the hips, on Python floats (3-vectors: a NumPy call each would cost more
than the arithmetic). Over the first ``leg_blend_s`` the targets blend from the initial joints.
"""

from __future__ import annotations

import math

import numpy as np

from camctl.balance.leg_ik import leg_ik
from camctl.balance.zmp_control import ZmpController
from camctl.sim.sensors import ModelState
from camctl.walking.swing import smoothstep

PELVIS_PITCH_LIMIT_RAD = math.radians(5.0)
"""Clip of the integrated pelvis pitch target."""


class LegTargets:
    """The pelvis target and the 12 leg joint targets of each tick.

    Args:
        hip_offsets_m: Each hip's position in the pelvis frame (left, right), (m).
        thigh_m: Hip-to-knee length.
        shank_m: Knee-to-ankle length.
        com_feedback_gain: Pelvis target = measured pelvis + gain (c_ref - shift - c).
        pelvis_height_m: Pelvis height above the ground ankles.
        pelvis_pitch_gain_per_s: IMU pitch feedback of the pelvis target (1/s).
        dt_s: Tick.
        blend_ticks: Ticks over which the targets blend from the initial joints.
    """

    def __init__(
        self,
        hip_offsets_m: list[tuple[float, float, float]],
        thigh_m: float,
        shank_m: float,
        com_feedback_gain: float,
        pelvis_height_m: float,
        pelvis_pitch_gain_per_s: float,
        dt_s: float,
        blend_ticks: int,
    ) -> None:
        self.hip_offsets_m = hip_offsets_m
        self.thigh_m, self.shank_m = thigh_m, shank_m
        self.com_feedback_gain = com_feedback_gain
        self.pelvis_height_m = pelvis_height_m
        self.pitch_gain_per_s = pelvis_pitch_gain_per_s
        self.dt_s = dt_s
        self.blend_ticks = blend_ticks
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
        offset_m: np.ndarray,
        com_in_plan_m: np.ndarray,
        com_ref_in_plan_m: np.ndarray,
        feet_in_plan_m: np.ndarray,
        zmp: ZmpController,
        tick: int,
    ) -> np.ndarray:
        """The leg joint targets (rad, left then right, LEG_NAMES order) of this tick.

        Args:
            state: The measured state (world frame).
            offset_m: Plan coordinates -> world (x, y).
            com_in_plan_m: The measured CoM, plan coordinates (x, y).
            com_ref_in_plan_m: The preview CoM reference, plan coordinates (x, y).
            feet_in_plan_m: The planned ankles, plan coordinates (2 x 3).
            zmp: The ZMP controller of this tick (CoM shift, ankle height offset, foot angles).
            tick: Ticks since the start.
        """
        rot_base = state.base_rot_in_world
        pitch_meas = math.atan2(-rot_base[2, 0], rot_base[2, 2])
        pitch = self.pelvis_pitch_rad + self.dt_s * self.pitch_gain_per_s * (-pitch_meas)
        pitch = min(max(pitch, -PELVIS_PITCH_LIMIT_RAD), PELVIS_PITCH_LIMIT_RAD)
        self.pelvis_pitch_rad = pitch
        pelvis_xy = (
            state.base_pos_in_world_m[:2]
            - offset_m
            + self.com_feedback_gain * (com_ref_in_plan_m - zmp.com_shift_m - com_in_plan_m)
        )
        p_x, p_y = pelvis_xy.tolist()
        p_z = self.ground_ankle_z_m + self.pelvis_height_m
        c_p, s_p = math.cos(pitch), math.sin(pitch)
        rot_pelvis = ((c_p, 0.0, s_p), (0.0, 1.0, 0.0), (-s_p, 0.0, c_p))
        q_legs: list[float] = []
        lift = 0.5 * zmp.height_offset_m
        for (o_x, o_y, o_z), (a_x, a_y, a_z), sign, f_pitch, f_roll in zip(
            self.hip_offsets_m,
            feet_in_plan_m.tolist(),
            (-1.0, 1.0),
            zmp.foot_pitch_rad.tolist(),
            zmp.foot_roll_rad.tolist(),
            strict=True,
        ):
            hip = (p_x + c_p * o_x + s_p * o_z, p_y + o_y, p_z - s_p * o_x + c_p * o_z)
            c_y, s_y, c_x, s_x = (
                math.cos(f_pitch),
                math.sin(f_pitch),
                math.cos(f_roll),
                math.sin(f_roll),
            )
            rot_foot = ((c_y, s_y * s_x, s_y * c_x), (0.0, c_x, -s_x), (-s_y, c_y * s_x, c_y * c_x))
            ankle = (a_x, a_y, a_z + sign * lift)
            q_legs += leg_ik(hip, rot_pelvis, ankle, rot_foot, self.thigh_m, self.shank_m)
        blend = smoothstep(min(1.0, tick / self.blend_ticks))
        q_start = self.q_start_rad
        return q_start + blend * (np.array(q_legs) - q_start)
