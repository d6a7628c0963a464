"""A configured push resolved against the scene: a force pulse, or the pendulum's bob."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from camctl.errors import ConfigError
from camctl.push.params import PushConfig, direction_in_world, onset_s
from camctl.push.pendulum import PendulumPush, collision_point_in_world
from camctl.push.pendulum_rig import add_rig, swing
from camctl.push.push import Push
from camctl.push.restitution import bob_solref
from camctl.walking.plan import WalkingParams

if TYPE_CHECKING:
    from camctl.robot.model import SceneEdit

AnyPush = Push | PendulumPush
"""What a trial pushes with: both give ``first_tick``, ``start_tick``, ``end_tick``,
``start_s``, ``apply`` and ``metrics``."""


def push_ticks(push: PushConfig, walking: WalkingParams, dt_s: float) -> tuple[int, int]:
    """The first tick a push changes the simulation (a bob's release), and its nominal end.

    A pulse ends after its duration; a pendulum's nominal end is its onset, where the bob
    reaches its lowest point (it ends where it is caught, which no plan knows).
    """
    onset_tick = round(onset_s(push, walking) / dt_s)
    if push.is_pendulum:
        return onset_tick - swing(push.pendulum, dt_s).ticks, onset_tick
    return onset_tick, onset_tick + round(push.duration_s / dt_s)


def push_of(
    push: PushConfig,
    walking: WalkingParams,
    model: mujoco.MjModel,
    body: int,
    dt_s: float,
    aim: tuple[mujoco.MjData, np.ndarray] | None = None,
) -> AnyPush:
    """The push ``push.*`` configures, at the scene's ticks, its onset resolved on the plan.

    Args:
        push: The push.
        walking: The plan its onset may be a phase of.
        model: The scene (with the rig of a pendulum push).
        body: The MuJoCo body it acts at (a pendulum: the body it strikes in front of).
        dt_s: The tick (s).
        aim: A pendulum's aim: the scene at the trial's start (forwarded), and how far (x, y;
            m) the robot is planned to move from there by the onset. The bob's lowest point
            touches the robot's surface found there, moved by that shift.

    Raises:
        ConfigError: A pendulum that would meet none of the robot's geometry, or whose
            lowest point is in the floor.
    """
    if not push.is_pendulum:
        return Push.from_config(push, walking, dt_s, body)
    if aim is None:
        raise ValueError("a pendulum push is aimed from the scene at the trial's start")
    onset_tick = round(onset_s(push, walking) / dt_s)
    direction = direction_in_world(push)
    direction = np.array([direction[0], direction[1], 0.0]) / math.hypot(*direction[:2])
    point = _aimed_point(push, model, body, direction, aim)
    root = int(model.body_rootid[body])
    return PendulumPush(push.pendulum, direction, onset_tick, model, point, root, dt_s)


def _aimed_point(
    push: PushConfig,
    model: mujoco.MjModel,
    body: int,
    direction: np.ndarray,
    aim: tuple[mujoco.MjData, np.ndarray],
) -> np.ndarray:
    """Where the bob's lowest point touches the robot: found at the start, moved as planned.

    Raises:
        ConfigError: The ray meets none of the robot, or the bob would be in the floor.
    """
    initial, shift_m = aim
    p = push.pendulum
    key = "push.body" if p.strike_height_m == 0.0 else "push.pendulum.strike_height_m"
    point = collision_point_in_world(model, initial, body, p, direction)
    if point is None:
        raise ConfigError(
            key,
            f"a pendulum swung along {np.round(direction, 3).tolist()} at the height of "
            f"'{push.body}' (+ push.pendulum.strike_height_m) meets none of the robot",
        )
    if point[2] < p.radius_m:
        raise ConfigError(
            key, f"the bob's lowest point, {point[2]:.3f} m up, would be in the floor"
        )
    return point + np.array([shift_m[0], shift_m[1], 0.0])


def scene_of(push: PushConfig, dt_s: float) -> SceneEdit | None:
    """What the MuJoCo scene holds beside the robot for a push: the pendulum's rig, or nothing.

    Raises:
        ConfigError: A restitution the bob's contact cannot give.
    """
    if not push.is_pendulum:
        return None
    rig = push.pendulum
    solref = bob_solref(rig, dt_s)
    return lambda spec: add_rig(spec, rig, solref)
