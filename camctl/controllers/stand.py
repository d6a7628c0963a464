"""stand: hold the initial pose under joint PD, no balance control (a baseline and a test rig)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from camctl.log_spec import Column, LogSpec, xy
from camctl.robot.model import Robot
from camctl.sim.pd import JointCommand
from camctl.sim.sensors import ModelState

if TYPE_CHECKING:
    from camctl.config import CamctlConfig


class StandController:
    """Hold the initial pose under joint PD: no balance control at all.

    Args:
        robot: The loaded robot.
        q_init_rad: Initial joint targets (actuator order).

    Attributes:
        command: The command returned every tick; a script may move its targets between ticks.
        cp_ref_in_world_m: The capture-point reference (x, y; m) the trial logs: the initial CoM.
    """

    def __init__(self, robot: Robot, q_init_rad: np.ndarray) -> None:
        self.command = JointCommand.zeros(robot.joints.n)
        self.command.q_des_rad[:] = q_init_rad
        self.cp_ref_in_world_m = np.zeros(2)
        self.log_columns = STAND_LOG.headers

    def reset(self, state: ModelState) -> None:
        """Take the initial CoM position as the capture-point reference."""
        self.cp_ref_in_world_m[:] = state.com_in_world_m[:2]

    def update(self, state: ModelState) -> JointCommand:
        """The constant initial-pose command."""
        return self.command

    def log_values(self, out: np.ndarray) -> None:
        """The controller's time-series columns (``STAND_LOG``)."""
        STAND_LOG.write(self, out)

    def metrics(self) -> dict[str, float]:
        """No controller metrics."""
        return {}


STAND_LOG: LogSpec[StandController] = LogSpec(
    [Column(xy("cp_ref"), "m", lambda c: c.cp_ref_in_world_m)]
)
"""The stand controller's column: its capture-point reference, the initial CoM (world, m)."""


def build(cfg: CamctlConfig, robot: Robot, q_init_rad: np.ndarray, n_ticks: int) -> StandController:
    """The stand controller (``controller=stand``)."""
    return StandController(robot, q_init_rad)
