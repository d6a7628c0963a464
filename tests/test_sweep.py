"""camctl sweep: tables, resumption after SIGINT / SIGKILL, the Dask executor."""

import contextlib
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

import pandas as pd
import pytest
from conftest import child_pids, ctrl_c_default, is_alive
from sweep_fakes import ThresholdExecutor, kept_row, walked

from camctl.config import load_config, with_value
from camctl.errors import ConfigError
from camctl.sweep.executors import DaskExecutor, LocalExecutor, run_all
from camctl.sweep.runner import run_sweep
from camctl.sweep.table import write_tables

# A quick grid: PD-only standing, pushed 0.3 s in, 0.5 s to fall or not (too short to settle:
# any end short of a fall counts as settled); 100 N resolution.
QUICK = [
    "controller=stand",
    "push.start_s=0.3",
    "sim.duration_s=0.8",
    "sim.verdict.settled_cp_error_m=1.0",
    "sweep.lo=0",
    "sweep.hi=3000",
    "sweep.resolution=100",
    "sweep.neighbourhood=[100]",
]
AXES = {"robot.foot_scale": [1.0, 0.7]}
COST = ["trials", "simulated_s"]
"""table.csv's cost columns: a resumed sweep may run its last rounds split otherwise."""


def quick_table(folder, executor):
    results = run_sweep(QUICK, folder, executor=executor, axes=AXES)
    return write_tables(results, folder), pd.read_csv(folder / "trials.csv")


@pytest.fixture(scope="module")
def reference_folder(tmp_path_factory):
    return tmp_path_factory.mktemp("reference")


@pytest.fixture(scope="module")
def reference(reference_folder):
    pool = LocalExecutor(2)
    try:
        return quick_table(reference_folder, pool)
    finally:
        pool.close()


def test_the_sweep_brackets_each_cell_to_its_resolution(reference):
    table, trials = reference
    assert list(table["robot.foot_scale"]) == [1.0, 0.7]
    assert ((table["min_fallen_force_n"] - table["max_force_n"]) <= 100).all()
    assert table["monotone"].all()
    assert (
        (table["max_force_n"] > 0) & (table["min_fallen_force_n"] < 3000)
    ).all()  # inside the bracket
    assert not trials.duplicated(["cell", "force_n"]).any()


def test_a_rerun_into_a_finished_folder_runs_nothing(reference, reference_folder, tmp_path):
    table, trials = reference
    trials.to_csv(tmp_path / "trials.csv", index=False)
    shutil.copy(reference_folder / "config.yaml", tmp_path)  # trials alone are no sweep's

    class NoWork:
        workers = 2

        def submit(self, *args):
            raise AssertionError("a finished sweep must not run trials again")

        wait = close = submit

    rerun = write_tables(run_sweep(QUICK, tmp_path, executor=NoWork(), axes=AXES), tmp_path)
    pd.testing.assert_frame_equal(rerun, table)


@pytest.mark.slow
def test_a_dask_local_cluster_gives_the_same_table(reference, tmp_path):
    pytest.importorskip("dask.distributed")
    table, _ = reference
    dask = DaskExecutor(jobs=2)
    try:
        assert dask.workers == 2
        dask_table, _ = quick_table(tmp_path, dask)
    finally:
        dask.close()
    pd.testing.assert_frame_equal(dask_table, table)


@pytest.mark.slow
def test_a_noisy_seed_gives_the_same_trials_on_the_local_and_the_dask_executor(tmp_path):
    pytest.importorskip("dask.distributed")
    noisy = [*QUICK, "sensing=typical"]
    axes = {"sim.seed": [0, 1]}
    tables = {}
    for name, executor in (("local", LocalExecutor(2)), ("dask", DaskExecutor(jobs=2))):
        try:
            run_sweep(noisy, tmp_path / name, executor=executor, axes=axes)
        finally:
            executor.close()
        trials = pd.read_csv(tmp_path / name / "trials.csv")
        # How the search batched its probes into rounds depends on when workers came free.
        scheduling = ["wall_time_s", "round", "probes"]
        tables[name] = trials.drop(columns=scheduling).sort_values(["cell", "force_n"])
    pd.testing.assert_frame_equal(
        tables["local"].reset_index(drop=True), tables["dask"].reset_index(drop=True)
    )
    peaks = tables["local"].groupby("cell")["peak_cp_error_m"].apply(tuple)
    assert peaks.iloc[0] != peaks.iloc[1]  # the seeds differ: the check could fail


