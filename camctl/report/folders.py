"""Find and read run and sweep folders."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from camctl.errors import CamctlError
from camctl.push.params import PushConfig, is_papers_pendulum, is_papers_push
from camctl.push.pendulum_params import PendulumConfig
from camctl.walking.plan import WalkingParams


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
        pendulum: Whether the push is a pendulum's; ``paper_pendulum``: the paper's (its
            walking experiment, Figs. 8-9).
    """

    title: str
    slug: str
    paper_force_n: float | None
    pendulum: bool = False
    paper_pendulum: bool = False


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
        push = known_config(PushConfig, p)
        if push.is_pendulum:
            return self._pendulum_scenario(push)
        if is_papers_push(push, self.push_start_s):
            return PushScenario(f"{self.force_n:.0f} N push", f"{self.force_n:.0f}n", self.force_n)
        peak = float(self.metrics.get("push_peak_n", self.force_n))
        impulse = float(self.metrics.get("push_impulse_ns", peak * p["duration_s"]))
        where, suffix = _direction_text(push)
        profile = p.get("profile", "rect")
        title = (
            f"{profile} push of {peak:.0f} N peak ({impulse:.1f} N s), {where}, "
            f"from {self.push_start_s:.2f} s"
        )
        slug = f"{profile}_{peak:.0f}n_{self.push_start_s:.2f}s{suffix}"
        return PushScenario(title, slug, None)

    def _pendulum_scenario(self, push: PushConfig) -> PushScenario:
        """The scenario of a pendulum push: its bob, drop, direction and onset."""
        walking = known_config(WalkingParams, self.config.get("walking", {}))
        b = push.pendulum
        where, suffix = _direction_text(push)
        title = (
            f"pendulum of {b.mass_kg:g} kg from {b.drop_height_m:g} m, {where}, "
            f"at {self.push_start_s:.2f} s"
        )
        slug = f"pendulum_{b.mass_kg:g}kg_{b.drop_height_m:g}m_{self.push_start_s:.2f}s{suffix}"
        if is_papers_pendulum(push, walking):
            title += " (the paper's walking experiment, Figs. 8-9)"
        return PushScenario(title, slug, None, True, is_papers_pendulum(push, walking))

    @property
    def push_start_s(self) -> float:
        """The push onset (s) as the trial resolved it (older runs: ``push.start_s``)."""
        if "push_start_s" in self.metrics and pd.notna(self.metrics["push_start_s"]):
            return float(self.metrics["push_start_s"])
        return float(self.config["push"]["start_s"])


def _direction_text(push: PushConfig) -> tuple[str, str]:
    """A push's direction for a title, and for a file name (empty for the vector default)."""
    if push.azimuth_deg is not None:
        return f"azimuth {push.azimuth_deg:g} deg", f"_az{push.azimuth_deg:g}"
    return f"direction {list(push.direction)}", ""


def fmt(value: object, digits: int = 2) -> str:
    """A float of a report's table to ``digits`` decimals; "-" for anything else or NaN."""
    return f"{value:.{digits}f}" if isinstance(value, float) and math.isfinite(value) else "-"


def known_config(cls: type, values: dict) -> Any:
    """A config dataclass from a run's saved values: its known keys (older runs lack some)."""
    known = {f.name for f in dataclasses.fields(cls)}
    given = {k: v for k, v in values.items() if k in known}
    if cls is PushConfig and isinstance(given.get("pendulum"), dict):
        given["pendulum"] = known_config(PendulumConfig, given["pendulum"])
    return cls(**given)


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
    """Read one run folder, refusing one whose files are damaged.

    Raises:
        ReportError: Naming the folder's file that is unreadable, empty, cut short, or lacks
            a key the report needs.
    """
    path = folder / "config.yaml"
    config = _read_config(path)
    metrics = _read_metrics(folder / "metrics.csv")
    sim: dict = config["sim"] if isinstance(config.get("sim"), dict) else {}
    dt_s = _number(path, "sim.dt_s", sim.get("dt_s", 0.0005))
    row_period_s = dt_s * _number(path, "sim.log_every", sim.get("log_every", 10))
    return Run(
        path=folder,
        controller=str(config["controller"]["name"]),
        force_n=_number(path, "push.force_n", config["push"]["force_n"]),
        config=config,
        timeseries=_read_timeseries(folder / "timeseries.csv", metrics, row_period_s),
        metrics=metrics,
    )


