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
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from omegaconf.errors import OmegaConfBaseException

from camctl.config import CamctlConfig, load_config, section_config, to_yaml, with_value
from camctl.errors import ConfigError, OutputError, StudyError
from camctl.run_folder import check_output
from camctl.schema import SweepConfig
from camctl.sweep.cells import Cell, CellQueue, CellRun, cell_runs, next_round, probes_per_round
from camctl.sweep.executors import Executor, make_executor, signals_held
from camctl.sweep.search import SearchResult
from camctl.sweep.seeds import check_seed_budget
from camctl.sweep.trial_log import TrialLog, fall_after_push_s
from camctl.sweep.walks import WalkGroup
from camctl.sweep.work import run_value, unpushed_walk
from camctl.verdict.outcome import Outcome


@dataclass(frozen=True, slots=True)
class CellResult:
    """A cell, its search and the metrics of the trials either side of its threshold.

    Attributes:
        cell: The cell.
        search: Its search.
        threshold: ``TrialLog.threshold_metrics`` of the cell (as written in trials.csv).
        simulated_s: What the cell cost in simulated time (s): its trials, from their branch
            point when the sweep branches, and its share of its walk group's unpushed walk.
    """

    cell: Cell
    search: SearchResult
    threshold: dict[str, float | str] = field(default_factory=dict)
    simulated_s: float = 0.0


def grid(axes: dict[str, list[Any]]) -> list[Cell]:
    """Every combination of the axes' values, the first axis varying slowest."""
    keys = list(axes)
    return [
        Cell(tuple(zip(keys, combo, strict=True))) for combo in itertools.product(*axes.values())
    ]


def _signature(cfg: CamctlConfig, axes: dict[str, list[Any]]) -> str:
    """What config.yaml of the sweep folder holds: the configuration and the grid.

    The workers (``sweep.jobs``, ``executor``, ``scheduler``, ``retries``) are left out: a sweep
    may resume on other workers.
    """
    how = SweepConfig()  # how many workers run where is not what a sweep is
    what = dataclasses.replace(
        cfg.sweep,
        jobs=how.jobs,
        executor=how.executor,
        scheduler=how.scheduler,
        retries=how.retries,
    )
    return (
        to_yaml(dataclasses.replace(cfg, sweep=what))
        + AXES_MARK
        + yaml.safe_dump({"axes": axes}, sort_keys=False)
    )


AXES_MARK = "\n# axes\n"
"""Where config.yaml's grid starts, after its configuration."""


ABSENT_MEANT: dict[str, dict[str, Any]] = {
    "sweep": {"neighbourhood_reuse": False, "fall_rate_per_s": 0.0},
}
"""Keys added with a default other than what a camctl before them did: what a config.yaml
without them ran (section -> key -> value)."""


def typed_config(values: dict) -> CamctlConfig | None:
    """A config.yaml's configuration (nested dict) as the schema's dataclasses; None if invalid.

    A key it lacks (a folder an older camctl wrote, before the key existed) takes its default,
    which reproduces what that camctl ran, or else the value ``ABSENT_MEANT`` gives it.
    """
    values = dict(values)
    for section, absent in ABSENT_MEANT.items():
        held = values.get(section)
        if isinstance(held, dict):
            values[section] = {**absent, **held}
    try:
        return section_config(CamctlConfig, values)
    except (OmegaConfBaseException, TypeError, ValueError):
        return None


def _typed(config: str) -> CamctlConfig | None:
    """``typed_config`` of a config.yaml's text; None if it is not YAML."""
    try:
        values = yaml.safe_load(config) or {}
    except yaml.YAMLError:
        return None
    return typed_config(values) if isinstance(values, dict) else None


def _same_sweep(held: str, signature: str) -> bool:
    """Whether a held config.yaml is this sweep's: the same grid, the same values of its keys."""
    if held == signature:
        return True
    held_config, _, held_axes = held.partition(AXES_MARK)
    config, _, axes = signature.partition(AXES_MARK)
    typed = _typed(held_config)
    return held_axes == axes and typed is not None and typed == _typed(config)