def _die_once(marker, value):
    """Kill the worker process on the first call (marker file absent), return value after."""
    if not os.path.exists(marker):
        open(marker, "w").close()
        os._exit(1)
    return value


def test_a_local_worker_that_dies_costs_a_retried_call_not_the_sweep(tmp_path):
    pool = LocalExecutor(2, retries=1)
    try:
        marker = str(tmp_path / "died")
        results = dict(run_all(pool, _die_once, [(marker, 1), (marker, 2), (marker, 3)]))
    finally:
        pool.close()
    assert results == {0: 1, 1: 2, 2: 3}
    assert os.path.exists(marker)


def _quick_sweep_command(folder):
    """``camctl sweep`` of the quick grid on two local workers, as a subprocess command."""
    return [
        sys.executable,
        "-m",
        "camctl.cli",
        "sweep",
        *QUICK,
        "--axis",
        "robot.foot_scale=1.0,0.7",
        "--jobs",
        "2",
        "--out",
        str(folder),
    ]


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM, signal.SIGKILL])
def test_a_killed_sweep_resumes_without_repeating_a_trial(reference, tmp_path, sig):
    table, _ = reference
    command = _quick_sweep_command(tmp_path)
    process = subprocess.Popen(
        command,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
        preexec_fn=ctrl_c_default,
    )
    trials = tmp_path / "trials.csv"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if trials.is_file() and len(trials.read_text().splitlines()) > 1:  # a trial is done
            break
        time.sleep(0.02)  # the whole quick sweep lasts seconds: signal it right after a trial
    os.killpg(process.pid, sig) if sig == signal.SIGKILL else process.send_signal(sig)
    code = process.wait(timeout=60)
    assert code == {signal.SIGINT: 130, signal.SIGTERM: 143, signal.SIGKILL: -9}[sig]
    done_before = len(pd.read_csv(trials))
    assert 0 < done_before
    # Ctrl-C and SIGTERM mark the attempt at once; a SIGKILL leaves it running until a resume.
    status = json.loads((tmp_path / "meta.json").read_text())["status"]
    assert status == ("running" if sig == signal.SIGKILL else "interrupted")
    finished = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert finished.returncode == 0, finished.stderr
    resumed = pd.read_csv(trials)
    assert not resumed.duplicated(["cell", "force_n"]).any()
    # A round whose probes were all in flight at the kill is not on record, so the resumed
    # search may split it for another number of open cells: the same table, other trial counts.
    again = pd.read_csv(tmp_path / "table.csv")
    pd.testing.assert_frame_equal(again.drop(columns=COST), table.drop(columns=COST))
    meta = json.loads((tmp_path / "meta.json").read_text())
    assert meta["status"] == "finished" and meta["resumed"]
    assert [run["status"] for run in meta["earlier_runs"]] == ["interrupted"]


def test_a_folder_of_another_sweep_is_refused(tmp_path):
    from camctl.errors import OutputError

    (tmp_path / "config.yaml").write_text("robot: {}\n")
    with pytest.raises(OutputError, match="holds a sweep of a different configuration or grid"):
        run_sweep(QUICK, tmp_path, axes=AXES)


def test_a_folder_written_before_a_key_existed_resumes_and_one_of_other_values_does_not(tmp_path):
    import yaml

    from camctl.errors import OutputError
    from camctl.sweep.runner import AXES_MARK, _check_folder, _signature

    signature = _signature(load_config(QUICK), AXES)
    config, _, axes = signature.partition(AXES_MARK)
    older = yaml.safe_load(config)
    del older["sensing"], older["sim"]["seed"], older["robot"]["mismatch"]  # keys added later
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(older) + AXES_MARK + axes)
    _check_folder(tmp_path, signature)  # resumes: the keys it lacks take their defaults
    older["sim"]["duration_s"] += 1.0
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(older) + AXES_MARK + axes)
    with pytest.raises(OutputError, match="different configuration"):
        _check_folder(tmp_path, signature)
    older["sim"]["duration_s"] -= 1.0
    older["sensing"] = {"delay_ticks": 3}  # a key it has, at another value than the default
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(older) + AXES_MARK + axes)
    with pytest.raises(OutputError, match="different configuration"):
        _check_folder(tmp_path, signature)


