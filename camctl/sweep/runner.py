"""camctl sweep: the largest survived value of ``sweep.key`` in every cell of a config grid.

The searched key is the push force by default (``push.force_n``).
For each cell (one value per axis) the threshold search of ``search.py`` runs one probe per
round; the cells' searches run side by side on the shared workers. Every finished trial is
appended to ``trials.csv`` at once; a rerun into the same folder reads it back and asks only for
trials it does not hold, so an interrupted sweep resumes without repeating or duplicating any
and ends with the same table.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from camctl.config import CamctlConfig, load_config, to_yaml
from camctl.errors import ConfigError, OutputError
from camctl.schema import SweepConfig
from camctl.sweep.executors import Executor, make_executor
from camctl.sweep.search import SearchResult, ThresholdSearch
from camctl.sweep.trial_log import TrialLog
from camctl.sweep.work import checkpoint, run_value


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


@dataclass(frozen=True, slots=True)
class CellResult:
    """A cell, its search and the metrics of the trials either side of its threshold.

    Attributes:
        cell: The cell.
        search: Its search.
        threshold: ``TrialLog.threshold_metrics`` of the cell (as written in trials.csv).
    """

    cell: Cell
    search: SearchResult
    threshold: dict[str, str] = field(default_factory=dict)


def grid(axes: dict[str, list[Any]]) -> list[Cell]:
    """Every combination of the axes' values, the first axis varying slowest."""
    keys = list(axes)
    return [
        Cell(tuple(zip(keys, combo, strict=True))) for combo in itertools.product(*axes.values())
    ]


def _claim(folder: Path, cfg: CamctlConfig, axes: dict[str, list[Any]]) -> None:
    """Record the sweep's configuration in the folder, or check a resumed folder holds the same.

    The workers (``sweep.jobs``, ``executor``, ``scheduler``, ``retries``) are left out: a sweep
    may resume on other workers.

    Raises:
        OutputError: The folder holds trials of a different configuration or grid.
    """
    how = SweepConfig()  # how many workers run where is not what a sweep is
    what = dataclasses.replace(
        cfg.sweep,
        jobs=how.jobs,
        executor=how.executor,
        scheduler=how.scheduler,
        retries=how.retries,
    )
    signature = (
        to_yaml(dataclasses.replace(cfg, sweep=what))
        + "\n# axes\n"
        + yaml.safe_dump({"axes": axes}, sort_keys=False)
    )
    path = folder / "config.yaml"
    if path.is_file() and path.read_text() != signature:
        raise OutputError(
            f"--out {folder}: holds a sweep of a different configuration or grid; "
            "choose a new folder, or rerun with the same overrides to resume"
        )
    path.write_text(signature)


def _open_folder(folder: Path, cfg: CamctlConfig, axes: dict[str, list[Any]]) -> TrialLog:
    """Create (or reopen) the sweep folder, claim it for this sweep; its trial log.

    Raises:
        OutputError: The folder cannot be created, is not a folder, or holds another sweep.
    """
    try:
        if folder.exists() and not folder.is_dir():
            raise OutputError(f"--out {folder}: is not a folder; choose a new one")
        folder.mkdir(parents=True, exist_ok=True)
        _claim(folder, cfg, axes)
        return TrialLog(folder / "trials.csv", cfg.sweep.key)
    except OSError as exc:
        raise OutputError(f"--out {folder}: cannot create it ({exc.strerror})") from exc


Progress = Callable[[str, int, int], None]
"""progress(event, cells_done, trials_done); event: start (the folder is claimed), trial, cell."""


class _CellRun:
    """One cell's search in progress: its round, its checkpoint, its trials in flight."""

    def __init__(self, cell: Cell, overrides: tuple[str, ...], search: ThresholdSearch) -> None:
        self.cell = cell
        self.overrides = overrides
        self.search = search
        self.round: list[float] = []
        self.rounds = 0  # rounds asked for so far
        self.waiting: set[float] = set()
        self.start: bytes | None = None
        self.queued: list[float] = []  # trials waiting for the checkpoint


