"""A sweep's cells in progress, and the order and guesses they are opened with.

With ``sweep.guess: neighbours`` the cells open in grid order, as many at a time as there are
workers, each from the thresholds of the cells already done (``prior.expected_threshold``);
with ``none`` every cell opens at once, bracketing from the bounds alone. With
``sweep.seeds_until_width`` a seed cell may wait for its group's earlier seeds, or be skipped
(``seeds.py``).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from camctl.config import CamctlConfig
from camctl.schema import SweepConfig
from camctl.sweep.prior import Values, expected_threshold
from camctl.sweep.scan import ValueScan
from camctl.sweep.search import ThresholdSearch
from camctl.sweep.seeds import Decision, SeedBudget
from camctl.sweep.survival import SEED_AXIS
from camctl.sweep.trial_log import TrialLog
from camctl.sweep.walks import WalkGroup, push_ticks, walk_groups
from camctl.verdict.unpushed import UnpushedWalk


@dataclass(frozen=True, slots=True)
class Cell:
    """One point of the grid.

    Attributes:
        values: Axis key -> value, in axis order.
    """

    values: tuple[tuple[str, Any], ...]

    @property
    def overrides(self) -> tuple[str, ...]:
        """The cell as Hydra overrides."""
        return tuple(f"{k}={v}" for k, v in self.values)

    @property
    def name(self) -> str:
        """The cell's id in trials.csv."""
        return ",".join(self.overrides)


class CellRun:
    """One cell's search in progress: its round, its checkpoint, its trials in flight.

    Args:
        cell: The cell.
        overrides: Its overrides (the base's, then the cell's).
        group: Its walk group when the sweep branches (None: every trial from t = 0).
        onset_tick: Its push onset (tick).
        member: Its controller's member of the walk group (``WalkGroup.members``).

    Attributes:
        search: Its threshold search (or its scan, ``sweep.scan``), once the cell is opened
            (``CellQueue``).
        guess: Where its search started from (None: from the bounds alone).
        skipped: Not run: its survival group's F50 was narrow enough (``seeds.py``).
    """

    def __init__(
        self,
        cell: Cell,
        overrides: tuple[str, ...],
        group: WalkGroup | None,
        onset_tick: int,
        member: int = 0,
    ) -> None:
        self.cell = cell
        self.overrides = overrides
        self.group = group
        self.onset_tick = onset_tick
        self.member = member
        self.search: ThresholdSearch | ValueScan | None = None
        self.guess: float | None = None
        self.skipped = False
        self.round: list[float] = []
        self.rounds = 0  # rounds asked for so far
        self.waiting: set[float] = set()
        self.start: bytes | None = None
        self.walk: UnpushedWalk | None = None
        self.queued: list[float] = []  # trials waiting for the walk group's checkpoints

    def take_walk(self) -> None:
        """Take its checkpoint and unpushed walk from its simulated walk group."""
        group = self.group
        assert group is not None and group.starts is not None and group.walks is not None
        self.start = group.starts[self.member][self.onset_tick]
        self.walk = group.walks[self.member]

    @property
    def opened_search(self) -> ThresholdSearch | ValueScan:
        """The search (the cell must be open)."""
        if self.search is None:
            raise RuntimeError(f"{self.cell.name}: not opened yet")
        return self.search


def cell_runs(
    overrides: Sequence[str], sw: SweepConfig, cells: list[tuple[Cell, CamctlConfig]]
) -> list[CellRun]:
    """One run per cell, in grid order, in walk groups when the sweep branches."""
    full = [((*overrides, *cell.overrides), cfg) for cell, cfg in cells]
    groups: list[tuple[WalkGroup | None, int]] = (
        list(walk_groups(full, sw)) if sw.branch else [(None, 0)] * len(full)
    )
    return [
        CellRun(cell, cell_overrides, group, push_ticks(cfg, sw)[0], member)
        for (cell, _), (cell_overrides, cfg), (group, member) in zip(
            cells, full, groups, strict=True
        )
    ]