def test_a_folder_from_before_the_fall_time_search_resumes_only_with_it_off(tmp_path):
    import yaml

    from camctl.errors import OutputError
    from camctl.sweep.runner import AXES_MARK, _check_folder, _signature

    off = ["sweep.fall_rate_per_s=0", "sweep.neighbourhood_reuse=false"]
    config, _, axes = _signature(load_config([*QUICK, *off]), AXES).partition(AXES_MARK)
    older = yaml.safe_load(config)
    del older["sweep"]["fall_rate_per_s"], older["sweep"]["neighbourhood_reuse"]
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(older) + AXES_MARK + axes)
    _check_folder(tmp_path, _signature(load_config([*QUICK, *off]), AXES))  # what it ran
    with pytest.raises(OutputError, match=r"sweep\.neighbourhood_reuse: False there, True here"):
        _check_folder(tmp_path, _signature(load_config(QUICK), AXES))


def _controller(overrides) -> str:
    """The cell's controller override (the last one: the grid's)."""
    return [o for o in overrides if o.startswith("controller=")][-1]


class _MemberExecutor(ThresholdExecutor):
    """Each walk gives its members distinct checkpoints; a trial checks it has its own."""

    def __init__(self, thresholds):
        super().__init__(thresholds)
        self.walks = []

    def wait(self):
        key, fn, args = self.queue[0]
        if fn.__name__ == "unpushed_walk":
            self.queue.pop(0)
            members, onsets, _ = args
            self.walks.append(members)
            starts = [{t: _controller(m).encode() for t in onsets} for m in members]
            return [(key, (starts, [None] * len(members)))]
        overrides, _, _, start, _ = args
        assert start.decode() == _controller(overrides)
        self.queue[0] = (key, fn, (*args[:3], b"state", args[4]))
        return super().wait()


def test_cells_of_three_controllers_share_one_walk_per_foot_each_with_its_own_checkpoint(
    tmp_path,
):
    pool = _MemberExecutor({"robot.foot_scale=1.0": 300.0, "robot.foot_scale=0.7": 210.0})
    axes = {"controller": ["zmp_only", "qp_cam", "hqp_cam"], "robot.foot_scale": [1.0, 0.7]}
    results = run_sweep([*QUICK, "sweep.resolution=1"], tmp_path, executor=pool, axes=axes)
    assert [r.search.max_survived for r in results] == [300.0, 210.0] * 3
    assert len(pool.walks) == 2  # one per foot, not one per cell
    for members in pool.walks:
        assert [_controller(m) for m in members] == [
            "controller=zmp_only",
            "controller=qp_cam",
            "controller=hqp_cam",
        ]


def test_the_sweep_tells_its_searches_the_falls_times_and_they_probe_fewer_values(tmp_path):
    # The fake's falls come the later the nearer the threshold (sweep_fakes.threshold_row).
    thresholds = {"robot.foot_scale=1.0": 1234.0, "robot.foot_scale=0.7": 517.0}
    counts = {}
    for rate in ("0", "3"):
        overrides = [*QUICK, "sweep.resolution=1", f"sweep.fall_rate_per_s={rate}"]
        pool = ThresholdExecutor(thresholds)
        results = run_sweep(overrides, tmp_path / rate, executor=pool, axes=AXES)
        assert [r.search.max_survived for r in results] == [1234.0, 517.0]
        counts[rate] = len(pd.read_csv(tmp_path / rate / "trials.csv"))
    assert counts["3"] < counts["0"]


