"""camctl render: poses recorded at the frame rate, frames drawn from them, the video encoded."""

import importlib.util

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from camctl.cli import app
from camctl.gl import offscreen_problem

runner = CliRunner()
PULSE = ["push.start_s=0.3", "push.duration_s=0.1", "sim.duration_s=0.6", "walking.stand_s=4"]
PENDULUM = ["push=pendulum_paper", "push.step=null", "push.start_s=0.75", "sim.duration_s=0.9"]
needs_gl = pytest.mark.skipif(bool(offscreen_problem()), reason="no off-screen OpenGL context")


def _run(tmp_path, name, overrides):
    folder = tmp_path / name
    result = runner.invoke(app, ["run", *overrides, "--out", str(folder), "-q"])
    assert result.exit_code == 0, result.output
    return folder


def _pose(frame: pd.DataFrame, t_s: float) -> np.ndarray:
    """The recorded pose at ``t_s`` (to the tick)."""
    k = int(np.abs(frame["t_s"] - t_s).argmin())
    assert abs(frame["t_s"].iloc[k] - t_s) <= 0.0005
    return frame[[c for c in frame.columns if c != "t_s"]].to_numpy()[k]


def test_the_pose_of_a_frame_at_a_snapshot_time_is_the_snapshots(tmp_path):
    folder = _run(tmp_path, "a", [*PULSE, "sim.snapshot_times_s=[0.2,0.4]", "sim.pose_fps=10"])
    poses, snaps = pd.read_csv(folder / "poses.csv"), pd.read_csv(folder / "snapshots.csv")
    assert list(poses["t_s"]) == pytest.approx([0.1 * k for k in range(6)])
    assert list(poses.columns) == list(snaps.columns)
    for t_s in (0.2, 0.4):
        assert np.array_equal(_pose(poses, t_s), _pose(snaps, t_s))


@needs_gl
@pytest.mark.skipif(importlib.util.find_spec("imageio_ffmpeg") is None, reason="no video extra")
def test_a_video_of_two_runs_side_by_side_has_a_frame_per_recorded_pose(tmp_path):
    import imageio_ffmpeg

    a = _run(tmp_path, "a", PULSE)
    b = _run(tmp_path, "b", [*PULSE, "push=none"])
    out = tmp_path / "v.mp4"
    args = ["render", str(a), str(b), "--out", str(out), "--width", "160", "--height", "120"]
    result = runner.invoke(app, [*args, "--fps", "15", "--start", "0.1"])
    assert result.exit_code == 0, result.output
    reader = imageio_ffmpeg.read_frames(str(out))
    meta = next(reader)
    assert meta["size"] == (320, 120)
    assert sum(1 for _ in reader) == 7  # 0.1 s to the last pose, 0.567 s, every 1/15 s
    too_fast = runner.invoke(app, [*args, "--fps", "60"])
    assert too_fast.exit_code == 2 and "kept poses at 30 per second" in too_fast.output


@needs_gl
def test_a_video_frame_at_a_snapshot_time_draws_the_snapshots_pose(tmp_path):
    from camctl.report.folders import read_run
    from camctl.report.video import Overlay, SceneView, labelled, video_frames

    run = read_run(_run(tmp_path, "p", [*PENDULUM, "sim.snapshot_times_s=[0.6]"]))  # frame 18
    (frame,) = video_frames([run], 30.0, 0.6, 0.6, (160, 120))
    snapshot = pd.read_csv(run.path / "snapshots.csv")
    view = SceneView(run, (160, 120))
    drawn = view.render(snapshot.iloc[0, 1:].to_numpy(), Overlay.at(run.timeseries, 0.6))
    view.close()
    assert np.array_equal(frame, labelled(drawn, run.label, 0.6))


@needs_gl
def test_the_push_arrow_and_the_bob_are_drawn(tmp_path):
    from camctl.report.folders import read_run
    from camctl.report.video import Overlay, SceneView, read_poses

    pulse = read_run(_run(tmp_path, "pulse", PULSE))
    view = SceneView(pulse, (160, 120))
    pose = _pose(read_poses(pulse), 1 / 3)  # in the push
    pushed = Overlay.at(pulse.timeseries, 1 / 3)
    assert pushed.push_n[0] < 0.0
    unpushed = Overlay(pushed.cp_m, pushed.zmp_m, np.zeros(3))
    assert not np.array_equal(view.render(pose, pushed), view.render(pose, unpushed))
    view.close()
    pendulum = read_run(_run(tmp_path, "pendulum", PENDULUM))
    view = SceneView(pendulum, (160, 120))
    poses = read_poses(pendulum)
    pose = _pose(poses, 0.6)  # the bob on its way, in front of the robot
    parked = pose.copy()
    pivot = [poses.columns.get_loc(f"mocap_0_{axis}") - 1 for axis in "xyz"]  # after t_s
    parked[pivot] = (0.0, 0.0, 4.0)
    assert not np.array_equal(view.render(pose, None), view.render(parked, None))
    view.close()


def test_without_the_video_extra_render_names_it_in_one_line(tmp_path, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)  # import fails
    result = runner.invoke(app, ["render", str(tmp_path), "--out", str(tmp_path / "v.mp4")])
    assert result.exit_code == 2
    assert result.output.strip().splitlines() == [
        "camctl: error: camctl render needs imageio-ffmpeg, the video extra: "
        "pip install 'camctl[video]'"
    ]
