"""The CAM upper body: a stack of QP levels over the 8 CAM joints, laid out by a variant.

Every tick the variant's level builder (``camctl.controllers.qp_cam``: eq. 12; ``hqp_cam``:
eqs. 13-14) lists parts (``camctl.cam.tasks``: the CAM task, the pose return, the posture
regulariser, the velocity limit, the hand task) in levels, each part built when first listed and
computing its task or limit from the ``CamTick`` when asked; the stack is solved with the
configured backend; q_cmd += q_dot* dt; q_cmd and q_dot* go to the upper-body PD. At rest
(h_des = 0, the joints never moved from their initial pose) the solution is q_dot* = 0 without
solving (``CamUpperBody.holds_at_rest``), so until the first CAM demand the upper body is the
initial pose's hold exactly, as zmp_only's.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from camctl.cam.on_failure import FAILURE_POLICIES
from camctl.cam.params import CamParams, soft_limits_rad
from camctl.cam.tasks import CamPart, CamSetup, CamTick
from camctl.cam.tasks.registry import PARTS
from camctl.errors import ConfigError
from camctl.hqp import Item, Limit, Task, solve_stack
from camctl.hqp.daqp_level import DaqpLevel
from camctl.hqp.stack import check_solver
from camctl.log_spec import Column, LogSpec, xy
from camctl.robot.joints import CAM_JOINTS
from camctl.robot.model import Robot
from camctl.sim.sensors import ModelState
from camctl.walker import UpperBodyCommand


class CamParts:
    """This tick's tasks and limits by their ``PARTS`` names, for a level builder.

    Each part is computed when it is first asked for in the tick, so a part that no level
    lists costs nothing.
    """

    __slots__ = ("_items", "_part", "_tick")

    def __init__(self, part: Callable[[str], CamPart], tick: CamTick) -> None:
        self._part, self._tick = part, tick
        self._items: dict[str, Item] = {}

    def _item(self, name: str) -> Item:
        """The part called ``name``, computed for this tick once."""
        item = self._items.get(name)
        if item is None:
            item = self._items[name] = self._part(name).compute(self._tick)
        return item

    def task(self, name: str) -> Task:
        """The task called ``name``."""
        item = self._item(name)
        assert isinstance(item, Task), f"part '{name}' is a limit, not a task"
        return item

    def limit(self, name: str) -> Limit:
        """The limit called ``name``."""
        item = self._item(name)
        assert not isinstance(item, Task), f"part '{name}' is a task, not a limit"
        return item


LevelBuilder = Callable[[CamParts, CamParams], list[list[Item]]]
"""levels(parts, params): a variant's stack, highest priority first, listing the CAM task (or a
``Task.relaxed`` copy of it: its tolerance is logged as ``cam_tolerance_nms``)."""


def _tolerance_of(cam: Task, levels: list[list[Item]]) -> float:
    """The tolerance the stack gives the CAM task (N m s).

    Found by its target array, which a relaxed copy shares; 0 when the task is strict, a
    regulariser or not in the stack.
    """
    listed = (t for level in levels for t in level if isinstance(t, Task) and t.b is cam.b)
    return next(listed, cam).tolerance or 0.0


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
        self.params, self.levels, self.solver, self.dt = params, levels, solver, dt_s
        self.idx = robot.joints.groups.cam
        setup = CamSetup(
            robot,
            params,
            robot.joints.pin_v[self.idx],
            q_init_rad[self.idx].copy(),
            q_init_rad.copy(),
        )
        soft_limits_rad(params)  # a soft range missing or reversed is refused here
        self._setup = setup
        self.parts: dict[str, CamPart] = {}
        """The parts built so far, by ``PARTS`` name (``part``)."""
        self.q_cmd = setup.q_init_rad.copy()
        self.qd_cmd = np.zeros(len(self.idx))
        self.command = UpperBodyCommand(self.idx, self.q_cmd, self.qd_cmd)
        """What ``update`` returns: q_cmd and q_dot* of the CAM joints (the same arrays)."""
        self.cam_cmd = np.zeros(2)
        self.h_des = np.zeros(2)
        self.tolerance = 0.0
        self._workspace: list[DaqpLevel] = []  # the native backend's buffers, one per level
        self.failures = 0
        self._on_failure = FAILURE_POLICIES[params.on_failure]
        self.solve_times_s: list[float] = []
        self.log_columns = CAM_LOG.headers
        self._rest: tuple[bool, float] | None = None  # (holds_at_rest, its tolerance), once known
        self.recorder: Callable[[list[list[Item]]], None] | None = None
        """Called with the levels before each solve when set (benchmarks record the QPs). Their
        arrays are rewritten in place every tick: a recorder that keeps them copies them."""

    def part(self, name: str) -> CamPart:
        """The part called ``name``, built when first asked for.

        A part that no level lists costs nothing, not even its setup.

        Raises:
            KeyError: No part of ``PARTS`` has this name.
        """
        part = self.parts.get(name)
        if part is None:
            if name not in PARTS:
                raise KeyError(f"no CAM part '{name}'; parts: {', '.join(PARTS)}")
            part = self.parts[name] = PARTS[name](self._setup)
        return part

    def holds_at_rest(self, state: ModelState) -> bool:
        """Whether h_des = 0 at the initial pose, at rest, is answered by q_dot* = 0 exactly.

        True when every part the stack lists vanishes there (``CamPart.vanishes_at_rest``):
        q_dot = 0 then meets every level at zero cost, and with the regulariser it is the one
        solution. Found once, from the stack laid out at a rest tick of ``state``.
        """
        if self._rest is None:
            parts = CamParts(self.part, CamTick(state, np.zeros(2), self._setup.q_init_rad))
            levels = self.levels(parts, self.params)
            vanish = all(part.vanishes_at_rest for part in self.parts.values())
            self._rest = (vanish, _tolerance_of(parts.task("cam"), levels))
        return self._rest[0]

    def _resting(self, state: ModelState) -> bool:
        """h_des = 0 with the joints never moved (q_cmd = q_init, q_dot* = 0), and it holds."""
        return (
            not self.h_des.any()
            and not self.qd_cmd.any()
            and np.array_equal(self.q_cmd, self._setup.q_init_rad)
            and self.holds_at_rest(state)
        )

    def update(self, state: ModelState, h_des_nms: np.ndarray) -> UpperBodyCommand:
        """Solve this tick's QP or HQP; q_cmd and q_dot* of the CAM joints (rad, rad/s).

        At rest (``_resting``) the solution is q_dot* = 0, as the stack's: nothing is solved.
        """
        self.h_des[:] = h_des_nms
        if self._resting(state):
            assert self._rest is not None
            self.tolerance = self._rest[1]
            self.cam_cmd[:] = 0.0
            return self.command
        tick = CamTick(state, self.h_des, self.q_cmd)
        parts = CamParts(self.part, tick)
        levels = self.levels(parts, self.params)
        self.tolerance = _tolerance_of(parts.task("cam"), levels)
        if self.recorder is not None:
            self.recorder(levels)
        result = solve_stack(
            levels, solver=self.solver, initvals=self.qd_cmd, workspace=self._workspace
        )
        self.solve_times_s.append(result.solve_time_s)
        if not result.success:
            self.failures += 1
        if result.levels[0].found:
            self.qd_cmd[:] = result.x
        else:
            self._on_failure(self.qd_cmd)
        self.q_cmd += self.qd_cmd * self.dt
        self.cam_cmd[:] = parts.task("cam").values(self.qd_cmd)
        return self.command

    def log_values(self, out: np.ndarray) -> None:
        """The upper body's time-series columns (``CAM_LOG``)."""
        CAM_LOG.write(self, out)

    def metrics(self) -> dict[str, float]:
        """QP failures and solve-time statistics (us)."""
        times = np.array(self.solve_times_s) * 1e6
        return {
            "qp_failures": float(self.failures),
            "qp_solve_us_mean": float(times.mean()) if len(times) else math.nan,
            "qp_solve_us_p99": float(np.percentile(times, 99)) if len(times) else math.nan,
        }


CAM_LOG: LogSpec[CamUpperBody] = LogSpec(
    [
        Column(xy("cam_des"), "nms", lambda u: u.h_des),
        Column(xy("cam_cmd"), "nms", lambda u: u.cam_cmd),
        Column(("cam_tolerance",), "nms", lambda u: u.tolerance),
        Column(
            tuple(f"q_cmd_{name.removesuffix('_Joint')}" for name in CAM_JOINTS),
            "rad",
            lambda u: u.q_cmd,
        ),
    ]
)
"""The CAM upper body's columns: desired and commanded CAM (N m s, world axes), the HQP
tolerance (N m s) and the CAM joints' commanded positions (rad)."""
