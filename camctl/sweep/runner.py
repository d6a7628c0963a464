"""camctl sweep: the max survived push force of every cell of a config grid.

For each cell (one value per axis) the k-section search of ``search.py`` runs one probe per
worker per round. Every finished trial is appended to ``trials.csv`` at once; a rerun into the
same folder reads it back and asks only for trials it does not hold, so an interrupted sweep
resumes without repeating or duplicating any and ends with the same table.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from camctl.config import CamctlConfig, load_config, to_yaml
from camctl.errors import OutputError
from camctl.sweep.executors import Executor, make_executor
from camctl.sweep.search import SearchResult, max_force
from camctl.sweep.trial_log import TrialLog
from camctl.sweep.work import checkpoint, run_force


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
    """A cell and its search."""

    cell: Cell
    search: SearchResult


def grid(axes: dict[str, list[Any]]) -> list[Cell]:
    """Every combination of the axes' values, the first axis varying slowest."""
    keys = list(axes)
    return [
        Cell(tuple(zip(keys, combo, strict=True))) for combo in itertools.product(*axes.values())
    ]


def _claim(folder: Path, cfg: CamctlConfig, axes: dict[str, list[Any]]) -> None:
    """Record the sweep's configuration in the folder, or check a resumed folder holds the same.

    Raises:
        OutputError: The folder holds trials of a different configuration or grid.
    """
    signature = to_yaml(cfg) + "\n# axes\n" + yaml.safe_dump({"axes": axes}, sort_keys=False)
    path = folder / "config.yaml"
    if path.is_file() and path.read_text() != signature:
        raise OutputError(
            f"--out {folder}: holds a sweep of a different configuration or grid; "
            "choose a new folder, or rerun with the same overrides to resume"
        )
    path.write_text(signature)


Progress = Callable[[str, int, int], None]
"""progress(event, cells_done, trials_done), event one of "trial", "cell"."""


def run_sweep(
    overrides: Sequence[str],
    folder: Path,
    executor: Executor | None = None,
    progress: Progress | None = None,
    axes: dict[str, list[Any]] | None = None,
) -> list[CellResult]:
    """Run (or resume) a sweep into ``folder``.

    Args:
        overrides: Hydra overrides of the base configuration and of ``sweep.*``.
        folder: Sweep folder; ``trials.csv`` in it is read and appended to.
        executor: Where trials run (default: from ``sweep.executor``).
        progress: Called after every finished trial and cell.
        axes: Grid axes replacing ``sweep.axes``.

    Raises:
        ConfigError: A bad base configuration or a cell whose overrides do not compose.
    """
    cfg: CamctlConfig = load_config(list(overrides))
    sw = cfg.sweep
    cells = grid(axes if axes is not None else sw.axes)
    for cell in cells:  # fail on a bad axis before any work is started
        load_config([*overrides, *cell.overrides])
    folder.mkdir(parents=True, exist_ok=True)
    _claim(folder, cfg, axes if axes is not None else sw.axes)
    log = TrialLog(folder / "trials.csv")
    own = executor is None
    pool = (
        executor
        if executor is not None
        else make_executor(sw.executor, sw.jobs, sw.scheduler, sw.retries)
    )
    results: list[CellResult] = []
    counters = {"cells": 0, "trials": len(log.rows)}
    try:
        for cell in cells:
            cell_overrides = (*overrides, *cell.overrides)
            start: list[bytes | None] = []

            def evaluate(
                _: object,
                forces: list[float],
                cell: Cell = cell,
                cell_overrides: tuple[str, ...] = cell_overrides,
                start: list[bytes | None] = start,
            ) -> list[bool]:
                todo = [f for f in forces if log.outcome(cell.name, f) is None]
                if todo and not start:
                    start.append(pool.call(checkpoint, cell_overrides) if sw.branch else None)
                calls = [(cell_overrides, f, start[0]) for f in todo]
                for i, metrics in pool.run(run_force, calls) if calls else ():
                    log.append(cell.name, todo[i], metrics)
                    counters["trials"] += 1
                    if progress is not None:
                        progress("trial", counters["cells"], counters["trials"])
                return [bool(log.outcome(cell.name, f)) for f in forces]

            search = max_force(
                lambda force: False,
                sw.lo_n,
                sw.hi_n,
                sw.resolution_n,
                probes=pool.workers,
                map_fn=evaluate,
                neighbourhood_n=tuple(sw.neighbourhood_n),
            )
            results.append(CellResult(cell, search))
            counters["cells"] += 1
            if progress is not None:
                progress("cell", counters["cells"], counters["trials"])
    finally:
        if own:
            pool.close()
    return results
