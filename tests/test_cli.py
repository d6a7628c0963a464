"""Bad input gives one clear line naming the key, exit code 2, and no run folder."""

import signal
import subprocess
import sys
import time

import pytest
from typer.testing import CliRunner

from camctl.cli import app

runner = CliRunner()

BAD_INPUTS = [
    (
        ["foo.bar=1"],
        "foo.bar: unknown key; top-level keys: robot, sim, sensing, push, controller, gains",
    ),
    (["push.foo=1"], "push.foo: unknown key; allowed keys in push: force_n, impulse_ns, profile"),
    (["push=huge"], "push: unknown option 'huge'; choose one of: none, paper_317n, paper_350n"),
    (["controller=hqp"], "controller: unknown option 'hqp'; choose one of:"),
    (
        ["push.force_n=abc"],
        "push.force_n: Value 'abc' of type 'str' could not be converted to Float",
    ),
    (
        ["sim.log_every=0.5"],
        "sim.log_every: Value '0.5' of type 'float' could not be converted to Integer",
    ),
    (["robot.foot_scale=0"], "robot.foot_scale: must be a finite number in (0.25, 2]"),
    (["robot.foot_scale=-0.5"], "robot.foot_scale: must be a finite number in (0.25, 2]"),
    (["sim.duration_s=-1"], "sim.duration_s: must be a finite number in (0, 600]"),
    (["push.duration_s=-0.1"], "push.duration_s: must be a finite number in [0, 10]"),
    (["push.force_n=-350"], "push.force_n: must be a finite number in [0, 100000]"),
    (["sim.duration_s=5"], "push.start_s: the push starts at 7.5 s, after the trial ends"),
    (["push.direction=[0,0,0]"], "push.direction: must be a non-zero vector"),
    (
        ["robot.actuators=fast"],
        "robot.actuators: unknown name 'fast'; choose one of: paper_era, catalog",
    ),
    (["gains.joints.Tail_Joint=[1,1]"], "gains.joints.Tail_Joint: unknown key"),
    (["push.force_n"], "overrides: push.force_n is not key=value"),
    (
        ["solver=gurobi"],
        "solver: unknown option 'gurobi'; choose one of: daqp, daqp_qpsolvers, osqp, piqp, proxqp, "
        "quadprog",
    ),
    (["solver.name=gurobi"], "solver.name: QP solver 'gurobi' is not installed; available: "),
]


@pytest.mark.parametrize(("overrides", "message"), BAD_INPUTS)
def test_bad_input_is_one_line_exit_2_and_no_folder(tmp_path, overrides, message):
    out = tmp_path / "run"
    result = runner.invoke(app, ["run", *overrides, "--out", str(out), "--quiet"])
    assert result.exit_code == 2, result.output
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("camctl: error: ")
    assert message in lines[0]
    assert "Traceback" not in result.output
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []


def test_existing_output_folder_is_refused(tmp_path):
    out = tmp_path / "run"
    out.mkdir()
    (out / "keep.txt").write_text("x")
    result = runner.invoke(
        app, ["run", "sim.duration_s=0.01", "push=none", "--out", str(out), "-q"]
    )
    assert result.exit_code == 2
    assert "exists and is not empty" in result.stderr
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]


def test_a_short_run_writes_the_run_folder(tmp_path):
    import json

    import pandas as pd

    out = tmp_path / "run"
    result = runner.invoke(app, ["run", "push=none", "sim.duration_s=0.2", "--out", str(out), "-q"])
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == [
        "config.yaml",
        "meta.json",
        "metrics.csv",
        "poses.csv",
        "timeseries.csv",
    ]
    assert len(pd.read_csv(out / "poses.csv")) == 6  # 0.2 s at sim.pose_fps 30: frames 0 to 5
    metrics = pd.read_csv(out / "metrics.csv")
    assert len(metrics) == 1
    for column in ("survived", "fall_time_s", "peak_cp_error_m", "wall_time_s", "real_time_factor"):
        assert column in metrics.columns
    ts = pd.read_csv(out / "timeseries.csv")
    assert len(ts) == 40  # 0.2 s at 2 kHz, one row every 10 ticks
    meta = json.loads((out / "meta.json").read_text())
    assert {"git_sha", "versions", "host", "timings_s"} <= set(meta)
    assert "duration_s: 0.2" in (out / "config.yaml").read_text()


def test_every_command_has_help():
    for args in (["--help"], ["run", "--help"]):
        result = runner.invoke(app, args)
        assert result.exit_code == 0
        assert "Usage" in result.output


def test_config_lists_the_groups_and_prints_the_resolved_configuration():
    import yaml

    result = runner.invoke(app, ["config", "controller=qp_cam", "robot.foot_scale=0.7"])
    assert result.exit_code == 0, result.output
    table, _, resolved = result.stdout.partition("robot:\n")
    assert "stiff_elbows" in table and "qp_cam" in table and "paper_350n" in table
    cfg = yaml.safe_load("robot:\n" + resolved)
    assert cfg["robot"]["foot_scale"] == 0.7
    assert cfg["controller"]["name"] == "qp_cam" and cfg["controller"]["cam"]["w_q"] == 0.0
    bad = runner.invoke(app, ["config", "push.force_n=-1"])
    assert bad.exit_code == 2 and "push.force_n: must be" in bad.stderr


