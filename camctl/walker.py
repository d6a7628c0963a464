"""The CP-feedback walking controller of the paper's Fig. 2, with a pluggable upper body.

One tick (``WalkingController.update``): plan frame -> CP feedback, Algorithm 1, ZMP controller
-> pelvis target and leg IK (``balance/leg_targets.py``) -> upper body -> contact-consistent
gravity compensation. Each block returns its own output record; the joint command is made from
them in one place (``JointCommandMerge``). The upper body (the CAM variant) is
given by an ``UpperBody``; ``zmp_only`` holds the initial pose.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from camctl.balance.balance_step import BalanceStep
from camctl.balance.gravity import GravityCompensation, GravityTorques
from camctl.balance.leg_targets import LegCommand, LegTargets
from camctl.balance.zmp_control import ZmpOutput
from camctl.log_spec import Column, LogSpec, xy
from camctl.robot.model import Robot
from camctl.sim.pd import JointCommand
from camctl.sim.sensors import ModelState
from camctl.stage_clock import StageClock
from camctl.walking.pattern import DOUBLE_SUPPORT, WalkingParams, WalkingPattern, build_pattern
from camctl.walking.stepper import Stepper, excess_to_cam
from camctl.walking.support_frame import PlanFrame, SupportFrame
from camctl.walking.swing_feedforward import SwingFeedforward

if TYPE_CHECKING:
    from camctl.balance.params import BalanceConfig
    from camctl.config import CamctlConfig


@dataclass(frozen=True, slots=True)
class UpperBodyCommand:
    """What an upper body commands each tick; its arrays are rewritten in place.

    Attributes:
        joints: The commanded joints' actuator indices.
        q_des_rad: Their position targets (rad), in ``joints`` order.
        qd_des_rad_s: Their velocity targets (rad/s).
    """

    joints: np.ndarray
    q_des_rad: np.ndarray
    qd_des_rad_s: np.ndarray


class UpperBody(Protocol):
    """The upper-body policy: joint targets of the CAM joints from the desired CAM.

    Attributes:
        log_columns: Its own time-series columns.
    """

    log_columns: tuple[str, ...]

    def update(self, state: ModelState, h_des_nms: np.ndarray) -> UpperBodyCommand:
        """This tick's upper-body targets for the desired CAM (x, y; N m s, world axes)."""

    def holds_at_rest(self, state: ModelState) -> bool:
        """Whether h_des = 0 on every tick so far leaves it holding its initial pose exactly.

        Its targets then are those of ``HoldPose``, and its state its initial one.
        """

    def log_values(self, out: np.ndarray) -> None:
        """Write the values of ``log_columns``."""

    def metrics(self) -> dict[str, float]:
        """Scalar outcomes for metrics.csv."""


class HoldPose:
    """zmp_only: the upper body holds its initial pose; h_des is computed and logged only."""

    log_columns: tuple[str, ...] = ()

    def __init__(self) -> None:
        none = np.zeros(0, dtype=np.intp)
        self.command = UpperBodyCommand(none, np.zeros(0), np.zeros(0))

    def update(self, state: ModelState, h_des_nms: np.ndarray) -> UpperBodyCommand:
        """No joints commanded: the initial targets stay."""
        return self.command

    def holds_at_rest(self, state: ModelState) -> bool:
        """Always: it is the hold."""
        return True

    def log_values(self, out: np.ndarray) -> None:
        """No columns."""

    def metrics(self) -> dict[str, float]:
        """No metrics."""
        return {}