def test_every_cell_searches_at_once_and_finds_its_threshold(tmp_path):
    thresholds = {"1.0": 1234.0, "0.85": 880.0, "0.7": 517.0}
    pool = ThresholdExecutor({f"robot.foot_scale={k}": v for k, v in thresholds.items()})
    axes = {"robot.foot_scale": [float(k) for k in thresholds]}
    overrides = [*QUICK, "sweep.resolution=1", "sweep.guess=none"]
    results = run_sweep(overrides, tmp_path, executor=pool, axes=axes)
    assert [r.search.max_survived for r in results] == list(thresholds.values())
    assert all(r.search.monotone for r in results)
    # One probe per cell per round, every cell at once: more trials in flight than workers.
    assert pool.max_in_flight >= len(thresholds) > pool.workers
    trials = pd.read_csv(tmp_path / "trials.csv")
    assert not trials.duplicated(["cell", "force_n"]).any()


@pytest.mark.slow
def test_sigkill_of_the_sweep_process_alone_leaves_no_worker(tmp_path):
    command = _quick_sweep_command(tmp_path)
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 120
    trials = tmp_path / "trials.csv"
    while time.monotonic() < deadline and not (
        trials.is_file() and len(trials.read_text().splitlines()) > 2
    ):
        time.sleep(0.2)
    workers = child_pids(process.pid)
    assert len(workers) >= 2  # the pool's workers (and the resource tracker)
    os.kill(process.pid, signal.SIGKILL)  # the main process only, not its group
    process.wait(timeout=10)
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and any(is_alive(w) for w in workers):
        time.sleep(0.2)
    assert not [w for w in workers if is_alive(w)]


class _ImpulseExecutor(ThresholdExecutor):
    """A trial survives iff its push impulse is at most 30 N s."""

    def wait(self):
        job, fn, args = self.queue.pop(0)
        if fn.__name__ == "unpushed_walk":
            return [(job, walked(args))]
        _, searched, impulse_ns, _, _ = args
        assert searched == "push.impulse_ns"
        return [(job, kept_row(impulse_ns <= 30.0))]


def test_a_sweep_searches_any_push_value_named_by_sweep_key(tmp_path):
    overrides = [*QUICK, "sweep.key=push.impulse_ns", "sweep.lo=5", "sweep.hi=80"]
    results = run_sweep(
        [*overrides, "sweep.resolution=0.5"],
        tmp_path,
        executor=_ImpulseExecutor({}),
        axes={"robot.foot_scale": [1.0]},
    )
    assert results[0].search.max_survived == 30.0
    assert list(pd.read_csv(tmp_path / "trials.csv").columns[:2]) == ["cell", "impulse_ns"]
    table = write_tables(results, tmp_path, "push.impulse_ns")
    assert table.loc[0, ["max_impulse_ns", "min_fallen_impulse_ns"]].tolist() == [30.0, 30.5]
    # At the paper's push but without a controller x foot grid: no paper values, none claimed.
    write_tables(results, tmp_path, "push.impulse_ns", paper=True)
    footnote = (tmp_path / "table.md").read_text().splitlines()[-1]
    assert footnote == "The largest push.impulse_ns survived, to the sweep's resolution."


def test_with_value_sets_one_number_and_validates_it():
    cfg = load_config([])
    assert with_value(cfg, "push.impulse_ns", 12.5).push.impulse_ns == 12.5
    assert (
        with_value(cfg, "robot.foot_scale", 0.7).robot
        == load_config(["robot.foot_scale=0.7"]).robot
    )
    with pytest.raises(ConfigError, match=r"push\.force_n: must be a finite number in"):
        with_value(cfg, "push.force_n", -1.0)
    with pytest.raises(ConfigError, match=r"push\.direction: not a number of the configuration"):
        with_value(cfg, "push.direction", 1.0)


class _RoundsExecutor(ThresholdExecutor):
    """Finishes every call in flight at once (a round), recording how many trials each held."""

    def __init__(self, thresholds, workers):
        super().__init__(thresholds)
        self.workers = workers
        self.rounds: list[int] = []

    def wait(self):
        done = []
        trials = sum(fn.__name__ != "unpushed_walk" for _, fn, _ in self.queue)
        while self.queue:
            self.queue.insert(0, self.queue.pop(0))
            done += super().wait()
        if trials:
            self.rounds.append(trials)
        return done


