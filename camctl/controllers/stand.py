"""stand: hold the initial pose under joint PD, no balance control (a baseline and a test rig)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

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
    """

    log_columns: tuple[str, ...] = ()

    def __init__(self, robot: Robot, q_init_rad: np.ndarray) -> None:
        self.command = JointCommand.zeros(robot.joints.n)
        self.command.q_des_rad[:] = q_init_rad

    def reset(self, state: ModelState) -> None:
        """Take the initial CoM position as the capture-point reference."""
        self.command.cp_ref_in_world_m[:] = state.com_in_world_m[:2]

    def update(self, state: ModelState) -> JointCommand:
        """The constant initial-pose command."""
        return self.command

    def log_values(self, out: np.ndarray) -> None:
        """No controller columns."""

    def metrics(self) -> dict[str, float]:
        """No controller metrics."""
        return {}


def build(cfg: CamctlConfig, robot: Robot, q_init_rad: np.ndarray, n_ticks: int) -> StandController:
    """The stand controller (``controller=stand``)."""
    return StandController(robot, q_init_rad)
