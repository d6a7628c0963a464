"""zmp_only: CP feedback walking with ZMP control; the upper body holds its initial pose."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from camctl.robot.model import Robot
from camctl.walker import HoldPose, WalkingController, make_walking_controller

if TYPE_CHECKING:
    from camctl.config import CamctlConfig


def build(
    cfg: CamctlConfig, robot: Robot, q_init_rad: np.ndarray, n_ticks: int
) -> WalkingController:
    """The walking controller without CAM (``controller=zmp_only``)."""
    return make_walking_controller(cfg, robot, q_init_rad, n_ticks, HoldPose())
