"""The camctl command line (typer). The only module that imports typer."""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Annotated

import pandas as pd
import typer
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

from camctl.config import load_config, to_yaml
from camctl.errors import CamctlError
from camctl.run_folder import default_run_dir, run_meta, staged_dir, write_json
from camctl.trial import run_trial

app = typer.Typer(
    name="camctl",
    help=(
        "Humanoid push-recovery experiments on TOCABI: CP feedback walking with centroidal "
        "angular momentum control by QP or HQP (Kim et al., IROS 2022).\n\n"
        "Configuration is Hydra overrides, e.g. controller=stand push.force_n=350 "
        "robot.foot_scale=0.85; the groups and their options are in conf/."
    ),
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
err_console = Console(stderr=True)
console = Console()

OverridesArg = Annotated[
    list[str] | None,
    typer.Argument(
        help="Hydra overrides: group=option (push=none) or key=value (push.force_n=350).",
        show_default=False,
    ),
]


@app.callback()
def main() -> None:
    """camctl: humanoid push-recovery experiments (run, bench; sweep and report as they land)."""


def _fail(exc: CamctlError) -> typer.Exit:
    err_console.print(f"camctl: error: {exc}", markup=False, highlight=False, soft_wrap=True)
    return typer.Exit(code=2)


@app.command()
def run(
    overrides: OverridesArg = None,
    out: Annotated[
        Path | None,
        typer.Option(
            "--out", help="Run folder to create (default: outputs/run-<time>-<controller>)."
        ),
    ] = None,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar.")] = False,
) -> None:
    """Run one headless 2 kHz MuJoCo trial and write its run folder.

    The folder holds config.yaml (resolved), timeseries.csv, metrics.csv (one row) and
    meta.json (versions, git SHA, host, timings). Nothing is left behind on error.

    Example: camctl run push.force_n=600 sim.duration_s=10
    """
    started = time.perf_counter()
    try:
        cfg = load_config(overrides or [])
        folder = out if out is not None else default_run_dir(cfg.controller.name)
        with staged_dir(folder) as staging:
            with Progress(
                TextColumn("[bold]trial[/] {task.description}"),
                BarColumn(),
                TextColumn("{task.percentage:>3.0f}%"),
                TimeRemainingColumn(),
                console=err_console,
                disable=quiet,
                transient=True,
            ) as bar:
                task = bar.add_task(cfg.controller.name, total=1.0)
                result = run_trial(cfg, progress=lambda f: bar.update(task, completed=f))
            (staging / "config.yaml").write_text(to_yaml(cfg))
            result.timeseries.to_csv(staging / "timeseries.csv", index=False, float_format="%.6g")
            pd.DataFrame([result.metrics]).to_csv(staging / "metrics.csv", index=False)
            write_json(
                staging / "meta.json",
                run_meta(
                    {
                        "total": time.perf_counter() - started,
                        "simulation": float(result.metrics["wall_time_s"]),
                    }
                ),
            )
    except CamctlError as exc:
        raise _fail(exc) from None
    m = result.metrics
    outcome = (
        "survived" if m["survived"] else f"fell at {m['fall_time_s']:.3f} s ({m['fall_reason']})"
    )
    console.print(
        f"{cfg.controller.name}: {outcome}; peak CP error {_fmt(m['peak_cp_error_m'], 'm')}; "
        f"{m['simulated_s']:.2f} s simulated in {m['wall_time_s']:.2f} s "
        f"({m['real_time_factor']:.2f}x real time)\n-> {folder}",
        highlight=False,
    )


@app.command()
def bench(
    overrides: OverridesArg = None,
    out: Annotated[
        Path | None,
        typer.Option(
            "--out",
            help="CSV to write (default: outputs/bench-<time>.csv); a second "
            "CSV with the backends is written beside it.",
        ),
    ] = None,
    controllers: Annotated[
        str, typer.Option("--controllers", help="Comma-separated controllers to run.")
    ] = "zmp_only,qp_cam,hqp_cam",
) -> None:
    """Speed of each controller against physics alone, per stage, and QP latency per backend.

    Runs each controller on the scenario (default: the paper's Fig. 6), then the same number of
    MuJoCo steps under a PD hold, then replays the QPs recorded from the hqp_cam trial on every
    installed backend. Ratios come from one run on this machine.

    Example: camctl bench sim.duration_s=12 --controllers hqp_cam
    """
    from camctl.bench import bench as run_bench

    names = [c.strip() for c in controllers.split(",") if c.strip()]
    try:
        for name in names:
            load_config([*(overrides or []), f"controller={name}"])
        target = (
            out
            if out is not None
            else Path("outputs") / f"bench-{time.strftime('%Y%m%d-%H%M%S')}.csv"
        )
        with err_console.status("bench") as status:
            table, backends = run_bench(
                overrides or [], names, progress=lambda msg: status.update(f"bench: {msg}")
            )
        target.parent.mkdir(parents=True, exist_ok=True)
        table.to_csv(target, index=False)
        backends.to_csv(target.with_name(target.stem + "-backends.csv"), index=False)
    except CamctlError as exc:
        raise _fail(exc) from None
    console.print(
        _rich_table(
            "Per tick (us) and against physics alone",
            table.set_index("controller").T.reset_index(names=""),
        )
    )
    if len(backends):
        console.print(
            _rich_table("QP latency per tick (us), problems recorded from hqp_cam", backends)
        )
    console.print(f"-> {target}", highlight=False)


def _rich_table(title: str, df: pd.DataFrame) -> Table:
    table = Table(title=title)
    for column in df.columns:
        table.add_column(str(column), justify="right")
    for _, row in df.iterrows():
        table.add_row(*(f"{v:.3g}" if isinstance(v, float) else str(v) for v in row))
    return table


def _fmt(value: object, unit: str) -> str:
    return f"{value:.4f} {unit}" if isinstance(value, float) and math.isfinite(value) else "n/a"


if __name__ == "__main__":
    app()
