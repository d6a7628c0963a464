"""The work a sweep hands to its workers: top-level functions, picklable for any executor."""

from __future__ import annotations

import pickle

from camctl.config import load_config, with_value
from camctl.metrics import Metric
from camctl.sweep.trial_log import KEPT_METRICS
from camctl.trial import Trial


def checkpoint(overrides: tuple[str, ...]) -> bytes:
    """A cell's trial simulated up to its push onset, pickled (the push has not acted yet)."""
    trial = Trial(load_config(list(overrides)))
    trial.run(until_tick=trial.push.start_tick)
    return pickle.dumps(trial)


def run_value(
    overrides: tuple[str, ...], key: str, value: float, start: bytes | None
) -> dict[str, Metric | None]:
    """One trial of a cell with ``key`` set to ``value``, from the cell's checkpoint when given.

    Returns:
        The metrics a sweep keeps (``KEPT_METRICS``), None for those of a group the trial's
        controller does not have.

    Raises:
        UnknownMetricError: A kept metric that a group the trial has did not give.
    """
    cfg = with_value(load_config(list(overrides)), key, value)
    trial = pickle.loads(start).branch(cfg) if start is not None else Trial(cfg)
    return trial.run().result().metrics.pick(KEPT_METRICS)
