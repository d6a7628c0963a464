"""The controller interface of a trial and the registry of controllers by name."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from camctl.config import CamctlConfig
from camctl.errors import ConfigError
from camctl.robot.model import Robot
from camctl.sim.sensors import RobotState


@dataclass(slots=True)
class JointCommand:
    """Joint-level targets for the PD, in actuator order, overwritten in place every tick.

    Attributes:
        q_des_rad: Desired joint positions.
        qd_des_rad_s: Desired joint velocities.
        tau_ff_nm: Feed-forward torques added to the PD output.
        cp_ref_in_world_m: The controller's capture-point reference (x, y), for logging and metrics.
    """

    q_des_rad: np.ndarray
    qd_des_rad_s: np.ndarray
    tau_ff_nm: np.ndarray
    cp_ref_in_world_m: np.ndarray

    @classmethod
    def zeros(cls, n: int) -> JointCommand:
        """A command for n joints, all zero."""
        return cls(np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(2))


class Controller(Protocol):
    """What the trial loop calls every tick.

    Attributes:
        log_columns: Names (with units) of the controller's own time-series columns.
    """

    log_columns: tuple[str, ...]

    def reset(self, state: RobotState) -> None:
        """Initialise from the first measured state."""

    def update(self, state: RobotState) -> JointCommand:
        """The joint command for this tick."""

    def log_values(self, out: np.ndarray) -> None:
        """Write the current values of ``log_columns`` into out."""


class StandController:
    """Hold the initial pose under joint PD: no balance control at all.

    Args:
        robot: The loaded robot.
    """

    log_columns: tuple[str, ...] = ()

    def __init__(self, robot: Robot) -> None:
        self._command = JointCommand.zeros(robot.joints.n)
        self._command.q_des_rad[:] = robot.q_keyframe[robot.joints.mj_qpos]

    def reset(self, state: RobotState) -> None:
        """Take the initial CoM position as the capture-point reference."""
        self._command.cp_ref_in_world_m[:] = state.com_in_world_m[:2]

    def update(self, state: RobotState) -> JointCommand:
        """The constant initial-pose command."""
        return self._command

    def log_values(self, out: np.ndarray) -> None:
        """No controller columns."""


ControllerFactory = Callable[[CamctlConfig, Robot], Controller]
REGISTRY: dict[str, ControllerFactory] = {
    "stand": lambda cfg, robot: StandController(robot),
}


def make_controller(cfg: CamctlConfig, robot: Robot) -> Controller:
    """Build the controller named by ``controller.name``.

    Raises:
        ConfigError: No controller of that name.
    """
    factory = REGISTRY.get(cfg.controller.name)
    if factory is None:
        raise ConfigError(
            "controller.name",
            f"unknown controller '{cfg.controller.name}'; choose one of: {', '.join(REGISTRY)}",
        )
    return factory(cfg, robot)
