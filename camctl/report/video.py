"""A video of run folders: their recorded poses rendered offscreen, side by side.

A run folder records what its video needs: the scene's pose (qpos, and the mocap pose of a
pendulum's pivot) at ``sim.pose_fps`` in poses.csv, beside the time series whose CP, ZMP and
push force are drawn over it. Nothing is simulated again. Each frame shows, per run: the scene
(with the pendulum's bob, if any), the push drawn as an arrow into the pushed body while a
force pulse acts, the CP (blue) and ZMP (orange) as discs on the floor, the run's name and the
time. Rendering needs an OpenGL context without a screen, as the snapshot strip does
(``MUJOCO_GL=egl``). The encoder is imageio-ffmpeg, the ``video`` extra.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

import mujoco
import numpy as np
import pandas as pd
from PIL import Image, ImageDraw

from camctl.errors import CamctlError
from camctl.push.params import PushConfig
from camctl.report.folders import Run, known_config
from camctl.report.snapshots import run_scene, side_view
from camctl.timeseries import set_pose

CP_RGBA = (0.15, 0.35, 0.95, 1.0)
ZMP_RGBA = (1.0, 0.55, 0.0, 1.0)
ARROW_RGBA = (0.9, 0.1, 0.1, 1.0)
MARKER_RADIUS_M = 0.04
ARROW_M_PER_N = 0.5 / 350.0
"""Arrow length per newton of push: the paper's 350 N is half a metre."""
ARROW_WIDTH_M = 0.025


class RenderError(CamctlError):
    """A run folder cannot be rendered: no poses, or no encoder."""


@dataclass(frozen=True, slots=True)
class Overlay:
    """What is drawn over a frame of one run, from its time series (world frame).

    Attributes:
        cp_m: Capture point x, y (m).
        zmp_m: Measured ZMP x, y (m); NaN without contact.
        push_n: Push force (N) on the pushed body; zero when none acts.
    """

    cp_m: np.ndarray
    zmp_m: np.ndarray
    push_n: np.ndarray

    @classmethod
    def at(cls, ts: pd.DataFrame, t_s: float) -> Overlay:
        """The overlay of the time-series row nearest ``t_s``."""
        row = ts.iloc[int(np.abs(ts["t_s"].to_numpy() - t_s).argmin())]
        return cls(
            cp_m=row[["cp_x_m", "cp_y_m"]].to_numpy(float),
            zmp_m=row[["zmp_x_m", "zmp_y_m"]].to_numpy(float),
            push_n=row[["push_fx_n", "push_fy_n", "push_fz_n"]].to_numpy(float),
        )


def read_poses(run: Run) -> pd.DataFrame:
    """A run folder's poses.csv.

    Raises:
        RenderError: The folder has none (``sim.pose_fps=0``, or a run older than it).
    """
    path = run.path / "poses.csv"
    if not path.is_file():
        raise RenderError(f"{run.path}: no poses.csv; run it again with sim.pose_fps > 0")
    return pd.read_csv(path)


class SceneView:
    """One run's scene, rendered at its poses with its overlays, seen from the side.

    Args:
        run: The run (its robot and push give the scene).
        size: Width and height of a frame (pixels).
    """

    def __init__(self, run: Run, size: tuple[int, int]) -> None:
        push = known_config(PushConfig, run.config["push"])
        self.model = run_scene(run)
        self.data = mujoco.MjData(self.model)
        self.body = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, push.body)
        self.draws_push = not push.is_pendulum  # a pendulum's bob is in the scene itself
        self.renderer, self.camera = side_view(self.model, size[1], size[0], -20.0, 3.2)

    def render(self, pose: np.ndarray, overlay: Overlay | None) -> np.ndarray:
        """The image (H x W x 3) of the scene at a pose (``camctl.timeseries.pose_of``)."""
        model, data = self.model, self.data
        set_pose(model, data, pose)
        self.camera.lookat[:] = [data.qpos[0], data.qpos[1], 0.75]
        self.renderer.update_scene(data, self.camera)
        if overlay is not None:
            self._draw(overlay)
        return self.renderer.render().copy()

    def _draw(self, overlay: Overlay) -> None:
        """Add the CP and ZMP discs and the push arrow to the scene about to be rendered."""
        scene = self.renderer.scene
        for xy, rgba in ((overlay.cp_m, CP_RGBA), (overlay.zmp_m, ZMP_RGBA)):
            if np.all(np.isfinite(xy)):
                _add_geom(scene, mujoco.mjtGeom.mjGEOM_CYLINDER, rgba)
                geom = scene.geoms[scene.ngeom - 1]
                geom.size[:] = (MARKER_RADIUS_M, MARKER_RADIUS_M, 0.002)
                geom.pos[:] = (xy[0], xy[1], 0.003)
        force = overlay.push_n
        if self.draws_push and np.linalg.norm(force) > 0.0:
            head = self.data.xipos[self.body]
            tail = head - ARROW_M_PER_N * force
            _add_geom(scene, mujoco.mjtGeom.mjGEOM_ARROW, ARROW_RGBA)
            mujoco.mjv_connector(
                scene.geoms[scene.ngeom - 1], mujoco.mjtGeom.mjGEOM_ARROW, ARROW_WIDTH_M, tail, head
            )

    def close(self) -> None:
        """Free the renderer's context."""
        self.renderer.close()


