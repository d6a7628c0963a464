"""Ctrl-C and SIGTERM stop a command at once: one line, exit 130 / 143, the handler restored.

A sweep stopped so ends its workers' trials in flight instead of waiting for them, and keeps
every trial that finished.
"""

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import child_pids, ctrl_c_default, is_alive
from typer.testing import CliRunner

from camctl.cli import app
from camctl.sweep.executors import LocalExecutor, run_all

runner = CliRunner()


def _mark_and_sleep(folder: str, name: str, seconds: float) -> str:
    """A call that says it started, sleeps, then says it finished."""
    Path(folder, f"started-{name}").touch()
    time.sleep(seconds)
    Path(folder, f"finished-{name}").touch()
    return name


def _wait_for(condition, seconds=120.0):
    """Poll condition until it holds; fail after ``seconds``."""
    deadline = time.monotonic() + seconds
    while not condition():
        assert time.monotonic() < deadline, "timed out waiting"
        time.sleep(0.1)


def test_abort_ends_the_local_workers_and_their_calls_in_flight(tmp_path):
    pool = LocalExecutor(2)
    for name in "abc":  # two run, one waits
        pool.submit(_mark_and_sleep, str(tmp_path), name, 30.0)
    _wait_for(lambda: len(list(tmp_path.glob("started-*"))) == 2)
    workers = list(pool._pool._processes.values())  # the pool's own, not earlier tests' children
    assert len(workers) == 2 and all(w.is_alive() for w in workers)
    pool.abort()
    assert not [w for w in workers if is_alive(w.pid)]  # by the pid: the pool may reap them
    assert list(tmp_path.glob("finished-*")) == []  # ended, not waited for
    assert len(list(tmp_path.glob("started-*"))) == 2  # the waiting call never started


def test_a_local_worker_leaves_ctrl_c_to_the_sweep():
    """Ctrl-C in a terminal reaches the workers too: they ignore it (an idle one would die with
    a traceback), and the sweep stops them."""
    pool = LocalExecutor(1)
    try:
        [(_, handler)] = list(run_all(pool, signal.getsignal, [(signal.SIGINT,)]))
    finally:
        pool.close()
    assert handler == signal.SIG_IGN


def _sigterm_to_self(*args, **kwargs):
    """Stand-in for the command's work: SIGTERM to this process, as `kill PID` sends it."""
    assert callable(signal.getsignal(signal.SIGTERM)), "no SIGTERM handler while it runs"
    signal.raise_signal(signal.SIGTERM)
    raise AssertionError("SIGTERM did not stop the command")


@pytest.mark.parametrize("command", ["bench", "config"])
def test_sigterm_stops_bench_and_config_with_one_line_and_143(monkeypatch, command):
    monkeypatch.setattr("camctl.config.load_config", _sigterm_to_self)
    result = runner.invoke(app, [command])
    assert result.exit_code == 143, result.output
    assert result.stderr == f"camctl: {command} interrupted\n"


def test_the_cli_in_process_leaves_the_sigterm_handler_as_it_was(monkeypatch):
    def mine(signum, frame):
        raise AssertionError("not called")

    previous = signal.signal(signal.SIGTERM, mine)
    try:
        assert runner.invoke(app, ["config"]).exit_code == 0
        assert signal.getsignal(signal.SIGTERM) is mine
        assert runner.invoke(app, ["config", "push.foo=1"]).exit_code == 2
        assert signal.getsignal(signal.SIGTERM) is mine
        monkeypatch.setattr("camctl.config.load_config", _sigterm_to_self)
        assert runner.invoke(app, ["config"]).exit_code == 143
        assert signal.getsignal(signal.SIGTERM) is mine
    finally:
        signal.signal(signal.SIGTERM, previous)


# Standing trials too light to fall (at most 20 N): a cheap cell of 1 s trials and an expensive
# one of 120 s (about a minute of wall time each), one trial of each at once on two workers. As
# soon as a cheap trial is logged, an expensive one is in flight for most of a minute more.
LONG_TRIALS = [
    "controller=stand",
    "push.start_s=0.3",
    "sweep.lo=0",
    "sweep.hi=20",
    "sweep.resolution=1",
    "sweep.branch=false",
    "--axis",
    "sim.duration_s=1,120",
    "--jobs",
    "2",
    "--quiet",
]


@pytest.mark.slow
@pytest.mark.parametrize(("sig", "code"), [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_a_stopped_sweep_ends_its_trials_in_flight_and_keeps_the_finished(tmp_path, sig, code):
    command = [sys.executable, "-m", "camctl.cli", "sweep", *LONG_TRIALS, "--out", str(tmp_path)]
    process = subprocess.Popen(
        command,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        preexec_fn=ctrl_c_default,
    )
    try:
        _stop_and_check(process, tmp_path / "trials.csv", sig, code)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)  # whatever the checks found still running
    assert json.loads((tmp_path / "meta.json").read_text())["status"] == "interrupted"


def _stop_and_check(process, trials, sig, code):
    """Signal the sweep once a trial is logged; all gone in 10 s, with the trials logged before."""
    _wait_for(lambda: trials.is_file() and len(trials.read_text().splitlines()) > 1)
    workers = child_pids(process.pid)
    done = trials.read_text().splitlines()[1:]
    assert len(workers) >= 2 and done  # the pool's workers (and the resource tracker)
    # SIGTERM as `kill PID` sends it; SIGINT as Ctrl-C in a terminal, to the whole group.
    process.send_signal(sig) if sig == signal.SIGTERM else os.killpg(process.pid, sig)
    stopped = time.monotonic()
    while time.monotonic() - stopped < 10 and (
        process.poll() is None or any(map(is_alive, workers))
    ):
        time.sleep(0.1)
    assert process.poll() is not None and not [w for w in workers if is_alive(w)]
    assert process.returncode == code
    assert process.stderr.read() == "camctl: sweep interrupted; rerun the same command to resume\n"
    assert set(done) <= set(trials.read_text().splitlines()[1:])


def test_the_signals_held_while_a_stopped_sweep_ends_its_workers_are_restored():
    from camctl.sweep.executors import signals_held

    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    with signals_held():
        assert signal.getsignal(signal.SIGINT) == signal.getsignal(signal.SIGTERM) == signal.SIG_IGN
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before


def test_a_sweep_that_stops_on_an_error_is_marked_failed(monkeypatch, tmp_path):
    import camctl.cli.sweep
    from camctl.errors import ConfigError

    def started_then_fails(args, axes, folder, started_meta, quiet):
        folder.mkdir()  # claimed, as run_sweep does before it calls started_meta
        started_meta()
        raise ConfigError("push.force_n", "a trial refused it")

    monkeypatch.setattr(camctl.cli.sweep, "_sweep_with_bar", started_then_fails)
    out = tmp_path / "sweep"
    result = CliRunner().invoke(app, ["sweep", "--out", str(out)])
    assert result.exit_code == 2
    assert json.loads((out / "meta.json").read_text())["status"] == "failed"
