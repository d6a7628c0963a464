"""Fake sweep executors: trials that run nothing, their outcome from a known threshold."""

import itertools
import math

from camctl.sweep.trial_log import KEPT_METRICS


def kept_row(survived: bool) -> dict:
    """What ``run_value`` returns, all None but the outcome."""
    outcome = "survived" if survived else "fell"
    return {**dict.fromkeys(KEPT_METRICS), "survived": survived, "outcome": outcome}


def threshold_row(force_n: float, threshold_n: float) -> dict:
    """``kept_row`` of a trial that survives up to the threshold; a fall above it comes the
    later the nearer the force is: a residual of 1 mm per N above the threshold diverging at
    3/s to 0.3 m (the law ``fall_times`` assumes, its zero at the threshold)."""
    row = kept_row(force_n <= threshold_n)
    if not row["survived"]:
        after_s = math.log(0.3 / (1e-3 * (force_n - threshold_n))) / 3.0
        row.update(push_start_s=7.5, fall_time_s=7.5 + after_s)
    return row


def walked(args) -> tuple:
    """What ``unpushed_walk`` returns: per member, a checkpoint per onset tick (and no walk)."""
    members, onset_ticks, _ = args
    return [{tick: b"state" for tick in onset_ticks} for _ in members], [None] * len(members)


class ThresholdExecutor:
    """Runs nothing: a trial survives iff its force is at most the cell's threshold.

    The walk groups' walks return a checkpoint b"state" per onset and no walk.

    Finishes one call per ``wait``, oldest first, and records how many were in flight.
    """

    workers = 2

    def __init__(self, thresholds):
        self.thresholds = thresholds
        self.queue = []
        self.keys = itertools.count()
        self.max_in_flight = 0

    def submit(self, fn, *args):
        self.queue.append((next(self.keys), fn, args))
        self.max_in_flight = max(self.max_in_flight, len(self.queue))
        return self.queue[-1][0]

    def wait(self):
        key, fn, args = self.queue.pop(0)
        if fn.__name__ == "unpushed_walk":
            return [(key, walked(args))]
        overrides, searched, force, start, _ = args
        assert searched == "push.force_n"
        assert start == b"state"  # every trial branches from its cell's checkpoint
        scale = next(o for o in overrides if o.startswith("robot.foot_scale="))
        return [(key, threshold_row(force, self.thresholds[scale]))]

    def close(self):
        pass
