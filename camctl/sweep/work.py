"""The work a sweep hands to its workers: top-level functions, picklable for any executor."""

from __future__ import annotations

import pickle

from camctl.config import load_config
from camctl.sweep.trial_log import KEPT_METRICS
from camctl.trial import Trial


def checkpoint(overrides: tuple[str, ...]) -> bytes:
    """A cell's trial simulated up to its push start, pickled (the push force is irrelevant)."""
    cfg = load_config([*overrides, "push.force_n=0"])
    trial = Trial(cfg)
    trial.run(until_tick=trial.push.start_tick)
    return pickle.dumps(trial)


def run_force(overrides: tuple[str, ...], force_n: float, start: bytes | None) -> dict[str, object]:
    """One trial of a cell at one push force, from the cell's checkpoint when given.

    Returns:
        The metrics a sweep keeps (``KEPT_METRICS``).
    """
    cfg = load_config([*overrides, f"push.force_n={force_n}"])
    trial = pickle.loads(start).branch(cfg) if start is not None else Trial(cfg)
    metrics = trial.run().result().metrics
    return {k: metrics.get(k) for k in KEPT_METRICS}
