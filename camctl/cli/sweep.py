"""``camctl sweep``: the largest survived push in every cell of a grid, resumable."""

from __future__ import annotations

import functools
import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any

import typer

from camctl.cli.app import (
    OverridesArg,
    Terminated,
    command,
    console,
    err_console,
    interrupted,
    out_option,
    timestamped_output,
)
from camctl.cli.axes import parse_axes
from camctl.errors import CamctlError, ConfigError, OutputError

JobsOption = Annotated[
    list[int] | None, typer.Option("--jobs", help="Local worker processes (default: cores).")
]
ExecutorOption = Annotated[
    list[str] | None, typer.Option("--executor", help="local (default) or dask.")
]
SchedulerOption = Annotated[
    list[str] | None,
    typer.Option("--scheduler", help="Dask scheduler address; none starts a LocalCluster."),
]
AxisOption = Annotated[
    list[str] | None,
    typer.Option("--axis", help="KEY=V1,V2,... ; repeat for more axes; replaces sweep.axes."),
]


@command
def sweep(
    overrides: OverridesArg = None,
    out: Annotated[
        list[Path] | None,
        out_option("Sweep folder; an existing one is resumed (default: outputs/sweep-<time>)."),
    ] = None,
    jobs: JobsOption = None,
    executor: ExecutorOption = None,
    scheduler: SchedulerOption = None,
    axis: AxisOption = None,
    quiet: Annotated[
        bool, typer.Option("--quiet", "-q", help="No progress (the table is still printed).")
    ] = False,
) -> None:
    """The largest survived push (sweep.key, the force by default) in every cell of a grid.

    The default grid is the paper's Table I; camctl/conf/sweep/atlas.yaml is the push atlas.

    Writes trials.csv (every trial, appended as it finishes), table.csv and table.md; a killed
    sweep resumes when rerun into the same folder. Axes: sweep.axes in camctl/conf/sweep/.

    Example: camctl sweep --out outputs/table1 --jobs 2

    Example: camctl sweep controller=hqp_cam --axis push.duration_s=0.05,0.1,0.2
    """
    from camctl.config import load_config
    from camctl.overrides import reject_repeats
    from camctl.run_folder import check_output
    from camctl.sweep.table import is_papers_push, write_tables

    args = sweep_args(overrides or [], jobs, executor, scheduler)
    folder = out[0] if out else timestamped_output("sweep")
    reject_repeats(args)
    axes = parse_axes(axis, args) if axis else None
    cfg = load_config(args)
    check_output(folder, "folder")
    previous = _read_meta(folder / "meta.json")  # before anything is written
    resumed = (folder / "trials.csv").is_file()
    grid_axes = axes if axes is not None else cfg.sweep.axes
    started = time.perf_counter()
    study: dict[str, object] = {"overrides": args, "axes": grid_axes}
    started_meta = functools.partial(_sweep_meta_started, folder / "meta.json", study, previous)
    try:
        results = _sweep_with_bar(args, grid_axes, folder, started_meta, quiet)
        _write_sweep_meta(folder / "meta.json", time.perf_counter() - started, resumed, study)
        table = write_tables(results, folder, cfg.sweep.key, is_papers_push(cfg))
    except (KeyboardInterrupt, Terminated) as exc:
        _sweep_meta_ended(folder / "meta.json", "interrupted")
        raise interrupted("sweep interrupted; rerun the same command to resume", exc) from None
    except CamctlError:
        _sweep_meta_ended(folder / "meta.json", "failed")
        raise
    _print_sweep_summary(folder, len(table), resumed, started)


def _print_sweep_summary(folder: Path, cells: int, resumed: bool, started: float) -> None:
    """Print a finished sweep's table.md and one line: its cells, time taken and folder.

    Args:
        folder: The sweep folder.
        cells: Cells in its table.
        resumed: Whether the sweep resumed an earlier attempt.
        started: ``time.perf_counter()`` when this attempt started (s).
    """
    note = " (resumed)" if resumed else ""
    console.print((folder / "table.md").read_text(), highlight=False, markup=False)
    console.print(
        f"{cells} cells{note} in {time.perf_counter() - started:.0f} s -> {folder}",
        highlight=False,
    )


