"""``camctl run``: one headless 2 kHz trial into a run folder."""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

from camctl.cli.app import (
    OverridesArg,
    QuietOption,
    Terminated,
    command,
    console,
    err_console,
    interrupted,
    out_option,
)

if TYPE_CHECKING:
    from camctl.metrics.base import BaseMetrics
    from camctl.schema import CamctlConfig
    from camctl.trial import TrialResult


@command
def run(
    overrides: OverridesArg = None,
    out: Annotated[
        list[Path] | None,
        out_option("Run folder to create (default: outputs/run-<time>-<controller>)."),
    ] = None,
    quiet: QuietOption = False,
) -> None:
    """Run one headless 2 kHz MuJoCo trial and write its run folder.

    The folder holds config.yaml (resolved), timeseries.csv, metrics.csv (one row) and
    meta.json (versions, git SHA, host, timings). Nothing is left behind on error.

    Example: camctl run push.force_n=600 sim.duration_s=10
    """
    from camctl.config import load_config
    from camctl.overrides import reject_repeats
    from camctl.run_folder import default_run_dir, staged_dir

    started = time.perf_counter()
    reject_repeats(overrides or [])
    cfg = load_config(overrides or [])
    folder = out[0] if out else default_run_dir(cfg.controller.name)
    try:
        with staged_dir(folder) as staging:
            result = _run_into(cfg, staging, quiet, started)
    except (KeyboardInterrupt, Terminated) as exc:
        raise interrupted("run interrupted; nothing was written", exc) from None
    m = result.metrics.base
    console.print(
        f"{cfg.controller.name}: {_outcome_text(m, result.fall_reason)}; "
        f"peak CP error {_fmt(m.peak_cp_error_m, 'm')}; "
        f"{m.simulated_s:.2f} s simulated in {m.wall_time_s:.2f} s "
        f"({m.real_time_factor:.2f}x real time)\n-> {folder}",
        highlight=False,
    )


def _outcome_text(m: BaseMetrics, fall_reason: str) -> str:
    """The outcome in words, with the early verdict when one was reached."""
    if m.outcome == "fell":
        text = f"fell at {m.fall_time_s:.3f} s ({fall_reason})"
    elif m.outcome == "survived":
        text = "survived"
    else:
        text = "undecided (the trial ended before the robot fell or settled)"
    if m.early_outcome:
        text += f"; early verdict: {m.early_outcome} at {m.early_time_s:.3f} s"
    return text


def _run_into(cfg: CamctlConfig, staging: Path, quiet: bool, started: float) -> TrialResult:
    """Run the trial with its progress bar and write its files into the staging folder.

    Args:
        cfg: The validated configuration.
        staging: The hidden folder that becomes the run folder.
        quiet: No progress bar.
        started: ``time.perf_counter()`` when the command started (s).

    Returns:
        The trial's result.
    """
    import pandas as pd

    from camctl.config import to_yaml
    from camctl.progress_display import ProgressDisplay
    from camctl.run_folder import run_meta, write_json
    from camctl.trial import run_trial

    with ProgressDisplay(err_console, "trial", 1.0, "%", quiet) as bar:
        result = run_trial(cfg, progress=lambda f: bar.update(f, cfg.controller.name))
    (staging / "config.yaml").write_text(to_yaml(cfg))
    result.timeseries.to_csv(staging / "timeseries.csv", index=False, float_format="%.6g")
    pd.DataFrame([result.metrics.columns()]).to_csv(staging / "metrics.csv", index=False)
    if len(result.snapshots):
        result.snapshots.to_csv(staging / "snapshots.csv", index=False, float_format="%.9g")
    if len(result.poses):
        result.poses.to_csv(staging / "poses.csv", index=False, float_format="%.9g")
    timings = {
        "total": time.perf_counter() - started,
        "simulation": result.metrics.base.wall_time_s,
    }
    write_json(staging / "meta.json", run_meta(timings))
    return result


def _fmt(value: object, unit: str) -> str:
    return f"{value:.4f} {unit}" if isinstance(value, float) and math.isfinite(value) else "n/a"
