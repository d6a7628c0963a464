"""Hostile environments and damaged inputs: one line and exit 2, nothing written, no traceback."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from test_fuzz import _assert_one_line_exit_2, runner

from camctl import gl
from camctl.cli import app

TRIAL = ["push=none", "sim.duration_s=0.1", "-q"]


def _cli(args, cwd=None, env=None, stdout=subprocess.PIPE):
    """camctl in a child process (what a shell does), with its stderr lines."""
    done = subprocess.run(
        [sys.executable, "-m", "camctl.cli", *args],
        cwd=cwd,
        env={**os.environ, **(env or {})},
        stdout=stdout,
        stderr=subprocess.PIPE,
        text=True,
        timeout=300,
    )
    return done.returncode, [line for line in done.stderr.splitlines() if line.strip()]


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory):
    """A real run folder of a 0.1 s trial, to be copied and damaged."""
    folder = tmp_path_factory.mktemp("runs") / "run"
    result = runner.invoke(app, ["run", *TRIAL, "--out", str(folder)])
    assert result.exit_code == 0, result.output
    return folder


def _damaged(run_folder, tmp_path, file, damage):
    copy = tmp_path / "in" / "run"
    shutil.copytree(run_folder, copy)
    path = copy / file
    if damage is None:
        path.unlink()
    else:
        path.write_bytes(damage(path.read_bytes()))
    return copy


@pytest.fixture
def nothing(tmp_path):
    (tmp_path / "nothing").mkdir()
    return tmp_path / "nothing"


DAMAGES = {
    "half a metrics.csv": ("metrics.csv", lambda b: b[: len(b) * 3 // 4], "cut short"),
    "an empty metrics.csv": ("metrics.csv", lambda b: b"", "metrics.csv: is empty"),
    "a metrics.csv without its row": (
        "metrics.csv",
        lambda b: b.split(b"\n")[0] + b"\n",
        "metrics.csv: is not one row of a run's metrics",
    ),
    "no metrics.csv": ("metrics.csv", None, "metrics.csv: cannot be read (No such file"),
    "a text push.force_n": (
        "config.yaml",
        lambda b: re.sub(rb"\n  force_n: [^\n]*", b"\n  force_n: abc", b, count=1),
        "config.yaml: push.force_n is 'abc', not a number",
    ),
    "a text t_s": (
        "timeseries.csv",
        lambda b: re.sub(rb"\n[^,\n]*,", b"\nabc,", b, count=1),
        "column t_s holds text",
    ),
    "a timeseries.csv cut in a line": ("timeseries.csv", lambda b: b[:-7], "cut short"),
    "a timeseries.csv cut at a line": (
        "timeseries.csv",
        lambda b: b"\n".join(b.split(b"\n")[:5]) + b"\n",
        "(a file cut short)",
    ),
    "a junk config.yaml": ("config.yaml", lambda b: b"{[: not yaml", "config.yaml: not YAML"),
    "a config.yaml without controller": (
        "config.yaml",
        lambda b: b"push:\n  force_n: 1\n",
        "config.yaml: has no 'controller' section",
    ),
}


@pytest.mark.parametrize("case", DAMAGES, ids=list(DAMAGES))
def test_report_refuses_a_damaged_run_folder_naming_the_file(run_folder, tmp_path, nothing, case):
    file, damage, message = DAMAGES[case]
    folder = _damaged(run_folder, tmp_path, file, damage)
    out = tmp_path / "report"
    result = runner.invoke(app, ["report", str(folder), "--out", str(out)])
    _assert_one_line_exit_2(result, message, nothing)
    assert str(folder / file) in result.stderr
    assert not out.exists()


def test_the_undamaged_run_folder_reports(run_folder, tmp_path):
    result = runner.invoke(app, ["report", str(run_folder), "--out", str(tmp_path / "r"), "-q"])
    assert result.exit_code == 0, result.output


@pytest.mark.parametrize("kind", ["/proc/camctl/report", "a file", "a dangling link"])
def test_report_refuses_an_out_it_cannot_create(run_folder, tmp_path, nothing, kind):
    out = Path(kind)
    if kind == "a file":
        out = tmp_path / "file"
        out.write_text("x")
    elif kind == "a dangling link":
        out = tmp_path / "link"
        out.symlink_to(tmp_path / "missing")
    result = runner.invoke(app, ["report", str(run_folder), "--out", str(out)])
    _assert_one_line_exit_2(result, f"--out {out}", nothing)


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into a read-only folder")
def test_report_refuses_a_read_only_out(run_folder, tmp_path, nothing):
    locked = tmp_path / "locked"
    locked.mkdir(mode=0o555)
    result = runner.invoke(app, ["report", str(run_folder), "--out", str(locked / "r")])
    _assert_one_line_exit_2(result, "cannot write it", nothing)


def _no_trial(monkeypatch):
    import camctl.bench
    import camctl.trial

    def fail(*args, **kwargs):
        pytest.fail("a trial ran before the refusal")

    monkeypatch.setattr(camctl.trial, "run_trial", fail)
    monkeypatch.setattr(camctl.bench, "bench", fail)


@pytest.mark.parametrize("controllers", ["", ",", " , "])
def test_bench_refuses_no_controllers_before_any_trial(monkeypatch, nothing, controllers):
    _no_trial(monkeypatch)
    out = nothing / "b.csv"
    result = runner.invoke(app, ["bench", "--controllers", controllers, "--out", str(out)])
    _assert_one_line_exit_2(result, "--controllers: names no controller", nothing)


@pytest.mark.parametrize("out", ["/proc/camctl/b.csv", "folder", "dangling"])
def test_bench_refuses_an_out_it_cannot_write_before_any_trial(monkeypatch, nothing, out):
    _no_trial(monkeypatch)
    target = Path(out)
    if out == "folder":
        target = nothing / "folder"
        target.mkdir()
    elif out == "dangling":
        target = nothing.parent / "dangling.csv"
        target.symlink_to(nothing.parent / "missing.csv")
    result = runner.invoke(app, ["bench", "--controllers", "hqp_cam", "--out", str(target)])
    assert result.exit_code == 2, result.output
    assert result.stderr.startswith(f"camctl: error: --out {target}")
    assert len(result.stderr.strip().splitlines()) == 1
    assert list(nothing.iterdir()) == ([target] if out == "folder" else [])


def test_run_refuses_a_dangling_symlink_before_its_trial(monkeypatch, tmp_path):
    _no_trial(monkeypatch)
    link = tmp_path / "link"
    link.symlink_to(tmp_path / "missing")
    result = runner.invoke(app, ["run", *TRIAL, "--out", str(link)])
    assert result.exit_code == 2, result.output
    assert "is a symbolic link" in result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link"]


def test_an_unknown_mujoco_gl_turns_rendering_off_and_every_command_works(tmp_path):
    assert gl._problem("foo").startswith("MUJOCO_GL=foo is not a back-end MuJoCo knows")
    assert gl._problem("glfw") == gl._problem("off") == ""
    assert "cgl" in gl.valid_backends("Darwin") and "cgl" not in gl.valid_backends("Linux")
    code, lines = _cli(["config", "push=none"], env={"MUJOCO_GL": "foo"}, cwd=tmp_path)
    assert code == 0
    assert lines == [
        "camctl: MUJOCO_GL=foo is not a back-end MuJoCo knows (one of: disable, disabled, off, "
        "false, 0, enable, enabled, on, true, 1, glfw, glx, egl, osmesa); rendering is off"
    ]
    code, lines = _cli(["run", *TRIAL, "--out", "r"], env={"MUJOCO_GL": "foo"}, cwd=tmp_path)
    assert code == 0 and (tmp_path / "r" / "metrics.csv").is_file()


def test_a_deleted_working_directory_is_one_line(tmp_path):
    gone = tmp_path / "gone"
    gone.mkdir()
    script = (
        "import os, sys, runpy; os.chdir(sys.argv[1]); os.rmdir(sys.argv[1]); "
        "sys.argv = ['camctl', 'run', 'push=none', 'sim.duration_s=0.1', '-q']; "
        "runpy.run_module('camctl.cli', run_name='__main__')"
    )
    done = subprocess.run(
        [sys.executable, "-c", script, str(gone)], capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 2
    assert done.stderr.strip() == (
        "camctl: error: working directory: no longer exists; cd to an existing folder"
    )


@pytest.mark.parametrize(
    ("redirect", "message"),
    [
        (">/dev/full", "camctl: error: cannot write the output: No space left on device"),
        (">&-", "camctl: error: standard output is closed"),
    ],
)
@pytest.mark.parametrize("args", ["config push=none", "--help"])
def test_standard_output_that_cannot_be_written_is_one_line(tmp_path, redirect, message, args):
    done = subprocess.run(
        f"'{sys.executable}' -m camctl.cli {args} {redirect}",
        shell=True,
        cwd=tmp_path,
        stderr=subprocess.PIPE,
        text=True,
        timeout=300,
    )
    assert (done.returncode, done.stderr.strip()) == (2, message)