@pytest.mark.parametrize("workers", [1, 2, 3])
def test_a_one_cell_sweep_keeps_every_worker_busy_and_finds_the_same_threshold(tmp_path, workers):
    pool = _RoundsExecutor({"robot.foot_scale=1.0": 1234.0}, workers)
    axes = {"robot.foot_scale": [1.0]}
    results = run_sweep([*QUICK, "sweep.resolution=1"], tmp_path, executor=pool, axes=axes)
    assert results[0].search.max_survived == 1234.0 and results[0].search.monotone
    bracketing = pool.rounds[:-2]  # the last rounds re-check the bounds and the neighbourhood
    assert bracketing and all(n == workers for n in bracketing[:-1])


def test_a_sweep_resumes_on_other_workers_without_running_a_trial_again(tmp_path):
    """How many workers run (sweep.jobs, and the rounds they probe) is not what a sweep is."""
    thresholds = {"robot.foot_scale=1.0": 1234.0, "robot.foot_scale=0.7": 517.0}
    axes = {"robot.foot_scale": [1.0, 0.7]}
    first = run_sweep(
        [*QUICK, "sweep.resolution=1", "sweep.jobs=3"],
        tmp_path,
        executor=_RoundsExecutor(thresholds, 3),
        axes=axes,
    )

    class NoWork:
        workers = 1

        def submit(self, *args):
            raise AssertionError("a finished sweep must not run trials again")

        wait = close = submit

    again = run_sweep(
        [*QUICK, "sweep.resolution=1", "sweep.jobs=1"], tmp_path, executor=NoWork(), axes=axes
    )
    assert [r.search.max_survived for r in again] == [r.search.max_survived for r in first]
    assert [r.search.max_survived for r in again] == [1234.0, 517.0]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _dask(*args: str) -> subprocess.Popen:
    """A Dask command-line process (scheduler or worker) in its own process group."""
    return subprocess.Popen(
        [sys.executable, "-m", *args, "--no-dashboard"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )


@pytest.mark.slow
def test_a_dask_cluster_over_tcp_loses_no_trial_when_a_worker_dies(reference, tmp_path):
    """A scheduler and two workers as separate processes on 127.0.0.1, as the README starts
    them; one worker is killed mid-sweep: same table as the local executor, no trial twice."""
    distributed = pytest.importorskip("dask.distributed")
    table, _ = reference
    address = f"tcp://127.0.0.1:{_free_port()}"
    scheduler = _dask(
        "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", address.rsplit(":", 1)[1]
    )
    workers = [_dask("distributed.cli.dask_worker", address, "--nthreads", "1") for _ in range(2)]
    try:
        with distributed.Client(address, timeout="60s") as client:
            client.wait_for_workers(2, timeout=60)
        command = [
            *_quick_sweep_command(tmp_path)[:-4],
            "--executor",
            "dask",
            "--scheduler",
            address,
            "--out",
            str(tmp_path),
        ]
        sweep = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        trials = tmp_path / "trials.csv"
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not (
            trials.is_file() and len(trials.read_text().splitlines()) > 4
        ):
            time.sleep(0.1)
        assert sweep.poll() is None  # mid-sweep
        os.killpg(workers[0].pid, signal.SIGKILL)  # the nanny and its worker
        _, stderr = sweep.communicate(timeout=300)
        assert sweep.returncode == 0, stderr
    finally:
        for process in (*workers, scheduler):
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
    done = pd.read_csv(tmp_path / "trials.csv")
    assert not done.duplicated(["cell", "force_n"]).any()
    pd.testing.assert_frame_equal(
        pd.read_csv(tmp_path / "table.csv").drop(columns=COST), table.drop(columns=COST)
    )


def test_a_controller_grid_without_zmp_only_or_table_i_shows_neither(tmp_path):
    from camctl.sweep.runner import Cell, CellResult
    from camctl.sweep.search import SearchResult

    cells = [
        CellResult(
            Cell((("controller", name), ("robot.foot_scale", 1.0))),
            SearchResult(force, force + 1.0, [(force, True), (force + 1.0, False)]),
        )
        for name, force in (("busy_arms", 352.0), ("hqp_cam", 357.0))
    ]
    table = write_tables(cells, tmp_path, paper=True)
    assert pd.isna(table.loc[0, "paper_n"]) and pd.isna(table.loc[0, "over_zmp_only_pct"])
    text = (tmp_path / "table.md").read_text()
    assert "nan" not in text
    assert "| busy_arms    | 352 " in text and "357; paper 373" in text
    assert text.splitlines()[-1].endswith("; paper: the paper's Table I.")


class _UndecidedExecutor(ThresholdExecutor):
    """Every trial above 1000 N ends undecided (too short a trial); the others survive."""

    def wait(self):
        key, fn, args = self.queue.pop(0)
        if fn.__name__ == "unpushed_walk":
            return [(key, walked(args))]
        force = args[2]
        row = kept_row(True)
        if force > 1000.0:
            row.update(survived=False, outcome="undecided")
        return [(key, row)]


def test_an_undecided_trial_stops_the_sweep_and_never_counts_as_survived(tmp_path):
    from camctl.errors import StudyError
    from camctl.sweep.trial_log import TrialLog

    axes = {"robot.foot_scale": [1.0]}
    with pytest.raises(StudyError, match=r"push\.force_n=\d+: undecided.*lengthen sim\.duration_s"):
        run_sweep(
            [*QUICK, "sweep.resolution=1"], tmp_path, executor=_UndecidedExecutor({}), axes=axes
        )
    log = TrialLog(tmp_path / "trials.csv")
    undecided = [(force, row) for (_, force), row in log.rows.items() if force > 1000.0]
    assert undecided  # logged, as every finished trial is
    assert all(r["outcome"] == "undecided" and r["survived"] == "False" for _, r in undecided)
    # Resumed, the same trial is read back undecided and refused again, not taken as survived.
    with pytest.raises(StudyError, match="undecided"):
        run_sweep(
            [*QUICK, "sweep.resolution=1"], tmp_path, executor=_UndecidedExecutor({}), axes=axes
        )


def test_a_sweep_sets_each_trials_early_stop_and_refuses_it_given():
    from camctl.sweep.runner import _sweep_overrides

    assert _sweep_overrides(QUICK, load_config(QUICK).sweep)[-1] == "sim.verdict.stop=True"
    audit = [*QUICK, "sweep.early_stop=false"]
    assert _sweep_overrides(audit, load_config(audit).sweep)[-1] == "sim.verdict.stop=False"
    with pytest.raises(
        ConfigError, match=r"sim\.verdict\.stop: a sweep sets it from sweep\.early_stop"
    ):
        _sweep_overrides([*QUICK, "sim.verdict.stop=true"], load_config(QUICK).sweep)


def _grid_thresholds():
    """A 3 x 4 grid whose thresholds scale by axis (foot x onset), as a push atlas's do."""
    feet, starts = [1.0, 0.85, 0.7], [0.3, 0.35, 0.4, 0.45]
    return {
        (f"robot.foot_scale={f}", f"push.start_s={t}"): round(1500.0 * f * (1.0 + t), 0)
        for f in feet
        for t in starts
    }, {"robot.foot_scale": feet, "push.start_s": starts}


class _GridExecutor(ThresholdExecutor):
    """A trial survives iff its force is at most its cell's threshold (by foot and onset)."""

    def wait(self):
        key, fn, args = self.queue.pop(0)
        if fn.__name__ == "unpushed_walk":
            return [(key, walked(args))]
        overrides, _, force, _, _ = args
        return [(key, kept_row(force <= self.thresholds[overrides[-2:]]))]  # the cell's own

    def submit(self, fn, *args):
        key = super().submit(fn, *args)
        cells = {a[0][-2:] for _, f, a in self.queue if f.__name__ == "run_value"}
        self.max_cells_in_flight = max(getattr(self, "max_cells_in_flight", 0), len(cells))
        return key


def test_guessing_from_done_neighbours_finds_the_same_thresholds_in_fewer_trials(tmp_path):
    thresholds, axes = _grid_thresholds()
    counts = {}
    for guess in ("none", "neighbours"):
        folder = tmp_path / guess
        overrides = [*QUICK, "sweep.resolution=1", f"sweep.guess={guess}"]
        pool = _GridExecutor(thresholds)
        results = run_sweep(overrides, folder, executor=pool, axes=axes)
        assert [r.search.max_survived for r in results] == list(thresholds.values())
        trials = pd.read_csv(folder / "trials.csv")
        counts[guess] = len(trials)
        guesses = trials.groupby("cell", sort=False)["guess"].first()
        if guess == "none":
            assert guesses.isna().all()
        else:  # the first two open at once, with no neighbour done; every later one guesses
            assert guesses.isna().tolist() == [True, True] + [False] * (len(thresholds) - 2)
            # By their last, the guesses are within 5 % of the thresholds.
            assert abs(guesses.iloc[-1] / list(thresholds.values())[-1] - 1.0) < 0.05
    assert counts["neighbours"] < 0.8 * counts["none"]


def test_a_guessing_sweep_opens_no_more_cells_than_it_has_workers(tmp_path):
    thresholds, axes = _grid_thresholds()
    pool = _GridExecutor(thresholds)
    run_sweep([*QUICK, "sweep.resolution=1"], tmp_path, executor=pool, axes=axes)
    assert pool.max_cells_in_flight == pool.workers


class InterruptAfter:
    """An executor mixin: stops the sweep (Ctrl-C) once ``left`` trials have finished."""

    left = 0

    def wait(self):
        if self.left == 0:
            raise KeyboardInterrupt
        self.left -= self.queue[0][1].__name__ == "run_value"
        return super().wait()

    def abort(self):
        self.queue.clear()


class _InterruptingExecutor(InterruptAfter, _GridExecutor):
    """Stops the sweep after ``trials`` trials have finished."""

    def __init__(self, thresholds, trials):
        super().__init__(thresholds)
        self.left = trials


def test_a_resumed_guessing_sweep_keeps_its_cells_guesses_and_runs_no_trial_twice(tmp_path):
    thresholds, axes = _grid_thresholds()
    overrides = [*QUICK, "sweep.resolution=1"]
    whole = run_sweep(overrides, tmp_path / "whole", executor=_GridExecutor(thresholds), axes=axes)
    folder = tmp_path / "resumed"
    with pytest.raises(KeyboardInterrupt):
        run_sweep(overrides, folder, executor=_InterruptingExecutor(thresholds, 40), axes=axes)
    before = pd.read_csv(folder / "trials.csv")
    assert 0 < before["cell"].nunique() < len(thresholds)
    again = run_sweep(overrides, folder, executor=_GridExecutor(thresholds), axes=axes)
    after = pd.read_csv(folder / "trials.csv")
    assert [r.search.max_survived for r in again] == [r.search.max_survived for r in whole]
    assert not after.duplicated(["cell", "force_n"]).any()
    kept = after.groupby("cell")["guess"].first()
    assert kept.loc[before["cell"].unique()].equals(before.groupby("cell")["guess"].first())


def test_a_sweep_over_seeds_without_noise_gives_f50_at_the_max_force(tmp_path):
    results = run_sweep(QUICK, tmp_path, axes={"sim.seed": [0, 1, 2]})
    table = write_tables(results, tmp_path)
    survival = pd.read_csv(tmp_path / "survival.csv")
    assert len(survival) == 1 and survival["seeds"].iloc[0] == 3
    assert table["max_force_n"].nunique() == 1  # no noise: every seed is the same trial
    max_n = table["max_force_n"].iloc[0]
    assert max_n <= survival["f50_force_n"].iloc[0] <= max_n + 100  # within the resolution
    assert survival["sigma_force_n"].iloc[0] == 0.0
    assert "Survival over seeds" in (tmp_path / "table.md").read_text()
    from camctl.report.build import build_report

    written = build_report([tmp_path], tmp_path / "report")
    assert tmp_path / "report" / "survival.png" in written