SHORT = ["push=none", "sim.duration_s=0.05", "-q"]


@pytest.mark.parametrize(
    ("out", "message"),
    [
        ("/proc/camctl-test", "cannot create it (No such file or directory)"),
        ("x" * 300, "cannot create it (File name too long)"),
        ("/dev/null", "is not a folder"),
        ("", "--out: is empty or '.'"),
    ],
)
def test_an_output_that_cannot_be_made_is_one_line_exit_2(tmp_path, out, message):
    target = out if out.startswith("/") or not out else str(tmp_path / out)
    result = runner.invoke(app, ["run", *SHORT, "--out", target])
    assert result.exit_code == 2
    assert message in result.output and "Traceback" not in result.output


def test_a_failed_run_removes_the_parents_it_made_and_stale_stagings(tmp_path):
    nested = tmp_path / "a" / "b" / "c"
    result = runner.invoke(
        app, ["run", *SHORT, "gains.joints.NoSuch_Joint=[1,1]", "--out", str(nested)]
    )
    assert result.exit_code == 2 and not (tmp_path / "a").exists()
    stale = tmp_path / ".r.partial-999999999"  # a run killed with SIGKILL: its pid is gone
    stale.mkdir()
    assert runner.invoke(app, ["run", *SHORT, "--out", str(tmp_path / "r")]).exit_code == 0
    assert not stale.exists() and (tmp_path / "r" / "metrics.csv").is_file()


@pytest.mark.slow
def test_sigterm_stops_a_run_with_one_line_and_leaves_nothing(tmp_path):
    out = tmp_path / "a" / "run"
    command = [sys.executable, "-m", "camctl.cli", "run", "push=none", "sim.duration_s=20"]
    process = subprocess.Popen(
        [*command, "-q", "--out", str(out)], stderr=subprocess.PIPE, text=True
    )
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not any(tmp_path.rglob(".run.partial-*")):
        time.sleep(0.1)
    time.sleep(1.0)
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=30)
    assert process.returncode == 143
    assert stderr.strip() == "camctl: run interrupted; nothing was written"
    assert list(tmp_path.iterdir()) == []


def test_progress_in_a_log_is_plain_lines_and_quiet_is_silent(tmp_path, monkeypatch):
    import camctl.progress_display as progress_display

    monkeypatch.setattr(progress_display, "PLAIN_EVERY_S", 0.0)
    result = runner.invoke(
        app, ["run", "push=none", "sim.duration_s=0.2", "--out", str(tmp_path / "a")]
    )
    assert result.exit_code == 0
    lines = [line for line in result.output.splitlines() if line.startswith("trial: ")]
    assert lines and all(line.endswith("%, hqp_cam") for line in lines)  # no bar, no escapes
    quiet = runner.invoke(app, ["run", *SHORT, "--out", str(tmp_path / "b")])
    assert not [line for line in quiet.output.splitlines() if line.startswith("trial: ")]
    assert "<bool>" not in runner.invoke(app, ["sweep", "--help"]).output


def test_tables_are_not_cut_to_80_columns_in_a_pipe():
    """Printed to a pipe or a log (not a terminal), the budget's tables keep every digit."""
    result = CliRunner().invoke(app, ["budget"])
    assert result.exit_code == 0, result.output
    assert "H_y to max" in result.output and "…" not in result.output
    assert "4.305" in result.output  # waist pitch's A_y, whole


def test_config_keys_lists_every_key_with_its_type_value_and_rule():
    from camctl.config import numeric_keys

    result = CliRunner().invoke(app, ["config", "robot.foot_scale=0.7", "--keys"])
    assert result.exit_code == 0, result.output
    rows = {line.split("│")[1].strip(): line for line in result.output.splitlines() if "│" in line}
    assert set(numeric_keys()) <= set(rows)  # every number of the schema, and more
    foot = [cell.strip() for cell in rows["robot.foot_scale"].split("│")[1:5]]
    assert foot[:3] == ["robot.foot_scale", "float", "0.7"] and foot[3].startswith("in (0.25, 2]")
    assert "list[float]" in rows["sim.snapshot_times_s"]  # not eaten as markup
    assert "one of stand, zmp_only, qp_cam, hqp_cam" in rows["controller.name"]


def test_meta_says_whether_the_code_that_ran_is_its_commit(tmp_path):
    import subprocess

    from camctl.run_folder import git_dirty

    assert git_dirty(tmp_path) is None  # not a repository
    git = ["git", "-c", "user.name=t", "-c", "user.email=t@t"]
    subprocess.run([*git, "init", "-q"], cwd=tmp_path, check=True)
    (tmp_path / "a.py").write_text("x = 1\n")
    subprocess.run([*git, "add", "a.py"], cwd=tmp_path, check=True)
    subprocess.run([*git, "commit", "-qm", "a"], cwd=tmp_path, check=True)
    assert git_dirty(tmp_path) is False
    (tmp_path / "a.py").write_text("x = 2\n")
    assert git_dirty(tmp_path) is True  # an edited file
    subprocess.run([*git, "checkout", "-q", "a.py"], cwd=tmp_path, check=True)
    (tmp_path / "b.py").write_text("")
    assert git_dirty(tmp_path) is True  # a new one
