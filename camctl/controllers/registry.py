"""Every name ``controller.name`` accepts: a variant is a module beside this one and a line here.

The registry names each variant's module; the module is imported when a trial builds the
controller, so that naming the controllers (the schema's ``controller.name`` names this
registry, ``camctl.validation`` reads its keys) imports none of them, nor MuJoCo or Pinocchio.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

from camctl.errors import ConfigError

if TYPE_CHECKING:
    import numpy as np

    from camctl.controllers import Controller, ControllerFactory
    from camctl.robot.model import Robot
    from camctl.schema import CamctlConfig

REGISTRY: dict[str, str] = {
    "stand": "camctl.controllers.stand",
    "zmp_only": "camctl.controllers.zmp_only",
    "qp_cam": "camctl.controllers.qp_cam",
    "hqp_cam": "camctl.controllers.hqp_cam",
    "busy_arms": "camctl.controllers.busy_arms",
    "zmp_step": "camctl.controllers.zmp_only",
    "hqp_cam_step": "camctl.controllers.hqp_cam",
}
"""Controller name -> the module whose ``build`` (a ``ControllerFactory``) makes it. The ``*_step``
variants are their base controller's module with ``walking.step_adjustment.enabled`` (their
preset sets it)."""


def controller_factory(name: str) -> ControllerFactory:
    """The ``build`` function of a registered controller, importing its module.

    Raises:
        ConfigError: No controller of that name.
    """
    if name not in REGISTRY:
        raise ConfigError(
            "controller.name", f"unknown name '{name}'; choose one of: {', '.join(REGISTRY)}"
        )
    factory: ControllerFactory = importlib.import_module(REGISTRY[name]).build
    return factory


def make_controller(
    cfg: CamctlConfig, robot: Robot, q_init_rad: np.ndarray, n_ticks: int
) -> Controller:
    """Build the controller named by ``controller.name``.

    Args:
        cfg: The configuration.
        robot: The loaded robot.
        q_init_rad: Initial joint positions and targets (actuator order).
        n_ticks: Ticks of the trial.

    Raises:
        ConfigError: No controller of that name.
    """
    return controller_factory(cfg.controller.name)(cfg, robot, q_init_rad, n_ticks)