def first_difference(held: Any, new: Any, prefix: str = "") -> str:
    """The first key at which two configurations differ, as ``key: A there, B here``; "" if none.

    Dataclasses are compared field by field, in order; anything else as a whole.
    """
    if not (dataclasses.is_dataclass(held) and type(held) is type(new)):
        return "" if held == new else f"{prefix.rstrip('.')}: {held!r} there, {new!r} here"
    for f in dataclasses.fields(held):
        if text := first_difference(
            getattr(held, f.name), getattr(new, f.name), f"{prefix}{f.name}."
        ):
            return text
    return ""


def _why_not_same(held: str, signature: str) -> str:
    """What differs between a held config.yaml and this sweep's, for the refusal's message."""
    held_config, _, held_axes = held.partition(AXES_MARK)
    config, _, axes = signature.partition(AXES_MARK)
    if held_axes != axes:
        return "the grid (axes)"
    typed = _typed(held_config)
    return (
        "its config.yaml is not camctl's"
        if typed is None
        else first_difference(typed, _typed(config))
    )


def _check_folder(folder: Path, signature: str) -> None:
    """Refuse a sweep folder that cannot be this sweep's, before anything is started or written.

    Raises:
        OutputError: A path that cannot be a folder (a file, a symbolic link to nothing, a name
            too long, nowhere writable above it), or a folder of trials of another sweep (a
            config.yaml that differs) or of no sweep camctl can tell (no config.yaml).
    """
    check_output(folder, "folder")
    config, trials = folder / "config.yaml", folder / "trials.csv"
    try:
        held = config.read_text() if config.is_file() else None
    except OSError as exc:
        raise OutputError(f"--out {folder}: cannot read its config.yaml ({exc.strerror})") from exc
    if held is not None and not _same_sweep(held, signature):
        raise OutputError(
            f"--out {folder}: holds a sweep of a different configuration or grid "
            f"({_why_not_same(held, signature)}); choose a new folder, or rerun with the same "
            "overrides to resume"
        )
    if held is None and trials.exists():
        raise OutputError(
            f"--out {folder}: holds a trials.csv but no config.yaml, so not trials of this "
            "sweep; choose a new folder"
        )


def _open_folder(folder: Path, signature: str, key: str) -> TrialLog:
    """Create (or reopen) the checked sweep folder, record its config.yaml; its trial log.

    Raises:
        OutputError: The folder or its files cannot be written.
    """
    try:
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "config.yaml").write_text(signature)
        return TrialLog(folder / "trials.csv", key)
    except OSError as exc:
        raise OutputError(f"--out {folder}: cannot create it ({exc.strerror})") from exc


Progress = Callable[[str, int, int], None]
"""progress(event, cells_done, trials_done); event: start (the folder is claimed), trial, cell."""


def _checked_grid(
    overrides: Sequence[str], key: str, axes: dict[str, list[Any]]
) -> list[tuple[Cell, CamctlConfig]]:
    """The grid's cells and their configurations, composed so that a bad one fails early.

    Each cell's configuration is checked at both search bounds (``with_value``) and against the
    model (``check_against_model``: joint names, the pushed body), before any folder is written.

    Raises:
        ConfigError: The searched key is an axis, or a cell's configuration is not allowed.
    """
    from camctl.trial import check_against_model, load_scene, scene_key

    cells = grid(axes)
    if key in axes:
        raise ConfigError(f"--axis {key}", "is what the sweep searches (sweep.key); not an axis")
    robots: dict[object, Any] = {}
    checked = []
    for cell in cells:  # fail on a bad axis, bound or body before any work is started
        cfg = load_config([*overrides, *cell.overrides])
        if key.startswith("push.pendulum.") and not cfg.push.is_pendulum:
            raise ConfigError(
                "sweep.key",
                f"{key} acts only on a pendulum push: add push=pendulum_paper "
                f"(or push.profile=pendulum); this cell's push.profile is {cfg.push.profile}",
            )
        for bound in (cfg.sweep.lo, cfg.sweep.hi):
            probe = with_value(cfg, key, bound)
            if scene_key(probe) not in robots:
                robots[scene_key(probe)] = load_scene(probe)
            check_against_model(probe, robots[scene_key(probe)])
        checked.append((cell, cfg))
    return checked


