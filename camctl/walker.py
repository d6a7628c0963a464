"""The CP-feedback walking controller of the paper's Fig. 2, with a pluggable upper body.

One tick (``WalkingController.update``): plan frame -> CP feedback, Algorithm 1, ZMP controller
-> pelvis target and leg IK (``balance/leg_targets.py``) -> upper body -> contact-consistent
gravity compensation. The upper body (the CAM variant) is given by an
``UpperBody``; ``zmp_only`` holds the initial pose.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

import numpy as np

from camctl.balance.balance_step import BalanceStep
from camctl.balance.gravity import GravityCompensation
from camctl.balance.leg_targets import LegTargets
from camctl.log_spec import Column, LogSpec, xy
from camctl.robot.model import Robot
from camctl.sim.pd import JointCommand
from camctl.sim.sensors import ModelState
from camctl.stage_clock import StageClock
from camctl.walking.pattern import DOUBLE_SUPPORT, WalkingParams, WalkingPattern, build_pattern
from camctl.walking.support_frame import PlanFrame, SupportFrame

if TYPE_CHECKING:
    from camctl.balance.params import BalanceConfig
    from camctl.config import CamctlConfig


class UpperBody(Protocol):
    """The upper-body policy: joint targets of the CAM joints from the desired CAM.

    Attributes:
        log_columns: Its own time-series columns.
    """

    log_columns: tuple[str, ...]

    def update(self, state: ModelState, h_des_nms: np.ndarray, command: JointCommand) -> None:
        """Write upper-body targets into the command."""

    def log_values(self, out: np.ndarray) -> None:
        """Write the values of ``log_columns``."""

    def metrics(self) -> dict[str, float]:
        """Scalar outcomes for metrics.csv."""


class HoldPose:
    """zmp_only: the upper body holds its initial pose; h_des is computed and logged only."""

    log_columns: tuple[str, ...] = ()

    def update(self, state: ModelState, h_des_nms: np.ndarray, command: JointCommand) -> None:
        """Nothing to do: the initial targets stay."""

    def log_values(self, out: np.ndarray) -> None:
        """No columns."""

    def metrics(self) -> dict[str, float]:
        """No metrics."""
        return {}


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
        self.upper_body = upper_body
        self.log_columns = WALKER_LOG.headers + upper_body.log_columns
        self.command = JointCommand.zeros(jm.n)
        self.command.q_des_rad[:] = q_init_rad
        self.pattern: WalkingPattern | None = None
        self.tick = 0
        self.frame: PlanFrame | None = None
        """The last update's plan frame."""
        self._share = np.zeros(2)
        self._com_plan = np.zeros(2)
        self.support_frame = SupportFrame(round(balance.support_switch_blend_s / dt_s))
        self.clock = StageClock("walking", "balance", "upper_body")
        """Wall time (s) in walking (plan frame, pelvis target, leg IK), in balance (CP
        feedback, Algorithm 1, the ZMP controller, gravity compensation) and in the upper body."""

    def reset(self, state: ModelState) -> None:
        """Build the walking pattern from the first measured state."""
        ankles = state.sole_pos_in_world_m.copy()
        ankles[:, 2] += self.robot.ankle_height_m
        com, omega = state.com_in_world_m, state.lipm_omega_rad_s
        self.pattern = build_pattern(self.walking, self.n_ticks + 1, self.dt, ankles, com, omega)
        self.balance.reset(omega, state.com_vel_in_world_m_s[:2])
        self.support_frame.reset()
        self.legs.reset(state.q_rad[self.legs.joints], float(ankles[:, 2].mean()))
        self.tick = 0

    def update(self, state: ModelState) -> JointCommand:
        """One control tick: the design's steps 3-9, each block timed by the stage clock."""
        pat = self.pattern
        assert pat is not None, "reset() builds the pattern before the first update"
        run = self.clock.run
        frame = run("walking", self._plan_frame, state, min(self.tick, len(pat.support) - 1))
        self.frame = frame
        h_des_nms = run("balance", self.balance.update, state, frame, pat)
        run("walking", self._leg_targets, state, frame)
        run("upper_body", self.upper_body.update, state, h_des_nms, self.command)
        if self.gravity is not None:
            run("balance", self._gravity_torques, state, frame)
        self.tick += 1
        return self.command

    def _plan_frame(self, state: ModelState, k: int) -> PlanFrame:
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
        return PlanFrame(k, int(pat.support[k]), stance, feet, offset, com)

    def _leg_targets(self, state: ModelState, frame: PlanFrame) -> None:
        """Step 7: pelvis target, leg joints by IK (``LegTargets``), the ankle torques."""
        pat, cmd = self.pattern, self.command
        assert pat is not None
        legs = self.legs
        com_ref = pat.com_ref_m[frame.k]
        cmd.q_des_rad[legs.joints] = legs.update(state, frame, com_ref, self.balance.zmp, self.tick)
        cmd.tau_ff_nm[:] = 0.0
        cmd.tau_ff_nm[legs.ankle_joints] = self.balance.zmp.ankle_torque_nm.ravel()

    def _gravity_torques(self, state: ModelState, frame: PlanFrame) -> None:
        """Step 9: contact-consistent gravity torques, the weight shared as the plan says."""
        pat = self.pattern
        assert pat is not None and self.gravity is not None
        share = self._share
        share[0], share[1] = pat.alpha[frame.k], 1.0 - pat.alpha[frame.k]
        if frame.support != DOUBLE_SUPPORT:
            share[:] = 0.0
            share[frame.support] = 1.0
        self.command.tau_ff_nm += self.gravity.compute(state, share)

    def _world(self, plan_m: np.ndarray) -> np.ndarray:
        """Plan coordinates (x, y) in the world, with the support frame's current offset."""
        return plan_m + self.support_frame.offset_m

    def log_values(self, out: np.ndarray) -> None:
        """The controller's time-series columns (``WALKER_LOG``, then the upper body's)."""
        WALKER_LOG.write(self, out)
        self.upper_body.log_values(out[len(WALKER_LOG) :])

    def metrics(self) -> dict[str, float]:
        """Wall time in walking, balance and the upper body over the trial (s); the upper body's."""
        return {
            "walking_s": self.clock.seconds["walking"],
            "balance_s": self.clock.seconds["balance"],
            "upper_body_s": self.clock.seconds["upper_body"],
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
        Column(xy("zmp_des"), "m", lambda w: w._world(w.balance.zmp_des_m)),
        Column(xy("com_ref"), "m", lambda w: w._world(_plan(w).com_ref_m[_frame(w).k])),
        Column(xy("cp_fb"), "m", lambda w: w._world(w.balance.cp.cp_m)),
        Column(xy("dp_c"), "m", lambda w: w.balance.cp.dp_c_m),
        Column(xy("h_des"), "nms", lambda w: w.balance.cmp.out.h_des_nms),
        Column(xy("zmp_saturated"), "", lambda w: w.balance.cmp.out.saturated),
        Column(xy("left_foot"), "m", lambda w: w._world(_frame(w).feet[0, :2])),
        Column(xy("right_foot"), "m", lambda w: w._world(_frame(w).feet[1, :2])),
    ]
)
"""The walking controller's time-series columns: plan and balance quantities, world frame
(positions translated from plan coordinates by the support frame's offset); cp_ref is the
capture-point reference, dp_c the CP feedback's CMP correction (m) and h_des the desired CAM
(N m s)."""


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