class JointCommandMerge:
    """The one place where the walking blocks' output records become the joint command.

    Positions: the leg joints from the leg IK, the upper body's joints from its command, every
    other joint at its initial target; velocities: the upper body's, 0 elsewhere; feed-forward
    torques: the ZMP controller's ankle torques plus gravity compensation.

    Args:
        q_init_rad: Initial joint targets (actuator order, rad).
        leg_joints: The leg joints' actuator indices, in ``LegCommand.q_legs_rad`` order.
        ankle_joints: The ankle joints' actuator indices, in ``ZmpOutput.ankle_torque_nm`` order.

    Attributes:
        command: The joint command (the same object every tick).
    """

    def __init__(
        self, q_init_rad: np.ndarray, leg_joints: np.ndarray, ankle_joints: np.ndarray
    ) -> None:
        self.command = JointCommand.zeros(len(q_init_rad))
        self.command.q_des_rad[:] = q_init_rad
        self.leg_joints, self.ankle_joints = leg_joints, ankle_joints

    def merge(
        self,
        legs: LegCommand,
        zmp: ZmpOutput,
        upper: UpperBodyCommand,
        gravity: GravityTorques | None,
    ) -> JointCommand:
        """This tick's joint command from the blocks' records (``gravity`` None: without it)."""
        cmd, tau = self.command, self.command.tau_ff_nm
        cmd.q_des_rad[self.leg_joints] = legs.q_legs_rad
        cmd.q_des_rad[upper.joints] = upper.q_des_rad
        cmd.qd_des_rad_s[upper.joints] = upper.qd_des_rad_s
        tau[:] = 0.0
        tau[self.ankle_joints] = zmp.ankle_torque_nm.ravel()
        if gravity is not None:
            tau += gravity.tau_nm
        return cmd