def _workers_and_log(
    folder: Path, cfg: CamctlConfig, axes: dict[str, list[Any]], executor: Executor | None
) -> tuple[Executor, TrialLog]:
    """The workers (``executor``, or new ones from ``sweep.*``) and the claimed folder's log.

    The folder is checked first, the workers started next: a folder that is refused or a
    scheduler that cannot be reached leaves nothing behind. Workers started here are closed
    again if the folder cannot be written.

    Raises:
        OutputError: The folder cannot be this sweep's (``_check_folder``) or be written.
    """
    sw = cfg.sweep
    signature = _signature(cfg, axes)
    _check_folder(folder, signature)
    pool = (
        executor
        if executor is not None
        else make_executor(sw.executor, sw.jobs, sw.scheduler, sw.retries)
    )
    try:
        return pool, _open_folder(folder, signature, sw.key)
    except BaseException:
        if executor is None:
            pool.close()
        raise


def _sweep_overrides(overrides: Sequence[str], sw: SweepConfig) -> list[str]:
    """The overrides of every trial: the sweep's, with ``sim.verdict.stop`` from ``early_stop``.

    Raises:
        ConfigError: ``sim.verdict.stop`` is given (a sweep sets it).
    """
    if any(o.lstrip("+~").split("=", 1)[0] == "sim.verdict.stop" for o in overrides):
        raise ConfigError("sim.verdict.stop", "a sweep sets it from sweep.early_stop; set that")
    return [*overrides, f"sim.verdict.stop={sw.early_stop}"]


def logged_outcomes(log: TrialLog, cell: str, key: str, values: list[float]) -> list[bool]:
    """Whether each of a cell's logged trials survived.

    Raises:
        StudyError: A trial is ``undecided``: it ended before its state fell or settled.
    """
    outcomes = [log.outcome(cell, v) for v in values]
    for value, outcome in zip(values, outcomes, strict=True):
        if outcome is Outcome.UNDECIDED:
            raise StudyError(
                f"{cell}, {key}={value:g}: undecided, the trial ended before the robot fell or "
                "settled; lengthen sim.duration_s"
            )
    return [outcome is Outcome.SURVIVED for outcome in outcomes]


def tell_logged(log: TrialLog, key: str, run: CellRun, values: list[float]) -> None:
    """Tell a cell's search the logged outcomes of a round, and its falls' times.

    Raises:
        StudyError: A trial is ``undecided`` (``logged_outcomes``).
    """
    name = run.cell.name
    run.opened_search.tell(
        values,
        logged_outcomes(log, name, key, values),
        [fall_after_push_s(log, name, v) for v in values],
    )


