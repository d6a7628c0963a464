"""The HQP tasks and limits on the CAM joints' velocities q_dot (rad/s), one module each.

A part is built once from the ``CamSetup`` and computes, every tick, its ``Task`` (A, b,
weight) or its limit from the ``CamTick``. A new part is a module here with such a class and
one line in ``registry.py``; a level builder (``camctl.controllers``) then lists it by name.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from camctl.cam.params import CamParams
from camctl.hqp import Item
from camctl.robot.model import Robot
from camctl.sim.sensors import ModelState


@dataclass(frozen=True, slots=True)
class CamSetup:
    """What the parts are built from.

    Attributes:
        robot: The loaded robot.
        params: Weights, gains, bounds and tolerance (``controller.cam``).
        pin_v: The CAM joints' columns in Pinocchio's v (``CAM_JOINTS`` order).
        q_init_rad: The CAM joints' initial positions (``CAM_JOINTS`` order).
        q_init_joints_rad: Every actuated joint's initial position (actuator order).
    """

    robot: Robot
    params: CamParams
    pin_v: np.ndarray
    q_init_rad: np.ndarray
    q_init_joints_rad: np.ndarray


@dataclass(frozen=True, slots=True)
class CamTick:
    """What the parts read every tick.

    Attributes:
        state: This tick's model state.
        h_des_nms: The desired CAM in x and y (N m s), world axes.
        q_cmd_rad: The CAM joints' commanded positions before this tick's step (rad).
    """

    state: ModelState
    h_des_nms: np.ndarray
    q_cmd_rad: np.ndarray


class CamPart(Protocol):
    """A task or a limit on q_dot, recomputed from each tick (its arrays rewritten in place).

    Attributes:
        vanishes_at_rest: Its target is exactly zero (a limit: admits zero) whenever h_des = 0
            and q_cmd = q_init, so q_dot = 0 meets it at zero cost there.
    """

    vanishes_at_rest: bool

    def compute(self, tick: CamTick) -> Item:
        """This tick's task or limit."""
