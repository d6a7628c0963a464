"""The snapshot strip of the paper's Fig. 5: HQP and QP at the same instants, rendered offscreen.

Rendering uses MuJoCo's own renderer and needs an OpenGL context without a screen: set
``MUJOCO_GL=egl`` (or ``osmesa``). Everything else in the report works without it.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

import matplotlib.pyplot as plt
import mujoco
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from camctl.config import section_config
from camctl.push.params import PushConfig
from camctl.push.resolve import scene_of
from camctl.report.folders import Run, known_config
from camctl.robot.model import load_robot
from camctl.robot.params import RobotConfig
from camctl.timeseries import set_pose


def run_scene(run: Run) -> mujoco.MjModel:
    """The MuJoCo scene a run ran in: its robot, and its push's rig if any."""
    push = known_config(PushConfig, run.config["push"])
    dt_s = float(run.config.get("sim", {}).get("dt_s", 0.0005))
    return load_robot(
        section_config(RobotConfig, run.config["robot"]), scene_of(push, dt_s)
    ).mj_model


def side_view(
    model: mujoco.MjModel, height: int, width: int, elevation_deg: float, distance_m: float
) -> tuple[mujoco.Renderer, mujoco.MjvCamera]:
    """An off-screen renderer of the scene and a free camera on its side (+y looking at -y).

    Raises:
        RuntimeError: No OpenGL context can be made (MUJOCO_GL unset or unsupported).
    """
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.azimuth, camera.elevation, camera.distance = 90.0, elevation_deg, distance_m
    with warnings.catch_warnings():  # GLFW's "DISPLAY is missing": the error raised says so
        warnings.filterwarnings("ignore", module="glfw")
        return mujoco.Renderer(model, height, width), camera


def render_poses(
    run: Run, poses: np.ndarray, size: tuple[int, int] = (360, 300)
) -> list[np.ndarray]:
    """Images (H x W x 3) of the run's scene at each pose, seen from its side, tracking the pelvis.

    Args:
        run: The run (its robot and push give the scene).
        poses: One row per image: the scene's pose (``camctl.timeseries.pose_of``).
        size: Height and width (pixels).

    Raises:
        RuntimeError: No OpenGL context can be made (MUJOCO_GL unset or unsupported).
    """
    model = run_scene(run)
    data = mujoco.MjData(model)
    renderer, camera = side_view(model, size[0], size[1], -8.0, 2.6)
    images = []
    with renderer:
        for pose in poses:
            set_pose(model, data, pose)
            camera.lookat[:] = [data.qpos[0], data.qpos[1], 0.75]
            renderer.update_scene(data, camera)
            images.append(renderer.render().copy())
    return images


def snapshot_strip(runs: Sequence[tuple[Run, pd.DataFrame]]) -> Figure:
    """A grid of snapshots: one row per run, one column per saved instant.

    Args:
        runs: (run, snapshots DataFrame with t_s and qpos_* columns) pairs, sharing the instants.
    """
    times = list(runs[0][1]["t_s"])
    fig, axes = plt.subplots(
        len(runs), len(times), figsize=(1.6 * len(times), 2.1 * len(runs)), squeeze=False
    )
    for row, (run, snaps) in enumerate(runs):
        poses = snaps[[c for c in snaps.columns if c.startswith(("qpos_", "mocap_"))]].to_numpy()
        for col, image in enumerate(render_poses(run, poses)):
            ax = axes[row][col]
            ax.imshow(image)
            ax.set_xticks([])
            ax.set_yticks([])
            if row == 0:
                ax.set_title(f"{times[col]:.1f} s", fontsize=9)
            if col == 0:
                ax.set_ylabel(run.label, fontsize=9)
    fig.suptitle(
        f"Snapshots, {runs[0][0].scenario.title}"
        + (
            f" at {runs[0][0].push_start_s:g} s (the paper's Fig. 5)"
            if runs[0][0].scenario.paper_force_n
            else ""
        ),
        fontsize=10,
    )
    fig.tight_layout()
    return fig