def probes_per_round(workers: int, open_cells: int) -> int:
    """Probes each open cell's search asks for per round.

    More than one (k-section) when fewer cells are open than there are workers, so that no
    worker idles (a one-cell sweep, the last cells of a grid); one otherwise, at
    ``sweep.split`` of the bracket.
    """
    return max(1, workers // max(1, open_cells))


def _next_round(run: _CellRun, wanted: int, log: TrialLog) -> list[float]:
    """The cell's next round: ``wanted`` probes, or as many as the log says this round had.

    So a resumed sweep repeats its rounds, whatever its workers now.
    """
    search = run.search
    search.probes = log.probes_of_round(run.cell.name, run.rounds) or wanted
    run.rounds += 1
    return search.next_round()


def run_sweep(
    overrides: Sequence[str],
    folder: Path,
    executor: Executor | None = None,
    progress: Progress | None = None,
    axes: dict[str, list[Any]] | None = None,
) -> list[CellResult]:
    """Run (or resume) a sweep into ``folder``.

    Every cell's search runs at once: each round's trials go to the shared workers as soon as
    the previous round of that cell is known, so no worker waits for another cell's trial.

    Args:
        overrides: Hydra overrides of the base configuration and of ``sweep.*``.
        folder: Sweep folder; ``trials.csv`` in it is read and appended to.
        executor: Where trials run (default: from ``sweep.executor``).
        progress: Called after every finished trial and cell.
        axes: Grid axes replacing ``sweep.axes``.

    Returns:
        One result per cell, in grid order.

    Raises:
        ConfigError: A bad base configuration or a cell whose overrides do not compose.
    """
    cfg: CamctlConfig = load_config(list(overrides))
    sw = cfg.sweep
    cells = grid(axes if axes is not None else sw.axes)
    if sw.key in (axes if axes is not None else sw.axes):
        raise ConfigError(f"--axis {sw.key}", "is what the sweep searches (sweep.key); not an axis")
    for cell in cells:  # fail on a bad axis before any work is started
        load_config([*overrides, *cell.overrides])
    own = executor is None
    # The workers first: a scheduler that cannot be reached leaves no folder behind.
    pool = (
        executor
        if executor is not None
        else make_executor(sw.executor, sw.jobs, sw.scheduler, sw.retries)
    )
    try:
        log = _open_folder(folder, cfg, axes if axes is not None else sw.axes)
    except BaseException:
        if own:
            pool.close()
        raise
    if progress is not None:
        progress("start", 0, len(log.rows))
    runs = [
        _CellRun(
            cell,
            (*overrides, *cell.overrides),
            ThresholdSearch(sw.lo, sw.hi, sw.resolution, 1, sw.split, True, sw.neighbourhood),
        )
        for cell in cells
    ]
    counters = {"cells": 0, "trials": len(log.rows)}
    in_flight: dict[int, tuple[_CellRun, float | None]] = {}  # id -> (cell, value or checkpoint)

    def submit(run: _CellRun, values: list[float]) -> None:
        for value in values:
            job = pool.submit(run_value, run.overrides, sw.key, value, run.start)
            in_flight[job] = (run, value)

    def advance(run: _CellRun) -> None:
        """Ask the cell's search for rounds until one needs trials that are not in the log."""
        wanted = probes_per_round(pool.workers, sum(not r.search.done for r in runs))
        while values := _next_round(run, wanted, log):
            todo = [v for v in values if log.outcome(run.cell.name, v) is None]
            if todo:
                run.round, run.waiting = values, set(todo)
                if sw.branch and run.start is None:
                    if not run.queued:
                        in_flight[pool.submit(checkpoint, run.overrides)] = (run, None)
                    run.queued = todo
                else:
                    submit(run, todo)
                return
            run.search.tell(values, [bool(log.outcome(run.cell.name, v)) for v in values])
        counters["cells"] += 1
        if progress is not None:
            progress("cell", counters["cells"], counters["trials"])

    try:
        for run in runs:
            advance(run)
        while in_flight:
            for job, returned in pool.wait():
                run, value = in_flight.pop(job)
                if value is None:  # the checkpoint
                    run.start = returned
                    submit(run, run.queued)
                    run.queued = []
                    continue
                log.append(run.cell.name, value, returned, run.rounds - 1, run.search.probes)
                counters["trials"] += 1
                if progress is not None:
                    progress("trial", counters["cells"], counters["trials"])
                run.waiting.discard(value)
                if not run.waiting:
                    outcomes = [bool(log.outcome(run.cell.name, v)) for v in run.round]
                    run.search.tell(run.round, outcomes)
                    advance(run)
    finally:
        if own:
            pool.close()
    return [
        CellResult(
            run.cell,
            run.search.result,
            log.threshold_metrics(
                run.cell.name, run.search.result.max_survived, run.search.result.min_fallen
            ),
        )
        for run in runs
    ]