class WalkingController:
    """In-place walking with CP feedback, CMP decomposition and ZMP control.

    Args:
        robot: The loaded robot.
        walking: Walking-pattern parameters.
        balance: CP feedback, Algorithm 1, the ZMP controller, the pelvis target and leg IK.
        q_init_rad: Initial joint targets (actuator order).
        n_ticks: Ticks of the trial.
        dt_s: Tick.
        gravity_compensation: Add contact-consistent gravity torques.
        upper_body: The upper-body policy.
    """

    def __init__(
        self,
        robot: Robot,
        walking: WalkingParams,
        balance: BalanceConfig,
        q_init_rad: np.ndarray,
        n_ticks: int,
        dt_s: float,
        gravity_compensation: bool,
        upper_body: UpperBody,
    ) -> None:
        self.robot = robot
        self.walking = walking
        self.dt = dt_s
        self.n_ticks = n_ticks
        jm = robot.joints
        self.balance = BalanceStep(balance, robot.foot_scale, robot.mass_kg, dt_s)
        self.gravity = (
            GravityCompensation(robot.pin_model, jm.pin_v) if gravity_compensation else None
        )
        self.legs = LegTargets(robot, balance, dt_s)
        self.legs.reset(q_init_rad[self.legs.joints], 0.0)
        self.q_init_rad = q_init_rad.copy()
        self.upper_body = upper_body
        self.log_columns: tuple[str, ...] = ()
        self.with_upper_body(upper_body)
        self.joint_command = JointCommandMerge(q_init_rad, self.legs.joints, self.legs.ankle_joints)
        self.pattern: WalkingPattern | None = None
        self.tick = 0
        self.cam_demand_tick: int | None = None
        """The first tick whose h_des was not zero (None: none so far). Until then an upper body
        that holds at rest has held the initial pose: any such one gives the same walk."""
        self.frame: PlanFrame | None = None
        """The last update's plan frame."""
        self._share = np.zeros(2)
        self._com_plan = np.zeros(2)
        self.support_frame = SupportFrame(round(balance.support_switch_blend_s / dt_s))
        self.swing_feedforward = SwingFeedforward(self.legs, robot, dt_s)
        self.stepper: Stepper | None = None
        """Step adjustment, when ``walking.step_adjustment.enabled`` (made by ``reset``)."""
        self.clock = StageClock("walking", "balance", "upper_body")
        """Wall time (s) in walking (plan frame, pelvis target, leg IK, the joint command), in
        balance (CP feedback, Algorithm 1, the ZMP controller, gravity compensation) and in the
        upper body."""

    def with_upper_body(self, upper_body: UpperBody) -> None:
        """Use this upper body from now on (``camctl.sweep.shared_walk``); the columns follow."""
        self.upper_body = upper_body
        stepping = self.walking.step_adjustment.enabled
        self.log_columns = (
            WALKER_LOG.headers + (STEPPER_LOG.headers if stepping else ()) + upper_body.log_columns
        )

    def reset(self, state: ModelState) -> None:
        """Build the walking pattern from the first measured state."""
        ankles = state.sole_pos_in_world_m.copy()
        ankles[:, 2] += self.robot.ankle_height_m
        com, omega = state.com_in_world_m, state.lipm_omega_rad_s
        self.pattern = build_pattern(self.walking, self.n_ticks + 1, self.dt, ankles, com, omega)
        steps = self.walking.step_adjustment
        if steps.enabled:
            margin = (self.balance.cmp.margin_lo_m, self.balance.cmp.margin_hi_m)
            self.stepper = Stepper(steps, self.walking, self.pattern, ankles, com[:2], margin)
        self.balance.reset(omega, state.com_vel_in_world_m_s[:2])
        self.support_frame.reset()
        self.legs.reset(state.q_rad[self.legs.joints], float(ankles[:, 2].mean()))
        self.tick = 0

    def update(self, state: ModelState) -> JointCommand:
        """One control tick: the design's steps 3-9, each block timed by the stage clock."""
        pat = self.pattern
        assert pat is not None, "reset() builds the pattern before the first update"
        run, tick, stepper = self.clock.run, self.tick, self.stepper
        k = min(tick, len(pat.support) - 1)
        if stepper is not None:
            run("walking", stepper.before_tick, k)
        frame = run("walking", self.support_frame.plan_frame, pat, k, state, self._com_plan)
        self.frame = frame
        balance = run("balance", self.balance.update, state, frame, pat, excess_to_cam(stepper))
        if stepper is not None:
            cp, com = balance.cp, (frame.com, state.com_vel_in_world_m_s[:2])
            run("walking", stepper.update, k, cp.cp_in_plan_m, cp.cp_error_m, com)
        com_ref = pat.com_ref_m[frame.k]
        swing = None if stepper is None else stepper.adjusted_swing(k)
        legs = run("walking", self.legs.update, state, frame, com_ref, balance.zmp, tick, swing)
        h_des = balance.cmp.h_des_nms
        if self.cam_demand_tick is None and h_des.any():
            self.cam_demand_tick = tick
        upper = run("upper_body", self.upper_body.update, state, h_des)
        gravity = None
        if self.gravity is not None:
            gravity = run("balance", self._gravity_torques, state, frame)
        command = run("walking", self.joint_command.merge, legs, balance.zmp, upper, gravity)
        if stepper is not None:
            feed, q_legs = self.swing_feedforward.apply, legs.q_legs_rad
            run("walking", feed, swing, q_legs, state, frame, balance.zmp, pat.feet_m, command)
        self.tick += 1
        return command

    def _gravity_torques(self, state: ModelState, frame: PlanFrame) -> GravityTorques:
        """Step 9: contact-consistent gravity torques, the weight shared as the plan says."""
        pat = self.pattern
        assert pat is not None and self.gravity is not None
        share = self._share
        share[0], share[1] = pat.alpha[frame.k], 1.0 - pat.alpha[frame.k]
        if frame.support != DOUBLE_SUPPORT:
            share[:] = 0.0
            share[frame.support] = 1.0
        return self.gravity.compute(state, share)

    def _world(self, plan_m: np.ndarray) -> np.ndarray:
        """Plan coordinates (x, y) in the world, with the support frame's current offset."""
        return plan_m + self.support_frame.offset_m

    def log_values(self, out: np.ndarray) -> None:
        """Its columns: ``WALKER_LOG``, ``STEPPER_LOG`` if it steps, then the upper body's."""
        WALKER_LOG.write(self, out)
        start = len(WALKER_LOG)
        if self.stepper is not None:
            STEPPER_LOG.write(self, out[start:])
            start += len(STEPPER_LOG)
        self.upper_body.log_values(out[start:])

    def metrics(self) -> dict[str, float]:
        """Wall time in walking, balance and the upper body over the trial (s); the upper body's."""
        return {
            "walking_s": self.clock.seconds["walking"],
            "balance_s": self.clock.seconds["balance"],
            "upper_body_s": self.clock.seconds["upper_body"],
            **({} if self.stepper is None else self.stepper.metrics()),
            **self.upper_body.metrics(),
        }


