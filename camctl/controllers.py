"""The controller interface of a trial and the registry of controllers by name."""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np

from camctl.config import CamctlConfig
from camctl.errors import ConfigError
from camctl.robot.model import Robot
from camctl.sim.pd import JointCommand
from camctl.sim.sensors import RobotState, Sensors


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

    def metrics(self) -> dict[str, float]:
        """Scalar outcomes of the controller for metrics.csv (QP statistics, ...)."""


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

    def reset(self, state: RobotState) -> None:
        """Take the initial CoM position as the capture-point reference."""
        self.command.cp_ref_in_world_m[:] = state.com_in_world_m[:2]

    def update(self, state: RobotState) -> JointCommand:
        """The constant initial-pose command."""
        return self.command

    def log_values(self, out: np.ndarray) -> None:
        """No controller columns."""

    def metrics(self) -> dict[str, float]:
        """No controller metrics."""
        return {}


def _walking(
    cfg: CamctlConfig, robot: Robot, sensors: Sensors, q_init: np.ndarray, n_ticks: int
) -> Controller:
    from camctl.cam.controller import CamUpperBody
    from camctl.walker import HoldPose, UpperBody, make_walking_controller

    name = cfg.controller.name
    upper: UpperBody
    if name == "zmp_only":
        upper = HoldPose()
    else:
        hierarchical = name == "hqp_cam"
        upper = CamUpperBody(
            robot, sensors, cfg.controller.cam, hierarchical, cfg.solver.name, q_init, cfg.sim.dt_s
        )
    return make_walking_controller(cfg, robot, sensors, q_init, n_ticks, upper)


ControllerFactory = Callable[[CamctlConfig, Robot, Sensors, np.ndarray, int], Controller]
REGISTRY: dict[str, ControllerFactory] = {
    "stand": lambda cfg, robot, sensors, q_init, n_ticks: StandController(robot, q_init),
    "zmp_only": _walking,
    "qp_cam": _walking,
    "hqp_cam": _walking,
}


def make_controller(
    cfg: CamctlConfig, robot: Robot, sensors: Sensors, q_init_rad: np.ndarray, n_ticks: int
) -> Controller:
    """Build the controller named by ``controller.name``.

    Args:
        cfg: The configuration.
        robot: The loaded robot.
        sensors: The trial's sensors.
        q_init_rad: Initial joint positions and targets (actuator order).
        n_ticks: Ticks of the trial.


    Raises:
        ConfigError: No controller of that name.
    """
    factory = REGISTRY.get(cfg.controller.name)
    if factory is None:
        raise ConfigError(
            "controller.name",
            f"unknown controller '{cfg.controller.name}'; choose one of: {', '.join(REGISTRY)}",
        )
    return factory(cfg, robot, sensors, q_init_rad, n_ticks)
