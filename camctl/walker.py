"""The CP-feedback walking controller of the paper's Fig. 2, with a pluggable upper body.

One tick: CP feedback -> Algorithm 1 -> ZMP controller -> pelvis target -> leg IK, plus
contact-consistent gravity compensation. The upper body (the CAM variant) is given by an
``UpperBody``; ``zmp_only`` holds the initial pose.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from camctl.balance.cmp import CmpDecomposer, CmpOutput, CmpParams
from camctl.balance.cp_feedback import CpFeedback
from camctl.balance.gravity import GravityCompensation
from camctl.balance.leg_ik import leg_ik
from camctl.balance.zmp_control import ZmpController, ZmpParams
from camctl.robot.model import Robot
from camctl.sim.pd import JointCommand
from camctl.sim.sensors import GRAVITY_MPS2, RobotState, Sensors
from camctl.stage_clock import StageClock
from camctl.walking.pattern import DOUBLE_SUPPORT, WalkingParams, WalkingPattern, build_pattern
from camctl.walking.support_frame import SupportFrame
from camctl.walking.swing import smoothstep

if TYPE_CHECKING:
    from camctl.config import CamctlConfig

LEG_NAMES = ("HipYaw", "HipRoll", "HipPitch", "Knee", "AnklePitch", "AnkleRoll")
PELVIS_PITCH_LIMIT_RAD = math.radians(5.0)
"""Clip of the integrated pelvis pitch target."""


class UpperBody(Protocol):
    """The upper-body policy: joint targets of the CAM joints from the desired CAM.

    Attributes:
        log_columns: Its own time-series columns.
    """

    log_columns: tuple[str, ...]

    def update(self, state: RobotState, h_des_nms: np.ndarray, command: JointCommand) -> None:
        """Write upper-body targets into the command."""

    def log_values(self, out: np.ndarray) -> None:
        """Write the values of ``log_columns``."""

    def metrics(self) -> dict[str, float]:
        """Scalar outcomes for metrics.csv."""


class HoldPose:
    """zmp_only: the upper body holds its initial pose; h_des is computed and logged only."""

    log_columns: tuple[str, ...] = ()

    def update(self, state: RobotState, h_des_nms: np.ndarray, command: JointCommand) -> None:
        """Nothing to do: the initial targets stay."""

    def log_values(self, out: np.ndarray) -> None:
        """No columns."""

    def metrics(self) -> dict[str, float]:
        """No metrics."""
        return {}


@dataclass(frozen=True, slots=True)
class PlanFrame:
    """This tick's place in the walking plan.

    Attributes:
        k: Tick index into the pattern.
        support: Support foot (0 left, 1 right) or DOUBLE_SUPPORT.
        stance: Support foot of the current step.
        feet: Planned ankle targets (2 feet x 3), plan coordinates (m).
        offset_m: Plan coordinates -> world: world = plan + offset (m, x and y).
        com: The measured CoM in plan coordinates (m, x and y).
    """

    k: int
    support: int
    stance: int
    feet: np.ndarray
    offset_m: np.ndarray
    com: np.ndarray


class WalkingController:
    """In-place walking with CP feedback, CMP decomposition and ZMP control.

    Args:
        robot: The loaded robot.
        sensors: The trial's sensors (their Pinocchio state is reused for gravity compensation).
        walking: Walking-pattern parameters.
        cmp: Algorithm 1 parameters.
        zmp: ZMP-controller parameters.
        foot_scale: Scale of the soles, for the support margin.
        cp_gain: CP feedback gain (1 - k_p / omega) for x and y.
        cp_velocity_cutoff_hz: CoM-velocity low-pass for the measured CP.
        com_feedback_gain: Pelvis target = measured pelvis + gain (c_ref - shift - c).
        pelvis_height_m: Pelvis height above the support ankle.
        pelvis_pitch_gain: IMU pitch feedback of the pelvis target (1/s).
        q_init_rad: Initial joint targets (actuator order).
        n_ticks: Ticks of the trial.
        dt_s: Tick.
        thigh_m: Hip-to-knee length.
        shank_m: Knee-to-ankle length.
        gravity_compensation: Add contact-consistent gravity torques.
        leg_blend_s: Time over which the leg targets blend from the initial joints to the IK.
        support_switch_blend_s: Blend of the support-frame offset when the stance foot changes.
        upper_body: The upper-body policy.
    """

    walker_columns: tuple[str, ...] = (
        "support",
        "step",
        "zmp_ref_x_m",
        "zmp_ref_y_m",
        "zmp_des_x_m",
        "zmp_des_y_m",
        "com_ref_x_m",
        "com_ref_y_m",
        "cp_fb_x_m",
        "cp_fb_y_m",
        "dp_c_x_m",
        "dp_c_y_m",
        "h_des_x_nms",
        "h_des_y_nms",
        "zmp_saturated_x",
        "zmp_saturated_y",
        "left_foot_x_m",
        "left_foot_y_m",
        "right_foot_x_m",
        "right_foot_y_m",
    )

    def __init__(
        self,
        robot: Robot,
        sensors: Sensors,
        walking: WalkingParams,
        cmp: CmpParams,
        zmp: ZmpParams,
        foot_scale: float,
        cp_gain: tuple[float, float],
        cp_velocity_cutoff_hz: float,
        com_feedback_gain: float,
        pelvis_height_m: float,
        pelvis_pitch_gain: float,
        q_init_rad: np.ndarray,
        n_ticks: int,
        dt_s: float,
        thigh_m: float,
        shank_m: float,
        gravity_compensation: bool,
        leg_blend_s: float,
        support_switch_blend_s: float,
        upper_body: UpperBody,
    ) -> None:
        self.robot = robot
        self.sensors = sensors
        self.walking = walking
        self.dt = dt_s
        self.n_ticks = n_ticks
        jm = robot.joints
        legs = [jm.index([f"{s}_{n}_Joint" for n in LEG_NAMES]) for s in ("L", "R")]
        self.leg_joints = np.concatenate(legs)
        # Ankle pitch and roll of each foot, in the order of ZmpController.ankle_torque_nm.
        self.ankle_joints = np.array([legs[0][4], legs[0][5], legs[1][4], legs[1][5]])
        m = robot.mj_model
        self.hip_offset = [tuple(m.body(f"{s}_HipRoll_Link").pos.tolist()) for s in ("L", "R")]
        self.thigh_m, self.shank_m = thigh_m, shank_m
        self.cp = CpFeedback(np.array(cp_gain), 1.0, cp_velocity_cutoff_hz, dt_s)
        self.cmp = CmpDecomposer(cmp, foot_scale, robot.mass_kg, GRAVITY_MPS2, dt_s)
        self.zmp = ZmpController(zmp, robot.mass_kg, GRAVITY_MPS2, dt_s)
        self._moment_at_sole = zmp.admittance_moment_point == "sole"
        self.gravity = (
            GravityCompensation(robot.pin_model, robot.sole_frames, jm.pin_v)
            if gravity_compensation
            else None
        )
        self.com_feedback_gain = com_feedback_gain
        self.pelvis_height_m = pelvis_height_m
        self.pelvis_pitch_gain = pelvis_pitch_gain
        self.leg_blend_ticks = max(1, round(leg_blend_s / dt_s))
        self.upper_body = upper_body
        self.log_columns = self.walker_columns + upper_body.log_columns
        self.command = JointCommand.zeros(jm.n)
        self.command.q_des_rad[:] = q_init_rad
        self.q_start_legs = q_init_rad[self.leg_joints].copy()
        self.pattern: WalkingPattern | None = None
        self.tick = 0
        self.pelvis_pitch_rad = 0.0
        self.cmp_out: CmpOutput = self.cmp.out
        self.zmp_des_m = np.zeros(2)
        self._com_rel = np.zeros(2)
        self._share = np.zeros(2)
        self._com_plan = np.zeros(2)
        self.support_frame = SupportFrame(round(support_switch_blend_s / dt_s))
        self.clock = StageClock("walking", "balance")
        """Wall time (s) in walking (plan frame, pelvis target, leg IK) and in balance (CP
        feedback, Algorithm 1, the ZMP controller, gravity compensation)."""

    def reset(self, state: RobotState) -> None:
        """Build the walking pattern from the first measured state."""
        ankles = state.sole_pos_in_world_m.copy()
        ankles[:, 2] += self.robot.ankle_height_m
        com = state.com_in_world_m
        omega = math.sqrt(GRAVITY_MPS2 / (com[2] - ankles[:, 2].mean()))
        self.pattern = build_pattern(self.walking, self.n_ticks + 1, self.dt, ankles, com, omega)
        self.cp.omega_rad_s = omega
        self.cp.reset(state.com_vel_in_world_m_s[:2])
        self.cmp.reset()
        self.zmp.reset()
        self.support_frame.reset()
        self.q_start_legs = state.q_rad[self.leg_joints].copy()
        self.ground_ankle_z_m = float(ankles[:, 2].mean())
        self.tick = 0
        self.pelvis_pitch_rad = 0.0

    def update(self, state: RobotState) -> JointCommand:
        """One control tick: the design's steps 3-9, each block timed by the stage clock."""
        pat = self.pattern
        assert pat is not None, "reset() builds the pattern before the first update"
        run = self.clock.run
        frame = run("walking", self._plan_frame, state, min(self.tick, len(pat.support) - 1))
        h_des_nms = run("balance", self._balance, state, frame)
        run("walking", self._leg_targets, state, frame)
        self.upper_body.update(state, h_des_nms, self.command)
        if self.gravity is not None:
            run("balance", self._gravity_torques, frame)
        self.tick += 1
        return self.command

    def _plan_frame(self, state: RobotState, k: int) -> PlanFrame:
        """Step 3: this tick's plan references and the measured CoM in plan coordinates.

        Plan coordinates are the world translated by the support frame's offset (the measured
        stance ankle against the planned one, ``walking/support_frame.py``).
        """
        pat = self.pattern
        assert pat is not None
        stance = int(pat.step_support[k])
        feet = pat.feet_m[k]
        offset = self.support_frame.update(
            stance, state.sole_pos_in_world_m[stance, :2], feet[stance, :2]
        )
        com = self._com_plan
        np.subtract(state.com_in_world_m[:2], offset, out=com)
        self.command.cp_ref_in_world_m[:] = pat.cp_ref_m[k] + offset
        return PlanFrame(k, int(pat.support[k]), stance, feet, offset, com)

    def _balance(self, state: RobotState, frame: PlanFrame) -> np.ndarray:
        """Steps 4-6: CP feedback, Algorithm 1 and the ZMP controller; returns h_des (N m s).

        The damping limit takes the measured ZMP relative to the stance ankle in x (the
        authors' support frame) and to the reference ZMP in y, where in double support the
        reference lies between the feet, far from either ankle's box. The ZMP controller reads
        the measured ground-reaction moments about each sole point or F/T site
        (``balance.zmp.admittance_moment_point``).
        """
        pat, k, feet, stance, com = self.pattern, frame.k, frame.feet, frame.stance, frame.com
        assert pat is not None
        dp_c = self.cp.update(com, state.com_vel_in_world_m_s[:2], pat.cp_ref_m[k])
        zmp_rel = state.zmp_in_world_m[:2] - frame.offset_m
        zmp_rel[0] -= feet[stance, 0]
        zmp_rel[1] -= pat.zmp_ref_plain_m[k, 1]
        out = self.cmp.update(dp_c, zmp_rel)
        self.zmp_des_m[:] = pat.zmp_ref_plain_m[k] + out.dp_z_m
        com_rel = self._com_rel
        com_rel[0] = com[0] - feet[stance, 0]
        com_rel[1] = com[1] - 0.5 * (feet[0, 1] + feet[1, 1])
        self.zmp.update(
            self.zmp_des_m,
            out.dp_z_m,
            float(pat.alpha[k]),
            frame.support,
            feet[:, :2],
            state.fz_n,
            state.moment_at_sole_nm if self._moment_at_sole else state.moment_at_ft_nm,
            com_rel,
            pat.com_vel_ref_m_s[k],
            float(com[1]),
        )
        return out.h_des_nms

    def _leg_targets(self, state: RobotState, frame: PlanFrame) -> None:
        """Step 7: the pelvis target and the leg joints from closed-form IK, ankle torques.

        Pelvis: per-tick kinematic CoM feedback, constant height, IMU pitch feedback. IK on
        Python floats: hip = pelvis + R_pelvis offset; foot orientation Ry(pitch) Rx(roll).
        """
        pat, zmp, cmd = self.pattern, self.zmp, self.command
        assert pat is not None
        rot_base = state.base_rot_in_world
        pitch_meas = math.atan2(-rot_base[2, 0], rot_base[2, 2])
        pitch = self.pelvis_pitch_rad + self.dt * self.pelvis_pitch_gain * (-pitch_meas)
        pitch = min(max(pitch, -PELVIS_PITCH_LIMIT_RAD), PELVIS_PITCH_LIMIT_RAD)
        self.pelvis_pitch_rad = pitch
        pelvis_xy = (
            state.base_pos_in_world_m[:2]
            - frame.offset_m
            + self.com_feedback_gain * (pat.com_ref_m[frame.k] - zmp.com_shift_m - frame.com)
        )
        p_x, p_y = pelvis_xy.tolist()
        p_z = self.ground_ankle_z_m + self.pelvis_height_m
        c_p, s_p = math.cos(pitch), math.sin(pitch)
        rot_pelvis = ((c_p, 0.0, s_p), (0.0, 1.0, 0.0), (-s_p, 0.0, c_p))
        q_legs: list[float] = []
        lift = 0.5 * zmp.height_offset_m
        for (o_x, o_y, o_z), (a_x, a_y, a_z), sign, f_pitch, f_roll in zip(
            self.hip_offset,
            frame.feet.tolist(),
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
        blend = smoothstep(min(1.0, self.tick / self.leg_blend_ticks))
        legs, q_start = self.leg_joints, self.q_start_legs
        cmd.q_des_rad[legs] = q_start + blend * (np.array(q_legs) - q_start)
        cmd.tau_ff_nm[:] = 0.0
        cmd.tau_ff_nm[self.ankle_joints] = zmp.ankle_torque_nm.ravel()

    def _gravity_torques(self, frame: PlanFrame) -> None:
        """Step 9: contact-consistent gravity torques, the weight shared as the plan says."""
        pat = self.pattern
        assert pat is not None and self.gravity is not None
        share = self._share
        share[0], share[1] = pat.alpha[frame.k], 1.0 - pat.alpha[frame.k]
        if frame.support != DOUBLE_SUPPORT:
            share[:] = 0.0
            share[frame.support] = 1.0
        self.command.tau_ff_nm += self.gravity.compute(self.sensors.pin_data, share)

    def log_values(self, out: np.ndarray) -> None:
        """The controller's time-series columns."""
        pat = self.pattern
        assert pat is not None
        k = min(max(self.tick - 1, 0), len(pat.support) - 1)
        cmp = self.cmp_out
        offset = self.support_frame.offset_m  # plan coordinates -> world
        out[0] = pat.support[k]
        out[1] = pat.step_index[k]
        out[2:4] = pat.zmp_ref_m[k] + offset
        out[4:6] = self.zmp_des_m + offset
        out[6:8] = pat.com_ref_m[k] + offset
        out[8:10] = self.cp.cp_m + offset
        out[10:12] = self.cp.dp_c_m
        out[12:14] = cmp.h_des_nms
        out[14:16] = cmp.saturated
        out[16:18] = pat.feet_m[k, 0, :2] + offset
        out[18:20] = pat.feet_m[k, 1, :2] + offset
        self.upper_body.log_values(out[len(self.walker_columns) :])

    def metrics(self) -> dict[str, float]:
        """Wall time spent in walking and in balance over the trial (s), and the upper body's."""
        return {
            "walking_s": self.clock.seconds["walking"],
            "balance_s": self.clock.seconds["balance"],
            **self.upper_body.metrics(),
        }


def make_walking_controller(
    cfg: CamctlConfig,
    robot: Robot,
    sensors: Sensors,
    q_init_rad: np.ndarray,
    n_ticks: int,
    upper_body: UpperBody,
) -> WalkingController:
    """The walking controller of a configuration."""
    b = cfg.balance
    return WalkingController(
        robot,
        sensors,
        cfg.walking,
        b.cmp,
        b.zmp,
        cfg.robot.foot_scale,
        (b.cp_gain_x, b.cp_gain_y),
        b.cp_velocity_cutoff_hz,
        b.com_feedback_gain,
        b.pelvis_height_m,
        b.pelvis_pitch_gain_per_s,
        q_init_rad,
        n_ticks,
        cfg.sim.dt_s,
        b.thigh_m,
        b.shank_m,
        cfg.controller.gravity_compensation,
        b.leg_blend_s,
        b.support_switch_blend_s,
        upper_body,
    )
