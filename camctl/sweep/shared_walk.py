"""One unpushed walk for controllers that differ only in an upper body at rest.

zmp_only's upper body holds its initial pose; a CAM upper body (qp_cam, hqp_cam) does the
same, exactly, until the first tick whose desired CAM is not zero (``CamUpperBody
.holds_at_rest``). Without a push the walk's h_des may stay zero throughout, and then those
controllers' walks are one walk, bit for bit: the same torques, the same physics, the same
walker state. A sweep over controllers simulates it once and makes each controller's
checkpoint from it (``as_controller``), its own walk only where the CAM was asked for.
"""

from __future__ import annotations

import copy
import dataclasses

import numpy as np

from camctl.config import CamctlConfig
from camctl.controllers.registry import make_controller
from camctl.trial import Trial
from camctl.walker import UpperBody, WalkingController


def differs_in_upper_body_only(a: CamctlConfig, b: CamctlConfig) -> bool:
    """Whether two unpushed configurations differ in nothing but the upper body.

    That is ``controller.name`` and its ``cam``; and the push, which before its onset changes
    nothing (``Trial.branch`` replaces it), but for its scene.
    """
    controller = dataclasses.replace(b.controller, name=a.controller.name, cam=a.controller.cam)
    same_scene = a.push.scene == b.push.scene
    return same_scene and dataclasses.replace(b, controller=controller, push=a.push) == a


def rest_upper_body(trial: Trial, cfg: CamctlConfig) -> UpperBody | None:
    """The upper body of ``cfg``'s controller as it would be at this tick of the trial, or None.

    Not None when ``cfg`` differs from the trial's configuration only in the upper body
    (``differs_in_upper_body_only``), both are walking controllers whose upper bodies hold at
    rest, and h_des has been zero on every tick so far (``WalkingController
    .cam_demand_tick``): each upper body then commanded the initial pose on every tick, and
    the other one is in its rest state.
    """
    walker = trial.controller
    if not (
        differs_in_upper_body_only(trial.cfg, cfg)
        and isinstance(walker, WalkingController)
        and walker.cam_demand_tick is None
    ):
        return None
    other = make_controller(cfg, trial.robot, walker.q_init_rad, trial.n_ticks)
    state = trial.measured.state
    if not (
        isinstance(other, WalkingController)
        and walker.upper_body.holds_at_rest(state)
        and other.upper_body.holds_at_rest(state)
    ):
        return None
    other.upper_body.update(state, np.zeros(2))  # a tick at rest: as after every tick so far
    return other.upper_body


def as_controller(trial: Trial, cfg: CamctlConfig) -> Trial | None:
    """The trial as the same trial of another controller, or None where it would not be.

    Where ``rest_upper_body`` gives that controller's upper body: the copy gets it, and the
    log its columns at their rest values; the walker, the physics and every other column are
    the trial's.

    Args:
        trial: A trial, not pushed so far.
        cfg: The other controller's configuration.
    """
    child = copy.deepcopy(trial)
    own = child.controller
    assert isinstance(own, WalkingController)
    n_own = len(own.upper_body.log_columns)
    upper = rest_upper_body(child, cfg)  # on the copy's robot: one robot in the checkpoint
    if upper is None:
        return None
    rest = np.zeros(len(upper.log_columns))
    upper.log_values(rest)
    child.cfg = cfg
    walker = child.controller
    assert isinstance(walker, WalkingController)
    walker.with_upper_body(upper)
    columns = child.log.columns[: len(child.log.columns) - n_own]
    child.log = child.log.with_columns(
        (*columns, *upper.log_columns), dict(zip(upper.log_columns, rest, strict=True))
    )
    return child
