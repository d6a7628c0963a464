"""The CAM upper body: a stack of QP levels over the 8 CAM joints, laid out by a variant.

The variants (``camctl.controllers.qp_cam``: eq. 12; ``hqp_cam``: eqs. 13-14) are level
builders: functions of this tick's ``CamTasks`` that return the levels. Each tick: A_cam = the
x, y angular rows of Pinocchio's centroidal momentum matrix (the sensors' one pass) at the CAM
joints' columns, or the authors' mass-matrix formula (``controller.cam.a_cam``, see
``camctl.cam.a_cam``); q_dot_init = K_init (q_init - q_cmd); bounds clamp(K_q (q_lim - q_cmd),
-v, v); the variant's stack solved with the configured backend; q_cmd += q_dot* dt; q_cmd and
q_dot* go to the upper-body PD.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from camctl.cam.a_cam import AuthorsCmm
from camctl.cam.params import CamParams, soft_limits_rad
from camctl.errors import ConfigError
from camctl.hqp import Task, solve_stack
from camctl.hqp.daqp_level import DaqpLevel
from camctl.hqp.stack import check_solver
from camctl.robot.joints import CAM_JOINTS
from camctl.robot.model import Robot
from camctl.sim.pd import JointCommand
from camctl.sim.sensors import ModelState

CAM_LOG_COLUMNS: tuple[str, ...] = (
    "cam_des_x_nms",
    "cam_des_y_nms",
    "cam_cmd_x_nms",
    "cam_cmd_y_nms",
    "cam_tolerance_nms",
    *(f"q_cmd_{name.removesuffix('_Joint')}_rad" for name in CAM_JOINTS),
)


@dataclass(frozen=True, slots=True)
class CamTasks:
    """This tick's tasks on the CAM joints' velocities q_dot (rad/s), for a level builder.

    The arrays are the controller's own, rewritten in place every tick.

    Attributes:
        a_cam: A_cam, the x and y rows of the centroidal momentum matrix at the CAM joints'
            columns (N m s per rad/s), shape (2, 8).
        h_des_nms: The desired CAM h_des in x and y (N m s), world axes.
        pose_return: q_dot ~ q_dot_init = K_init (q_init - q_cmd), weight w_init.
        posture: The regulariser q_dot ~ 0, weight w_q; lower levels do not preserve it.
    """

    a_cam: np.ndarray
    h_des_nms: np.ndarray
    pose_return: Task
    posture: Task

    def cam(self, weight: float, tolerance: float | None) -> Task:
        """The CAM task A_cam q_dot ~ h_des with a weight and a tolerance (N m s)."""
        return Task(self.a_cam, self.h_des_nms, weight, tolerance)


LevelBuilder = Callable[[CamTasks, CamParams], list[list[Task]]]
"""levels(tasks, params): a variant's stack, highest priority first; the CAM task comes first
in the first level (its tolerance is logged as ``cam_tolerance_nms``)."""


class CamUpperBody:
    """The CAM upper body: the stack a variant's ``LevelBuilder`` lays out, solved every tick.

    Args:
        robot: The loaded robot.
        params: Weights, gains, bounds and tolerance.
        levels: The variant's level builder.
        solver: qpsolvers backend name.
        q_init_rad: Initial joint positions (actuator order); the CAM joints return to them.
        dt_s: Tick.

    Raises:
        ConfigError: A soft range missing or reversed, or a backend that is not installed.
    """

    log_columns = CAM_LOG_COLUMNS

    def __init__(
        self,
        robot: Robot,
        params: CamParams,
        levels: LevelBuilder,
        solver: str,
        q_init_rad: np.ndarray,
        dt_s: float,
    ) -> None:
        try:
            check_solver(solver)
        except Exception as exc:
            raise ConfigError("solver.name", str(exc)) from exc
        self.params = params
        self.levels = levels
        self.solver = solver
        self.dt = dt_s
        jm = robot.joints
        self.idx = jm.groups.cam
        self.pin_v = jm.pin_v[self.idx]
        self._authors_cmm = (
            AuthorsCmm(robot.pin_model, jm.pin_q, self.pin_v) if params.a_cam == "authors" else None
        )
        self.q_min, self.q_max = soft_limits_rad(params)
        n = len(self.idx)
        self.q_init = q_init_rad[self.idx].copy()
        self.q_cmd = self.q_init.copy()
        self.qd_cmd = np.zeros(n)
        self.cam_cmd = np.zeros(2)
        self.h_des = np.zeros(2)
        self.tolerance = 0.0
        # The QP data, rewritten in place every tick; the tasks below hold these arrays.
        self._A = np.zeros((2, n))
        self._qd_init = np.zeros(n)
        self._lb = np.zeros(n)
        self._ub = np.zeros(n)
        self.tasks = CamTasks(
            a_cam=self._A,
            h_des_nms=self.h_des,
            pose_return=Task(None, self._qd_init, params.w_init),
            posture=Task(None, np.zeros(n), params.w_q, None),
        )
        self._workspace: list[DaqpLevel] = []  # the native backend's buffers, one per level
        self.failures = 0
        self.solve_times_s: list[float] = []
        self.update_time_s = 0.0
        self.recorder: Callable[[list[list[Task]], np.ndarray, np.ndarray], None] | None = None
        """Called with (levels, lb, ub) before each solve when set (benchmarks record the QPs).
        The arrays are rewritten in place every tick: a recorder that keeps them copies them."""

    def update(self, state: ModelState, h_des_nms: np.ndarray, command: JointCommand) -> None:
        """Solve this tick's QP or HQP and write q_cmd, q_dot* into the command."""
        start = time.perf_counter()
        p = self.params
        A, h, q_cmd = self._A, self.h_des, self.q_cmd
        if self._authors_cmm is None:
            np.take(state.cmm[3:5], self.pin_v, axis=1, out=A)
        else:
            A[:] = self._authors_cmm.rows_xy(state.q_rad, state.base_rot_in_world)
        h[:] = h_des_nms
        qd_init = self._qd_init
        np.subtract(self.q_init, q_cmd, out=qd_init)
        qd_init *= p.k_init_per_s
        v = p.velocity_limit_rad_s
        lb, ub = self._lb, self._ub
        for bound, q_lim in ((lb, self.q_min), (ub, self.q_max)):
            np.subtract(q_lim, q_cmd, out=bound)
            bound *= p.k_q_per_s
            # minimum/maximum: np.clip's result at a fraction of its cost on 8 values
            np.minimum(np.maximum(bound, -v, out=bound), v, out=bound)
        levels = self.levels(self.tasks, p)
        self.tolerance = levels[0][0].tolerance or 0.0
        if self.recorder is not None:
            self.recorder(levels, lb, ub)
        result = solve_stack(
            levels, lb, ub, solver=self.solver, initvals=self.qd_cmd, workspace=self._workspace
        )
        self.solve_times_s.append(result.solve_time_s)
        if not result.success:
            self.failures += 1
        if result.levels[0].found:
            self.qd_cmd[:] = result.x
        elif p.on_failure == "zero":
            self.qd_cmd[:] = 0.0
        self.q_cmd += self.qd_cmd * self.dt
        self.cam_cmd[:] = A @ self.qd_cmd
        command.q_des_rad[self.idx] = self.q_cmd
        command.qd_des_rad_s[self.idx] = self.qd_cmd
        self.update_time_s += time.perf_counter() - start

    def log_values(self, out: np.ndarray) -> None:
        """Desired and commanded CAM, the tolerance and the 8 joint commands."""
        out[0:2] = self.h_des
        out[2:4] = self.cam_cmd
        out[4] = self.tolerance
        out[5:13] = self.q_cmd

    def metrics(self) -> dict[str, float]:
        """QP failures, solve-time statistics (us) and the total CAM update time (s)."""
        times = np.array(self.solve_times_s) * 1e6
        return {
            "cam_update_s": self.update_time_s,
            "qp_failures": float(self.failures),
            "qp_solve_us_mean": float(times.mean()) if len(times) else math.nan,
            "qp_solve_us_p99": float(np.percentile(times, 99)) if len(times) else math.nan,
        }