def _add_geom(scene: mujoco.MjvScene, kind: int, rgba: tuple[float, ...]) -> None:
    """Append a decorative geom of ``kind`` to the scene (sized and placed by the caller)."""
    if scene.ngeom >= scene.maxgeom:
        return
    mujoco.mjv_initGeom(
        scene.geoms[scene.ngeom],
        kind,
        np.zeros(3),
        np.zeros(3),
        np.eye(3).ravel(),
        np.array(rgba, dtype=np.float32),
    )
    scene.ngeom += 1


def frame_times_s(
    poses: Sequence[pd.DataFrame], fps: float, start_s: float, end_s: float
) -> np.ndarray:
    """The video's frame times: every 1 / fps from ``start_s`` to the end every run reaches."""
    last = min(float(p["t_s"].iloc[-1]) for p in poses)
    end = min(end_s, last)
    count = math.floor((end - start_s) * fps + 1e-9) + 1
    return start_s + np.arange(max(count, 0)) / fps


def labelled(image: np.ndarray, label: str, t_s: float) -> np.ndarray:
    """The image with its run's name and the time written in its top-left corner."""
    picture = Image.fromarray(image)
    ImageDraw.Draw(picture).text((8, 6), f"{label}   t = {t_s:5.2f} s", fill=(255, 255, 255))
    return np.asarray(picture)


def video_frames(
    runs: Sequence[Run], fps: float, start_s: float, end_s: float, size: tuple[int, int]
) -> Iterator[np.ndarray]:
    """The frames of the runs side by side (H x (W x runs) x 3), in time order.

    Each frame takes, per run, the recorded pose nearest its time.

    Raises:
        RenderError: A run without poses, or ``fps`` above the rate the poses were kept at.
    """
    poses = [read_poses(r) for r in runs]
    recorded = min(float(r.config["sim"]["pose_fps"]) for r in runs)
    if fps > recorded * (1 + 1e-6):
        raise RenderError(f"--fps {fps:g}: the runs kept poses at {recorded:.3g} per second")
    views = [SceneView(r, size) for r in runs]
    columns = [[c for c in p.columns if c.startswith(("qpos_", "mocap_"))] for p in poses]
    try:
        for t_s in frame_times_s(poses, fps, start_s, end_s):
            images = []
            for run, view, pose, cols in zip(runs, views, poses, columns, strict=True):
                k = int(np.abs(pose["t_s"].to_numpy() - t_s).argmin())
                image = view.render(pose[cols].iloc[k].to_numpy(), Overlay.at(run.timeseries, t_s))
                images.append(labelled(image, run.label, t_s))
            yield np.concatenate(images, axis=1)
    finally:
        for view in views:
            view.close()


def encoder() -> ModuleType:
    """imageio-ffmpeg, the ``video`` extra.

    Raises:
        RenderError: It is not installed; the line names the extra.
    """
    try:
        import imageio_ffmpeg
    except ImportError:
        raise RenderError(
            "camctl render needs imageio-ffmpeg, the video extra: pip install 'camctl[video]'"
        ) from None
    return imageio_ffmpeg


def write_video(frames: Iterator[np.ndarray], path: Path, fps: float) -> int:
    """Encode frames to an H.264 MP4 with imageio-ffmpeg; returns the frames written.

    Raises:
        RenderError: imageio-ffmpeg is not installed, or there is no frame.
    """
    imageio_ffmpeg = encoder()
    first = next(frames, None)
    if first is None:
        raise RenderError("no frame to write: the window holds no recorded pose")
    height, width = first.shape[:2]
    writer = imageio_ffmpeg.write_frames(
        str(path),
        (width, height),
        fps=fps,
        codec="libx264",
        pix_fmt_out="yuv420p",
        macro_block_size=1,
        output_params=["-crf", "28"],
    )
    writer.send(None)
    count = 0
    for frame in itertools.chain([first], frames):
        writer.send(np.ascontiguousarray(frame))
        count += 1
    writer.close()
    return count