class _Sweep:
    """Every cell's search at once on shared workers: the trials in flight and what each returns.

    Args:
        pool: The workers.
        log: The folder's trial log, read for trials already done and appended to.
        sw: The sweep's settings (``key`` and ``branch`` are used).
        progress: Called after every finished trial and cell.
        runs: One search per cell, in grid order.
    """

    def __init__(
        self,
        pool: Executor,
        log: TrialLog,
        sw: SweepConfig,
        progress: Progress | None,
        runs: list[CellRun],
    ) -> None:
        self.pool = pool
        self.log = log
        self.key = sw.key
        self.progress = progress
        self.runs = runs
        self.queue = CellQueue(runs, sw, log, pool.workers)
        self.cells_done = 0
        self.trials_done = len(log.rows)
        # id -> a walk group being simulated, or the cell and value of a trial
        self.in_flight: dict[int, WalkGroup | tuple[CellRun, float]] = {}

    def run(self) -> None:
        """Open the cells' searches and feed the workers until every search is done."""
        self._notify("start")
        self._open()
        while self.in_flight:
            for job, returned in self.pool.wait():
                self._finished(job, returned)
            self._open()

    def _open(self) -> None:
        """Start the searches of the cells the queue opens now; count those it skips as done."""
        for run in self.queue.to_open():
            self._advance(run)
        if skipped := self.queue.take_skipped():
            self.cells_done += skipped
            self._notify("cell")

    def results(self) -> list[CellResult]:
        """One result per cell run (not skipped), in grid order.

        Each with the metrics either side of its threshold.
        """
        shares = Counter(id(run.group) for run in self.runs)
        return [
            CellResult(
                run.cell,
                run.opened_search.result,
                self.log.threshold_metrics(
                    run.cell.name,
                    run.opened_search.result.max_survived,
                    run.opened_search.result.min_fallen,
                ),
                self.log.simulated_s(run.cell.name, from_push=run.group is not None)
                + (run.group.simulated_s / shares[id(run.group)] if run.group else 0.0),
            )
            for run in self.runs
            if not run.skipped
        ]

    def _notify(self, event: str) -> None:
        """Report an event with the cells and trials done so far."""
        if self.progress is not None:
            self.progress(event, self.cells_done, self.trials_done)

    def _submit(self, run: CellRun, values: list[float]) -> None:
        """Hand one trial per value of the cell to the workers (from its checkpoint, if any)."""
        for value in values:
            job = self.pool.submit(run_value, run.overrides, self.key, value, run.start, run.walk)
            self.in_flight[job] = (run, value)

    def _await_walk(self, run: CellRun, todo: list[float]) -> None:
        """Queue the cell's trials until its walk group's walk is simulated (started once)."""
        group = run.group
        assert group is not None
        run.queued = todo
        group.waiting_runs.append(run)
        if not group.submitted:
            group.submitted = True
            job = self.pool.submit(unpushed_walk, group.members, group.onset_ticks, group.end_tick)
            self.in_flight[job] = group

    def _walked(self, group: WalkGroup, returned: Any) -> None:
        """Take in a walk group's walk: start the trials its cells queued."""
        group.starts, group.walks = returned
        for run in group.waiting_runs:
            run.take_walk()
            self._submit(run, run.queued)
            run.queued = []
        group.waiting_runs = []

    def _advance(self, run: CellRun) -> None:
        """Ask the cell's search for rounds until one needs trials that are not in the log.

        Those trials are submitted, after the cell's walk group's walk (its checkpoints) when
        ``sweep.branch`` asks for one and it is not there yet; a search that needs none is
        done.
        """
        wanted = probes_per_round(self.pool.workers, self.queue.remaining)
        while values := next_round(run, wanted, self.log):
            todo = [v for v in values if self.log.outcome(run.cell.name, v) is None]
            if todo:
                run.round, run.waiting = values, set(todo)
                group = run.group
                if group is not None and group.starts is None:
                    self._await_walk(run, todo)
                else:
                    if group is not None and group.starts is not None:
                        run.take_walk()
                    self._submit(run, todo)
                return
            tell_logged(self.log, self.key, run, values)
        self.cells_done += 1
        self.queue.closed(run)
        self._notify("cell")

    def _finished(self, job: int, returned: Any) -> None:
        """Take in one finished call.

        A walk starts its group's queued trials; a trial is logged and, the last of its
        round, tells the cell's search the round's outcomes and advances it.
        """
        owner = self.in_flight.pop(job)
        if isinstance(owner, WalkGroup):
            self._walked(owner, returned)
            return
        run, value = owner
        search = run.opened_search
        self.log.append(run.cell.name, value, returned, run.rounds - 1, search.probes, run.guess)
        self.trials_done += 1
        self._notify("trial")
        run.waiting.discard(value)
        if not run.waiting:
            tell_logged(self.log, self.key, run, run.round)
            self._advance(run)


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
        One result per cell, in grid order, but the cells ``sweep.seeds_until_width`` skipped.

    Raises:
        ConfigError: A bad base configuration, a cell whose overrides do not compose, or
            ``sweep.seeds_until_width`` without seeds to spare.
    """
    cfg: CamctlConfig = load_config(list(overrides))
    sw = cfg.sweep
    overrides = _sweep_overrides(overrides, sw)
    grid_axes = axes if axes is not None else sw.axes
    cells = _checked_grid(overrides, sw.key, grid_axes)
    check_seed_budget(sw, grid_axes)
    pool, log = _workers_and_log(folder, cfg, grid_axes, executor)
    sweep = _Sweep(pool, log, sw, progress, cell_runs(overrides, sw, cells))
    try:
        sweep.run()
    except BaseException:  # Ctrl-C, SIGTERM, an error: the trials in flight are of no use
        if executor is None:  # the workers are the sweep's own
            with signals_held():  # a second Ctrl-C must not leave them running
                pool.abort()
        raise
    if executor is None:
        pool.close()
    return sweep.results()