def probes_per_round(workers: int, open_cells: int) -> int:
    """Probes each open cell's search asks for per round.

    More than one (k-section) when fewer cells are open than there are workers, so that no
    worker idles (a one-cell sweep, the last cells of a grid); one otherwise, at
    ``sweep.split`` of the bracket.
    """
    return max(1, workers // max(1, open_cells))


def next_round(run: CellRun, wanted: int, log: TrialLog) -> list[float]:
    """The cell's next round: ``wanted`` probes, or as many as the log says this round had.

    So a resumed sweep repeats its rounds, whatever its workers now.
    """
    search = run.opened_search
    if isinstance(search, ThresholdSearch):  # a scan asks for its whole grid at once
        search.probes = log.probes_of_round(run.cell.name, run.rounds) or wanted
    run.rounds += 1
    return search.next_round()


class CellQueue:
    """Which cells are open, which open next, and from what guess.

    Args:
        runs: Every cell's run, in grid order.
        sw: The sweep's settings (the search's, ``guess``, ``guess_step`` and the seeds').
        log: The trial log: a cell with logged trials reopens from the guess it had.
        workers: How many cells are open at once when guessing.

    Attributes:
        skipped: Cells skipped so far (``CellRun.skipped``).
    """

    def __init__(self, runs: list[CellRun], sw: SweepConfig, log: TrialLog, workers: int) -> None:
        self.runs = runs
        self.sw = sw
        self.log = log
        self.limit = workers if sw.guess == "neighbours" else len(runs)
        self.open = 0
        self.pending = list(runs)  # not opened yet, in grid order
        self.skipped = 0
        self._skipped_told = 0
        self.known: dict[Values, float] = {}
        seeded = sw.seeds_until_width > 0.0 and any(k == SEED_AXIS for k, _ in runs[0].cell.values)
        self.budget = SeedBudget(runs, sw.seeds_until_width, sw.seeds_min) if seeded else None

    @property
    def remaining(self) -> int:
        """Cells open, or not opened yet and free to open (``probes_per_round`` divides by it).

        A seed waiting for its group's earlier seeds, or one to be skipped, does not count.
        """
        if self.budget is None:
            return self.open + len(self.pending)
        budget = self.budget
        return self.open + sum(budget.decide(r) is Decision.OPEN for r in self.pending)

    def to_open(self) -> Iterator[CellRun]:
        """The cells to open now, each with its search (checked again after each is used)."""
        while self.open < self.limit and (run := self._next_ready()) is not None:
            self.open += 1
            sw = self.sw
            if sw.scan:
                run.search = ValueScan(sw.lo, sw.hi, sw.resolution)
                yield run
                continue
            run.guess = self._guess(run)
            step = sw.guess_step * run.guess if run.guess is not None else 0.0
            run.search = ThresholdSearch(
                sw.lo,
                sw.hi,
                sw.resolution,
                1,
                sw.split,
                True,
                sw.neighbourhood,
                run.guess,
                step,
                fall_rate_per_s=sw.fall_rate_per_s,
                reuse_neighbourhood=sw.neighbourhood_reuse,
            )
            yield run

    def _next_ready(self) -> CellRun | None:
        """The first cell not opened yet that may open now; those not needed are skipped."""
        for run in list(self.pending):
            decision = Decision.OPEN if self.budget is None else self.budget.decide(run)
            if decision is Decision.WAIT:
                continue
            self.pending.remove(run)
            if decision is Decision.OPEN:
                return run
            run.skipped = True
            self.skipped += 1
        return None

    def take_skipped(self) -> int:
        """Cells skipped since the last call."""
        new, self._skipped_told = self.skipped - self._skipped_told, self.skipped
        return new

    def closed(self, run: CellRun) -> None:
        """A cell's search is done: its threshold is known to the cells opened after it."""
        self.open -= 1
        result = run.opened_search.result
        if self.budget is not None:
            self.budget.closed(run, result)
        threshold = result.max_survived
        if math.isfinite(threshold) and threshold > 0.0:
            self.known[run.cell.values] = threshold

    def _guess(self, run: CellRun) -> float | None:
        """The logged guess of a cell with trials, else the expectation from the known cells."""
        if self.log.has_cell(run.cell.name):
            return self.log.guess_of(run.cell.name)
        if self.sw.guess != "neighbours":
            return None
        return expected_threshold(run.cell.values, self.known)
