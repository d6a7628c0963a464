"""The work a sweep hands to its workers: top-level functions, picklable for any executor."""

from __future__ import annotations

import dataclasses
import hashlib
import pickle
from collections import OrderedDict

from camctl.config import CamctlConfig, load_config, with_value
from camctl.metrics import Metric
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


def unpushed_walk(
    overrides: tuple[str, ...], onset_ticks: tuple[int, ...], end_tick: int
) -> tuple[dict[int, bytes], UnpushedWalk]:
    """A walk group's walk without its push (``unpushed``), from t = 0 to ``end_tick``.

    Returns:
        The pickled trial at each onset tick (checkpoints: the push has not acted yet), and
        the walk recorded at every verdict check.
    """
    trial = Trial(unpushed(load_config(list(overrides))))
    walk = trial.judge.recording = UnpushedWalk(trial.judge.every_ticks)
    starts: dict[int, bytes] = {}
    for tick in onset_ticks:
        trial.run(until_tick=tick)
        starts[tick] = _pickled(trial)
    trial.run(until_tick=end_tick)
    return starts, walk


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
