"""The walking controller with a CAM upper body whose QP levels a variant's builder lays out."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from camctl.cam.controller import CamUpperBody, LevelBuilder
from camctl.robot.model import Robot
from camctl.walker import WalkingController, make_walking_controller

if TYPE_CHECKING:
    from camctl.config import CamctlConfig


def build_cam_walking(
    levels: LevelBuilder,
    cfg: CamctlConfig,
    robot: Robot,
    q_init_rad: np.ndarray,
    n_ticks: int,
) -> WalkingController:
    """Walking with the CAM upper body solving the stack ``levels`` lays out every tick."""
    c = cfg.controller
    upper = CamUpperBody(robot, c.cam, levels, cfg.solver.name, q_init_rad, cfg.sim.dt_s)
    return make_walking_controller(cfg, robot, q_init_rad, n_ticks, upper)