def _plan(w: WalkingController) -> WalkingPattern:
    assert w.pattern is not None
    return w.pattern


def _frame(w: WalkingController) -> PlanFrame:
    """The plan frame of the last update (what a log row shows)."""
    assert w.frame is not None, "a row is logged after the update"
    return w.frame


WALKER_LOG: LogSpec[WalkingController] = LogSpec(
    [
        Column(xy("cp_ref"), "m", lambda w: w._world(_plan(w).cp_ref_m[_frame(w).k])),
        Column(("support",), "", lambda w: _frame(w).support),
        Column(("step",), "", lambda w: _plan(w).step_index[_frame(w).k]),
        Column(xy("zmp_ref"), "m", lambda w: w._world(_plan(w).zmp_ref_m[_frame(w).k])),
        Column(xy("zmp_des"), "m", lambda w: w._world(w.balance.out.zmp_des_in_plan_m)),
        Column(xy("com_ref"), "m", lambda w: w._world(_plan(w).com_ref_m[_frame(w).k])),
        Column(xy("cp_fb"), "m", lambda w: w._world(w.balance.out.cp.cp_in_plan_m)),
        Column(xy("dp_c"), "m", lambda w: w.balance.out.cp.dp_c_m),
        Column(xy("h_des"), "nms", lambda w: w.balance.out.cmp.h_des_nms),
        Column(xy("zmp_saturated"), "", lambda w: w.balance.out.cmp.saturated),
        Column(xy("left_foot"), "m", lambda w: w._world(_frame(w).feet[0, :2])),
        Column(xy("right_foot"), "m", lambda w: w._world(_frame(w).feet[1, :2])),
    ]
)
"""The walking controller's time-series columns: plan and balance quantities, world frame
(positions translated from plan coordinates by the support frame's offset); cp_ref is the
capture-point reference, dp_c the CP feedback's CMP correction (m) and h_des the desired CAM
(N m s)."""


def _landing(w: WalkingController) -> np.ndarray:
    """The current (or last) step's planned landing, world frame; NaN before the first step."""
    assert w.stepper is not None
    if not w.stepper.steps:
        return np.full(2, np.nan)
    return w._world(w.stepper.steps[-1].landing_xy_m)


def _touchdown_s(w: WalkingController) -> float:
    """The current (or last) step's planned touchdown (s); NaN before the first step."""
    assert w.stepper is not None
    steps = w.stepper.steps
    return steps[-1].touchdown_tick * w.dt if steps else float("nan")


STEPPER_LOG: LogSpec[WalkingController] = LogSpec(
    [
        Column(xy("step_landing"), "m", _landing),
        Column(("step_touchdown",), "s", _touchdown_s),
    ]
)
"""The step adjuster's columns: where and when the current step's swing ankle is planned to
land (world frame), as last re-planned."""


def make_walking_controller(
    cfg: CamctlConfig,
    robot: Robot,
    q_init_rad: np.ndarray,
    n_ticks: int,
    upper_body: UpperBody,
) -> WalkingController:
    """The walking controller of a configuration."""
    return WalkingController(
        robot,
        cfg.walking,
        cfg.balance,
        q_init_rad,
        n_ticks,
        cfg.sim.dt_s,
        cfg.controller.gravity_compensation,
        upper_body,
    )
