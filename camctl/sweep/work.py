"""The work a sweep hands to its workers: top-level functions, picklable for any executor."""

from __future__ import annotations

import dataclasses
import hashlib
import pickle
from collections import OrderedDict

from camctl.config import CamctlConfig, load_config, with_value
from camctl.metrics import Metric
from camctl.sweep.shared_walk import as_controller, rest_upper_body
from camctl.sweep.trial_log import KEPT_METRICS
from camctl.trial import Trial
from camctl.verdict.unpushed import UnpushedWalk

CHECKPOINTS_KEPT = 4
"""Checkpoints a worker process keeps unpickled (the cells it is working on)."""
_checkpoints: OrderedDict[bytes, Trial] = OrderedDict()  # digest -> the unpickled checkpoint


def checkpoint_of(start: bytes) -> Trial:
    """The trial a pickled checkpoint holds, unpickled once per worker process.

    Unpickling a checkpoint (its robot, MuJoCo and Pinocchio models) costs about five times
    what ``Trial.branch`` copying it does, and a cell's trials all branch from the same one.
    The kept trial is never advanced: only its branches are.
    """
    digest = hashlib.blake2b(start, digest_size=16).digest()
    trial = _checkpoints.get(digest)
    if trial is None:
        trial = _checkpoints[digest] = pickle.loads(start)
        while len(_checkpoints) > CHECKPOINTS_KEPT:
            _checkpoints.popitem(last=False)
    _checkpoints.move_to_end(digest)
    return trial


def _pickled(trial: Trial) -> bytes:
    """The trial pickled as a checkpoint: without the walk its judge is recording."""
    recording, trial.judge.recording = trial.judge.recording, None
    try:
        return pickle.dumps(trial)
    finally:
        trial.judge.recording = recording


def unpushed(cfg: CamctlConfig) -> CamctlConfig:
    """The configuration without its push's magnitude (``PushConfig.without_magnitude``)."""
    return dataclasses.replace(cfg, push=cfg.push.without_magnitude())


Walks = tuple[list[dict[int, bytes]], list[UnpushedWalk]]
"""Each member's pickled trial by onset tick (its checkpoints), and each member's walk."""


def unpushed_walk(
    members: tuple[tuple[str, ...], ...], onset_ticks: tuple[int, ...], end_tick: int
) -> Walks:
    """A walk group's walks without their push (``unpushed``), from t = 0 to ``end_tick``.

    The first member's walk is simulated; every other member (another controller) shares it
    where it is that member's walk exactly (``shared_walk.as_controller``, at every onset and
    at the end), and is simulated on its own where it is not.

    Args:
        members: The overrides of one cell per controller of the group.
        onset_ticks: The ticks to keep a checkpoint at.
        end_tick: The walk's last tick.

    Returns:
        Per member: the pickled trial at each onset tick (checkpoints: the push has not acted
        yet), and the walk recorded at every verdict check.
    """
    cfgs = [unpushed(load_config(list(o))) for o in members]
    trial = Trial(cfgs[0])
    walk = trial.judge.recording = UnpushedWalk(trial.judge.every_ticks)
    starts: list[dict[int, bytes] | None] = [{} for _ in cfgs]
    for tick in onset_ticks:
        trial.run(until_tick=tick)
        for i, cfg in enumerate(cfgs):
            other = trial if i == 0 else as_controller(trial, cfg)
            held = starts[i]
            starts[i] = None if held is None or other is None else {**held, tick: _pickled(other)}
    trial.run(until_tick=end_tick)
    kept, walks = [starts[0] or {}], [walk]
    for held, cfg, overrides in zip(starts[1:], cfgs[1:], members[1:], strict=True):
        if held is not None and rest_upper_body(trial, cfg) is not None:
            kept.append(held)
            walks.append(walk)
        else:  # the CAM was asked for: that controller's walk is its own
            own_starts, own_walks = unpushed_walk((overrides,), onset_ticks, end_tick)
            kept.append(own_starts[0])
            walks.append(own_walks[0])
    return kept, walks


def run_value(
    overrides: tuple[str, ...],
    key: str,
    value: float,
    start: bytes | None,
    walk: UnpushedWalk | None = None,
) -> dict[str, Metric | None]:
    """One trial of a cell with ``key`` set to ``value``, from the cell's checkpoint when given.

    Args:
        overrides: The cell's overrides.
        key: The searched key.
        value: Its value.
        start: The pickled trial at the push onset (``unpushed_walk``), or None for a trial
            from t = 0.
        walk: The unpushed walk the early survival compares with, if any.

    Returns:
        The metrics a sweep keeps (``KEPT_METRICS``), None for those of a group the trial's
        controller does not have.

    Raises:
        UnknownMetricError: A kept metric that a group the trial has did not give.
    """
    cfg = with_value(load_config(list(overrides)), key, value)
    trial = checkpoint_of(start).branch(cfg) if start is not None else Trial(cfg)
    trial.judge.unpushed = walk
    return trial.run().result().metrics.pick(KEPT_METRICS)
