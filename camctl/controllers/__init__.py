"""The controller interface of a trial; ``registry.py`` builds one by name.

A controller variant is a module of this package with a ``build`` function (a
``ControllerFactory``) and one line in ``registry.py``; ``controller.name`` accepts exactly the
registry's names.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    import numpy as np

    from camctl.robot.model import Robot
    from camctl.schema import CamctlConfig
    from camctl.sim.pd import JointCommand
    from camctl.sim.sensors import ModelState


class Controller(Protocol):
    """What the trial loop calls every tick.

    Attributes:
        log_columns: Names (with units) of the controller's own time-series columns.
    """

    log_columns: tuple[str, ...]

    def reset(self, state: ModelState) -> None:
        """Initialise from the first measured state."""

    def update(self, state: ModelState) -> JointCommand:
        """The joint command for this tick."""

    def log_values(self, out: np.ndarray) -> None:
        """Write the current values of ``log_columns`` into out."""

    def metrics(self) -> dict[str, float]:
        """Scalar outcomes of the controller for metrics.csv (QP statistics, ...)."""


ControllerFactory = Callable[["CamctlConfig", "Robot", "np.ndarray", int], Controller]
"""build(cfg, robot, q_init_rad, n_ticks): a controller variant's constructor."""