def _number(path: Path, key: str, value: object) -> float:
    """A number a report needs from a run's file, or a ReportError naming the file and key."""
    try:
        number = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ReportError(f"{path}: {key} is {value!r}, not a number") from None
    return number


def _read_bytes(path: Path) -> bytes:
    """A run's file, or a ReportError naming it (missing, a folder, unreadable)."""
    try:
        return path.read_bytes()
    except OSError as exc:
        raise ReportError(f"{path}: cannot be read ({exc.strerror})") from None


def _read_config(path: Path) -> dict:
    """A run's config.yaml as a nested dict with ``controller.name`` and ``push.force_n``."""
    try:
        config = yaml.safe_load(_read_bytes(path).decode())
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise ReportError(f"{path}: not YAML ({str(exc).splitlines()[0]})") from None
    for section, key in (("controller", "name"), ("push", "force_n")):
        if not isinstance(config, dict) or not isinstance(config.get(section), dict):
            raise ReportError(f"{path}: has no '{section}' section; not a camctl run's config")
        if key not in config[section]:
            raise ReportError(f"{path}: has no {section}.{key}; not a camctl run's config")
    return config


def _complete_csv(path: Path) -> pd.DataFrame:
    """A CSV file that ends with a whole line, every row as long as the header."""
    text = _read_bytes(path)
    if not text.strip():
        raise ReportError(f"{path}: is empty")
    if not text.endswith(b"\n"):
        raise ReportError(f"{path}: its last line is cut short (a run that was stopped?)")
    try:
        table = pd.read_csv(path, on_bad_lines="error")
    except (pd.errors.ParserError, UnicodeDecodeError) as exc:
        raise ReportError(f"{path}: not a CSV table ({str(exc).splitlines()[0]})") from None
    fields = text.rstrip(b"\n").rsplit(b"\n", 1)[-1].count(b",") + 1
    if fields != len(table.columns):
        raise ReportError(f"{path}: its last row has {fields} of {len(table.columns)} fields")
    return table


def _read_metrics(path: Path) -> pd.Series:
    """A run's metrics.csv: one whole row with ``survived`` and ``simulated_s``."""
    table = _complete_csv(path)
    if len(table) != 1 or not {"survived", "simulated_s"} <= set(table.columns):
        raise ReportError(f"{path}: is not one row of a run's metrics")
    _number(path, "simulated_s", table["simulated_s"].iloc[0])
    return table.iloc[0]


def _read_timeseries(path: Path, metrics: pd.Series, row_period_s: float) -> pd.DataFrame:
    """A run's timeseries.csv, refused if it ends before the trial did.

    Args:
        path: The file.
        metrics: The run's metrics (``simulated_s``: how long the trial ran, s).
        row_period_s: Time between two rows (s).
    """
    table = _complete_csv(path)
    simulated_s = float(metrics["simulated_s"])
    if "t_s" not in table.columns or not len(table):
        raise ReportError(f"{path}: has no rows of a run's time series")
    text = [c for c in table.columns if not pd.api.types.is_numeric_dtype(table[c])]
    if text:
        raise ReportError(f"{path}: column {text[0]} holds text; a time series is numbers")
    if float(table["t_s"].iloc[-1]) < simulated_s - 2.0 * row_period_s:
        raise ReportError(
            f"{path}: ends at {float(table['t_s'].iloc[-1]):.3f} s, the trial at "
            f"{simulated_s:.3f} s (a file cut short)"
        )
    return table
