"""Seeds until width: a survival group stops adding seeds once its F50 is known well enough.

With ``sweep.seeds_until_width`` above 0, the cells of a ``sim.seed`` axis that differ only in
their seed (a survival group, ``survival.py``) are not all run. The first ``sweep.seeds_min``
seeds of a group open as any cell does. Each later seed opens once every earlier seed of its
group is done, and only if the fit of their thresholds still leaves F50's interval
(``fit_thresholds``: ``f50_hi - f50_lo``) wider than ``seeds_until_width``; otherwise it and
every later seed of the group are skipped. The axis's seeds are the budget.

Each decision depends on the thresholds of the group's earlier seeds alone, so a sweep skips
the same cells on any number of workers, on either executor, and when it is resumed, as long
as each seed's search ends at the same threshold whatever its probes: a non-monotone seed's
result may depend on its guess and its probes per round, which depend on the workers.
"""

from __future__ import annotations

import enum
from collections.abc import Sequence
from typing import Any, Protocol

import numpy as np

from camctl.errors import ConfigError
from camctl.schema import SweepConfig
from camctl.sweep.search import SearchResult
from camctl.sweep.survival import SEED_AXIS, fit_thresholds


class _Cell(Protocol):
    @property
    def values(self) -> tuple[tuple[str, Any], ...]:
        """Axis key -> value, in axis order."""
        ...


class CellRun(Protocol):
    """What the budget reads of a cell's run (``cells.CellRun``)."""

    skipped: bool

    @property
    def cell(self) -> _Cell:
        """The cell: its axis values (``cells.Cell``)."""
        ...


class Decision(enum.Enum):
    """What a cell not opened yet is to do now."""

    OPEN = enum.auto()
    WAIT = enum.auto()  # an earlier seed of its group is not done
    SKIP = enum.auto()  # its group's F50 is narrow enough already


def check_seed_budget(sw: SweepConfig, axes: dict[str, list[Any]]) -> None:
    """Refuse ``sweep.seeds_until_width`` without a seed axis that has seeds to spare.

    Raises:
        ConfigError: The width is set and the grid has no ``sim.seed`` axis of more than
            ``sweep.seeds_min`` seeds.
    """
    seeds = len(axes.get(SEED_AXIS, []))
    if sw.seeds_until_width > 0.0 and seeds <= sw.seeds_min:
        raise ConfigError(
            "sweep.seeds_until_width",
            f"needs a {SEED_AXIS} axis of more than sweep.seeds_min ({sw.seeds_min}) seeds, "
            f"the budget it stops within; the grid has {seeds}",
        )


class SeedBudget:
    """Which seed cells each survival group still runs.

    Args:
        runs: Every cell's run, in grid order.
        width: F50's interval width at which a group stops (the searched key's unit).
        min_seeds: Seeds every group runs before it may stop.
    """

    def __init__(self, runs: Sequence[CellRun], width: float, min_seeds: int) -> None:
        self.width = width
        self.min_seeds = min_seeds
        groups: dict[tuple[tuple[str, Any], ...], list[CellRun]] = {}
        for run in runs:
            rest = tuple((k, v) for k, v in run.cell.values if k != SEED_AXIS)
            groups.setdefault(rest, []).append(run)
        self._earlier = {
            id(run): members[:i] for members in groups.values() for i, run in enumerate(members)
        }
        self._done: dict[int, SearchResult] = {}

    def closed(self, run: CellRun, result: SearchResult) -> None:
        """A seed's search is done."""
        self._done[id(run)] = result

    def decide(self, run: CellRun) -> Decision:
        """Whether ``run`` opens now, waits for its group's earlier seeds, or is not needed."""
        earlier = self._earlier[id(run)]
        if len(earlier) < self.min_seeds:
            return Decision.OPEN
        if any(id(r) not in self._done and not r.skipped for r in earlier):
            return Decision.WAIT
        done = [self._done[id(r)] for r in earlier if id(r) in self._done]
        fit = fit_thresholds(
            np.array([d.max_survived for d in done]), np.array([d.min_fallen for d in done])
        )
        narrow = fit.seeds >= self.min_seeds and fit.f50_hi - fit.f50_lo <= self.width
        return Decision.SKIP if narrow else Decision.OPEN
