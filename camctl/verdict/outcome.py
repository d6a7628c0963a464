"""The three outcomes of a trial and a verdict: an outcome reached at a time, for a reason."""

from __future__ import annotations

import enum
from dataclasses import dataclass


class Outcome(enum.StrEnum):
    """How a trial ended.

    ``UNDECIDED``: it ended before its state either fell or settled (too short a trial); a
    sweep refuses to count it either way.
    """

    SURVIVED = "survived"
    FELL = "fell"
    UNDECIDED = "undecided"


@dataclass(frozen=True, slots=True)
class Verdict:
    """An outcome known at a time.

    Attributes:
        outcome: The outcome.
        time_s: Trial time at which it was known (s).
        reason: What showed it: ``past_recovery`` or ``unpushed_walk`` for an early verdict.
    """

    outcome: Outcome
    time_s: float
    reason: str