def sweep_args(
    overrides: list[str],
    jobs: list[int] | None,
    executor: list[str] | None,
    scheduler: list[str] | None,
) -> list[str]:
    """The overrides, then --jobs, --executor and --scheduler as sweep.* overrides.

    The address is quoted, as Hydra needs for an IPv6 host's brackets (``tcp://[::1]:8786``).

    Raises:
        ConfigError: An option given twice.
    """
    address = ["'" + a.replace("'", "\\'") + "'" for a in scheduler or []]
    extra = []
    for key, values in (("jobs", jobs), ("executor", executor), ("scheduler", address)):
        if values and len(values) > 1:
            raise ConfigError(f"--{key}", f"given {len(values)} times; give it once")
        if values:
            extra.append(f"sweep.{key}={values[0]}")
    return [*overrides, *extra]


def _sweep_with_bar(
    args: list[str],
    axes: dict[str, list[object]],
    folder: Path,
    started: Callable[[], None],
    quiet: bool,
) -> list[Any]:
    """run_sweep with its progress on stderr, redrawn only when a trial or cell finishes.

    ``started`` is called as soon as the folder is claimed (to record the attempt as running).
    """
    from camctl.progress_display import ProgressDisplay
    from camctl.sweep.runner import grid, run_sweep

    with ProgressDisplay(err_console, "sweep", len(grid(axes)), "cells", quiet) as bar:

        def progress(event: str, cells: int, trials: int) -> None:
            if event == "start":
                started()
            bar.update(cells, f"{trials} trials")

        return run_sweep(args, folder, progress=progress, axes=axes)


def _read_meta(path: Path) -> dict[str, Any]:
    """A sweep folder's meta.json ({} if there is none).

    Raises:
        OutputError: It cannot be read, or is not a sweep's (a JSON object whose
            ``earlier_runs``, if any, is a list).
    """
    if not path.exists():
        return {}
    try:
        meta = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise OutputError(
            f"--out {path.parent}: its meta.json cannot be read as JSON ({exc}); "
            "choose a new folder"
        ) from exc
    if not isinstance(meta, dict) or not isinstance(meta.get("earlier_runs", []), list):
        raise OutputError(
            f"--out {path.parent}: its meta.json is not a sweep's; choose a new folder"
        )
    return meta


def _sweep_meta_started(path: Path, study: dict[str, object], previous: dict[str, Any]) -> None:
    """meta.json of a sweep attempt that starts: ``status: running``, the earlier attempts kept.

    ``previous`` is the folder's meta.json before ({} for none). An earlier attempt still
    marked running was killed; it is kept as ``interrupted``. ``study`` (the overrides and axes
    the sweep was run with) is written at the top level.
    """
    from camctl.run_folder import run_meta, write_json

    earlier: list[object] = []
    if previous:
        previous = dict(previous)
        earlier = previous.pop("earlier_runs", [])
        if previous.get("status") == "running":
            previous["status"] = "interrupted"
        earlier.append(previous)
    write_json(path, {**run_meta({}), **study, "status": "running", "earlier_runs": earlier})


def _sweep_meta_ended(path: Path, status: str) -> None:
    """Mark a sweep attempt that stopped as ``interrupted`` (Ctrl-C, SIGTERM) or ``failed``."""
    from camctl.run_folder import write_json

    meta = _read_meta(path)
    if meta.get("status") == "running":
        write_json(path, {**meta, "status": status})


def _write_sweep_meta(path: Path, total_s: float, resumed: bool, study: dict[str, object]) -> None:
    """meta.json of a sweep attempt that finished, after its earlier attempts."""
    from camctl.run_folder import run_meta, write_json

    current = _read_meta(path)
    meta = run_meta({"total": total_s})
    meta.update(study)
    meta["resumed"] = resumed
    meta["status"] = "finished"
    meta["earlier_runs"] = current.get("earlier_runs", [])
    write_json(path, meta)
