"""``camctl render``: a video of run folders, side by side."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from camctl.cli.app import command, console, out_option
from camctl.errors import ConfigError


@command
def render(
    folders: Annotated[
        list[Path], typer.Argument(help="Run folders, drawn side by side.", show_default=False)
    ],
    out: Annotated[list[Path], out_option("The video (.mp4).")] = [Path("outputs/run.mp4")],  # noqa: B006 (typer reads the default, nothing mutates it)
    fps: Annotated[
        float, typer.Option(help="Frames per second, in real time; at most the runs' sim.pose_fps.")
    ] = 30.0,
    start: Annotated[float, typer.Option(help="First frame's time (s).")] = 0.0,
    end: Annotated[float, typer.Option(help="Last frame's time (s); default: the end.")] = 1e9,
    width: Annotated[int, typer.Option(help="Width of each run's picture (pixels, even).")] = 480,
    height: Annotated[int, typer.Option(help="Height of the pictures (pixels, even).")] = 400,
) -> None:
    """A video of runs from their recorded poses, side by side, in real time.

    Per run: the scene (a pendulum's bob too), the push as an arrow, the CP (blue) and ZMP
    (orange) on the floor, the time. Needs the video extra (pip install 'camctl[video]') and
    an off-screen OpenGL context (MUJOCO_GL=egl). Example: camctl render
    reports/paper/fig9/hqp_cam reports/paper/fig9/qp_cam --out fig9.mp4 --start 7 --end 11
    """
    _check(fps, start, end, width, height)
    from camctl.gl import offscreen_problem
    from camctl.report.folders import read_run
    from camctl.report.video import RenderError, encoder, video_frames, write_video
    from camctl.run_folder import check_output

    encoder()
    check_output(out[0], "file")
    if problem := offscreen_problem():
        raise RenderError(f"cannot render: {problem}; set MUJOCO_GL=egl or osmesa")
    runs = [read_run(folder) for folder in folders]
    out[0].parent.mkdir(parents=True, exist_ok=True)
    count = write_video(video_frames(runs, fps, start, end, (width, height)), out[0], fps)
    console.print(f"{count} frames at {fps:g} fps -> {out[0]}", highlight=False)


def _check(fps: float, start: float, end: float, width: int, height: int) -> None:
    """Refuse options no video can have, naming the option."""
    if not 0.0 < fps <= 240.0:
        raise ConfigError("--fps", f"must be in (0, 240], got {fps:g}")
    if not 0.0 <= start < end:
        raise ConfigError("--start", f"must be at least 0 and before --end, got {start:g}")
    for name, value in (("--width", width), ("--height", height)):
        if not (16 <= value <= 4096 and value % 2 == 0):
            raise ConfigError(name, f"must be an even number of pixels, 16 to 4096, got {value}")
