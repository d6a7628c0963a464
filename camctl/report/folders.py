"""Find and read run and sweep folders."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import yaml

from camctl.errors import CamctlError
from camctl.push.params import PushConfig, is_papers_push


class ReportError(CamctlError):
    """A folder given to camctl report is neither a run nor a sweep folder."""


@dataclass(frozen=True, slots=True)
class PushScenario:
    """The push a group of runs shares, as the report titles and names it.

    Attributes:
        title: "350 N push" for the paper's push; otherwise its profile, peak force (N),
            impulse (N s), azimuth (deg) and onset (s).
        slug: The figures' file-name part ("350n" for the paper's push).
        paper_force_n: The force (N) to look the paper's numbers up by; None off its push.
    """

    title: str
    slug: str
    paper_force_n: float | None


@dataclass(frozen=True, slots=True)
class Run:
    """A run folder.

    Attributes:
        path: The folder.
        controller: controller.name of its config.
        force_n: push.force_n of its config.
        config: The resolved config (nested dict).
        timeseries: Its time series.
        metrics: Its metrics row.
    """

    path: Path
    controller: str
    force_n: float
    config: dict
    timeseries: pd.DataFrame
    metrics: pd.Series

    @property
    def weight_ratio(self) -> float:
        """w_cam / w_init of the CAM QP (1 where there is none)."""
        cam = self.config.get("controller", {}).get("cam", {})
        return cam["w_cam"] / cam["w_init"] if cam.get("w_init") else 1.0

    @property
    def label(self) -> str:
        """controller, with the QP weight ratio where it is not 1:1."""
        if self.controller == "qp_cam" and abs(self.weight_ratio - 1.0) > 1e-9:
            return f"qp_cam {self.weight_ratio:g}:1"
        return self.controller

    @property
    def scenario(self) -> PushScenario:
        """The push of the run: the paper's (by force) or another (by its resolved values)."""
        p = self.config["push"]
        azimuth = p.get("azimuth_deg")
        known = {f.name for f in dataclasses.fields(PushConfig)}
        push = PushConfig(**{k: v for k, v in p.items() if k in known})
        if is_papers_push(push, self.push_start_s):
            return PushScenario(f"{self.force_n:.0f} N push", f"{self.force_n:.0f}n", self.force_n)
        peak = float(self.metrics.get("push_peak_n", self.force_n))
        impulse = float(self.metrics.get("push_impulse_ns", peak * p["duration_s"]))
        where = (
            f"azimuth {azimuth:g} deg" if azimuth is not None else f"direction {p.get('direction')}"
        )
        profile = p.get("profile", "rect")
        title = (
            f"{profile} push of {peak:.0f} N peak ({impulse:.1f} N s), {where}, "
            f"from {self.push_start_s:.2f} s"
        )
        slug = f"{profile}_{peak:.0f}n_{self.push_start_s:.2f}s" + (
            f"_az{azimuth:g}" if azimuth is not None else ""
        )
        return PushScenario(title, slug, None)

    @property
    def push_start_s(self) -> float:
        """The push onset (s) as the trial resolved it (older runs: ``push.start_s``)."""
        if "push_start_s" in self.metrics and pd.notna(self.metrics["push_start_s"]):
            return float(self.metrics["push_start_s"])
        return float(self.config["push"]["start_s"])


def find_folders(paths: list[Path]) -> tuple[list[Run], list[Path]]:
    """Every run folder (has timeseries.csv) and sweep folder (has table.csv) under paths.

    Raises:
        ReportError: A path does not exist or holds neither.
    """
    runs: list[Run] = []
    sweeps: list[Path] = []
    for root in paths:
        if not root.exists():
            raise ReportError(f"{root}: no such folder")
        candidates = [root, *sorted(p for p in root.rglob("*") if p.is_dir())]
        found = False
        for folder in candidates:
            if (folder / "timeseries.csv").is_file() and (folder / "config.yaml").is_file():
                runs.append(read_run(folder))
                found = True
            elif (folder / "table.csv").is_file():
                sweeps.append(folder)
                found = True
        if not found:
            raise ReportError(
                f"{root}: holds no run folder (timeseries.csv) and no sweep folder (table.csv)"
            )
    return runs, sweeps


def read_run(folder: Path) -> Run:
    """Read one run folder."""
    config = yaml.safe_load((folder / "config.yaml").read_text())
    return Run(
        path=folder,
        controller=str(config["controller"]["name"]),
        force_n=float(config["push"]["force_n"]),
        config=config,
        timeseries=pd.read_csv(folder / "timeseries.csv"),
        metrics=pd.read_csv(folder / "metrics.csv").iloc[0],
    )
