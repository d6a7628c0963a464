"""The camctl command line (typer). The only module that imports typer."""

from __future__ import annotations

import json
import math
import signal
import sys
import time
from pathlib import Path
from typing import Annotated, Any

import pandas as pd
import typer
import yaml
from rich.console import Console
from rich.table import Table

from camctl.config import load_config, parse_overrides, reject_repeats, to_yaml
from camctl.errors import CamctlError, ConfigError
from camctl.progress_display import ProgressDisplay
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
    rich_markup_mode=None,  # plain help: no type metavars, no box wrapped at 80 columns
    context_settings={"max_content_width": 100, "terminal_width": 100},
)
err_console = Console(stderr=True, soft_wrap=True)  # one line per message, also in a log
# Tables at their full width in a log or a pipe (rich would cut them to 80 columns there).
console = Console(soft_wrap=True, width=None if sys.stdout.isatty() else 160)

OverridesArg = Annotated[
    list[str] | None,
    typer.Argument(
        help="Hydra overrides: group=option (push=none) or key=value (push.force_n=350).",
        show_default=False,
    ),
]
JobsOption = Annotated[
    int | None, typer.Option("--jobs", help="Local worker processes (default: cores).")
]
ExecutorOption = Annotated[str | None, typer.Option("--executor", help="local (default) or dask.")]
SchedulerOption = Annotated[
    str | None,
    typer.Option("--scheduler", help="Dask scheduler address; none starts a LocalCluster."),
]
AxisOption = Annotated[
    list[str] | None,
    typer.Option("--axis", help="KEY=V1,V2,... ; repeat for more axes; replaces sweep.axes."),
]


class Terminated(BaseException):
    """SIGTERM, raised where the process is, so that it unwinds like Ctrl-C (and cleans up)."""


def _raise_terminated(signum: int, frame: object) -> None:
    raise Terminated


def _timestamped_output(prefix: str, suffix: str = "") -> Path:
    """outputs/<prefix>-<local time as YYYYmmdd-HHMMSS><suffix>: a command's default output."""
    return Path("outputs") / f"{prefix}-{time.strftime('%Y%m%d-%H%M%S')}{suffix}"


def _one_out(values: list[Path] | None) -> list[Path] | None:
    """Refuse ``--out`` given twice (the last would silently win), or as '' or '.'.

    Typer would read '' as the current folder.
    """
    if values and len(values) > 1:
        raise _fail(ConfigError("--out", f"given {len(values)} times; give it once"))
    if values and str(values[0]) in ("", "."):
        raise _fail(ConfigError("--out", "is empty or '.'; give the folder to write"))
    return values


def _out_option(help_text: str) -> Any:
    """A command's ``--out``: one path, refused if given twice, '' or '.' (``_one_out``)."""
    return typer.Option("--out", metavar="PATH", callback=_one_out, help=help_text)


@app.callback()
def main() -> None:
    """camctl: humanoid push-recovery experiments: run, sweep, report, bench."""
    signal.signal(signal.SIGTERM, _raise_terminated)


def _interrupted(what: str, exc: BaseException) -> typer.Exit:
    """The exit of a command stopped by Ctrl-C (130) or SIGTERM (143), with one line."""
    err_console.print(f"camctl: {what}", highlight=False)
    return typer.Exit(code=143 if isinstance(exc, Terminated) else 130)


def _fail(exc: CamctlError) -> typer.Exit:
    err_console.print(f"camctl: error: {exc}", markup=False, highlight=False, soft_wrap=True)
    return typer.Exit(code=2)


@app.command()
def run(
    overrides: OverridesArg = None,
    out: Annotated[
        list[Path] | None,
        _out_option("Run folder to create (default: outputs/run-<time>-<controller>)."),
    ] = None,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress.")] = False,
) -> None:
    """Run one headless 2 kHz MuJoCo trial and write its run folder.

    The folder holds config.yaml (resolved), timeseries.csv, metrics.csv (one row) and
    meta.json (versions, git SHA, host, timings). Nothing is left behind on error.

    Example: camctl run push.force_n=600 sim.duration_s=10
    """
    started = time.perf_counter()
    try:
        reject_repeats(overrides or [])
        cfg = load_config(overrides or [])
        folder = out[0] if out else default_run_dir(cfg.controller.name)
        with staged_dir(folder) as staging:
            with ProgressDisplay(err_console, "trial", 1.0, "%", quiet) as bar:
                result = run_trial(cfg, progress=lambda f: bar.update(f, cfg.controller.name))
            (staging / "config.yaml").write_text(to_yaml(cfg))
            result.timeseries.to_csv(staging / "timeseries.csv", index=False, float_format="%.6g")
            pd.DataFrame([result.metrics.columns()]).to_csv(staging / "metrics.csv", index=False)
            if len(result.snapshots):
                result.snapshots.to_csv(staging / "snapshots.csv", index=False, float_format="%.9g")
            write_json(
                staging / "meta.json",
                run_meta(
                    {
                        "total": time.perf_counter() - started,
                        "simulation": result.metrics.base.wall_time_s,
                    }
                ),
            )
    except (KeyboardInterrupt, Terminated) as exc:
        raise _interrupted("run interrupted; nothing was written", exc) from None
    except CamctlError as exc:
        raise _fail(exc) from None
    m = result.metrics.base
    outcome = "survived" if m.survived else f"fell at {m.fall_time_s:.3f} s ({result.fall_reason})"
    console.print(
        f"{cfg.controller.name}: {outcome}; peak CP error {_fmt(m.peak_cp_error_m, 'm')}; "
        f"{m.simulated_s:.2f} s simulated in {m.wall_time_s:.2f} s "
        f"({m.real_time_factor:.2f}x real time)\n-> {folder}",
        highlight=False,
    )


@app.command()
def sweep(
    overrides: OverridesArg = None,
    out: Annotated[
        list[Path] | None,
        _out_option("Sweep folder; an existing one is resumed (default: outputs/sweep-<time>)."),
    ] = None,
    jobs: JobsOption = None,
    executor: ExecutorOption = None,
    scheduler: SchedulerOption = None,
    axis: AxisOption = None,
    quiet: Annotated[
        bool, typer.Option("--quiet", "-q", help="No progress (the table is still printed).")
    ] = False,
) -> None:
    """The largest survived push (sweep.key, the force by default) in every cell of a grid.

    The default grid is the paper's Table I; conf/sweep/atlas.yaml is the push atlas.

    Writes trials.csv (every trial, appended as it finishes), table.csv and table.md; a killed
    sweep resumes when rerun into the same folder. Axes: sweep.axes in conf/sweep/.

    Example: camctl sweep --out outputs/table1 --jobs 2

    Example: camctl sweep controller=hqp_cam --axis push.duration_s=0.05,0.1,0.2
    """
    from camctl.sweep.table import is_papers_push, write_tables

    args = _sweep_args(overrides or [], jobs, executor, scheduler)
    folder = out[0] if out else _timestamped_output("sweep")
    try:
        reject_repeats(args)
        axes = _parse_axes(axis, args) if axis else None
        cfg = load_config(args)
        resumed = (folder / "trials.csv").is_file()
        grid_axes = axes if axes is not None else cfg.sweep.axes
        started = time.perf_counter()
        study: dict[str, object] = {"overrides": args, "axes": grid_axes}
        results = _sweep_with_bar(args, folder, grid_axes, study, quiet)
        _write_sweep_meta(folder / "meta.json", time.perf_counter() - started, resumed, study)
        table = write_tables(results, folder, cfg.sweep.key, is_papers_push(cfg))
    except (KeyboardInterrupt, Terminated) as exc:
        _sweep_meta_interrupted(folder / "meta.json")
        raise _interrupted("sweep interrupted; rerun the same command to resume", exc) from None
    except CamctlError as exc:
        raise _fail(exc) from None
    _print_sweep_summary(folder, len(table), resumed, started)


def _print_sweep_summary(folder: Path, cells: int, resumed: bool, started: float) -> None:
    """Print a finished sweep's table.md and one line: its cells, time taken and folder.

    Args:
        folder: The sweep folder.
        cells: Cells in its table.
        resumed: Whether the sweep resumed an earlier attempt.
        started: ``time.perf_counter()`` when this attempt started (s).
    """
    note = " (resumed)" if resumed else ""
    console.print((folder / "table.md").read_text(), highlight=False, markup=False)
    console.print(
        f"{cells} cells{note} in {time.perf_counter() - started:.0f} s -> {folder}",
        highlight=False,
    )


def _sweep_args(
    overrides: list[str], jobs: int | None, executor: str | None, scheduler: str | None
) -> list[str]:
    """The overrides, then the --jobs, --executor and --scheduler given as sweep.* overrides."""
    extra = [
        f"sweep.{key}={value}"
        for key, value in (("jobs", jobs), ("executor", executor), ("scheduler", scheduler))
        if value is not None
    ]
    return [*overrides, *extra]


def _sweep_with_bar(
    args: list[str],
    folder: Path,
    axes: dict[str, list[object]],
    study: dict[str, object],
    quiet: bool,
) -> list[Any]:
    """run_sweep with its progress on stderr, redrawn only when a trial or cell finishes.

    meta.json records the attempt as running as soon as the folder is claimed.
    """
    from camctl.sweep.runner import grid, run_sweep

    with ProgressDisplay(err_console, "sweep", len(grid(axes)), "cells", quiet) as bar:

        def progress(event: str, cells: int, trials: int) -> None:
            if event == "start":
                _sweep_meta_started(folder / "meta.json", study)
            bar.update(cells, f"{trials} trials")

        return run_sweep(args, folder, progress=progress, axes=axes)


def _sweep_meta_started(path: Path, study: dict[str, object]) -> None:
    """meta.json of a sweep attempt that starts: ``status: running``, the earlier attempts kept.

    An earlier attempt still marked running was killed; it is kept as ``interrupted``.
    ``study`` (the overrides and axes the sweep was run with) is written at the top level.
    """
    earlier: list[object] = []
    if path.is_file():
        previous = json.loads(path.read_text())
        earlier = previous.pop("earlier_runs", [])
        if previous.get("status") == "running":
            previous["status"] = "interrupted"
        earlier.append(previous)
    write_json(path, {**run_meta({}), **study, "status": "running", "earlier_runs": earlier})


def _sweep_meta_interrupted(path: Path) -> None:
    """Mark a sweep attempt stopped by Ctrl-C or SIGTERM as ``interrupted`` in meta.json."""
    if path.is_file():
        meta = json.loads(path.read_text())
        if meta.get("status") == "running":
            write_json(path, {**meta, "status": "interrupted"})


def _write_sweep_meta(path: Path, total_s: float, resumed: bool, study: dict[str, object]) -> None:
    """meta.json of a sweep attempt that finished, after its earlier attempts."""
    current = json.loads(path.read_text()) if path.is_file() else {}
    meta = run_meta({"total": total_s})
    meta.update(study)
    meta["resumed"] = resumed
    meta["status"] = "finished"
    meta["earlier_runs"] = current.get("earlier_runs", [])
    write_json(path, meta)


def _parse_axes(axes: list[str], overrides: list[str]) -> dict[str, list[object]]:
    """The --axis options as sweep axes.

    Raises:
        ConfigError: A malformed axis, a key given twice (as two axes, or as an axis and an
            override), or a value listed twice.
    """
    parsed: dict[str, list[object]] = {}
    given = {o.key_or_group for o in parse_overrides(overrides)}
    for text in axes:
        key, values = _parse_axis(text)
        if key in parsed or key in given:
            raise ConfigError(
                f"--axis {key}", "given twice; give each key once, as an axis or an override"
            )
        if len(set(map(str, values))) != len(values):
            raise ConfigError(f"--axis {key}", f"lists a value twice: {values}")
        parsed[key] = values
    return parsed


def _parse_axis(axis: str) -> tuple[str, list[object]]:
    """KEY=V1,V2,... -> (KEY, [V1, V2, ...]) with YAML-typed values.

    Raises:
        ConfigError: The axis is not KEY=V1,V2,...
    """
    key, sep, values = axis.partition("=")
    if not sep or not key or not values:
        raise ConfigError(
            "--axis", f"'{axis}' is not KEY=V1,V2,...; e.g. robot.foot_scale=1.0,0.85,0.7"
        )
    return key, [yaml.safe_load(v) for v in values.split(",")]


@app.command()
def report(
    folders: Annotated[
        list[Path],
        typer.Argument(help="Run and sweep folders (searched recursively).", show_default=False),
    ],
    out: Annotated[list[Path], _out_option("Report folder.")] = [Path("outputs/report")],  # noqa: B006 (typer reads the default, nothing mutates it)
    quiet: Annotated[
        bool, typer.Option("--quiet", "-q", help="Do not list the files written.")
    ] = False,
) -> None:
    """Figures (PNG and PDF) and report.md from run and sweep folders, beside the paper's numbers.

    From run folders: desired vs commanded CAM and reference vs measured CP for every push (the
    paper's push by force beside its Figs. 6-7; any other push titled by its own values), and
    the QP weight-ratio ablation; from sweep folders: Table I, the atlas, factor studies.

    Example: camctl report reports/paper/fig6 reports/paper/table1 --out reports/paper
    """
    from camctl.report.build import build_report

    try:
        written = build_report(folders, out[0])
    except CamctlError as exc:
        raise _fail(exc) from None
    for path in [] if quiet else written:
        console.print(f"-> {path}", highlight=False)


@app.command()
def bench(
    overrides: OverridesArg = None,
    out: Annotated[
        list[Path] | None,
        _out_option(
            "CSV to write (default: outputs/bench-<time>.csv); a second "
            "CSV with the backends is written beside it."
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
        reject_repeats([*(overrides or []), "controller=--controllers"])
        for name in names:
            load_config([*(overrides or []), f"controller={name}"])
        target = out[0] if out else _timestamped_output("bench", ".csv")
        # Plain lines, not a live spinner: a spinner redraws from a thread that takes the GIL
        # every 80 ms, which lands inside about 1 % of the timed QP solves (their p99).
        table, backends = run_bench(
            overrides or [],
            names,
            progress=lambda msg: err_console.print(f"bench: {msg}", highlight=False),
        )
        target.parent.mkdir(parents=True, exist_ok=True)
        table.to_csv(target, index=False)
        backends.to_csv(target.with_name(target.stem + "-backends.csv"), index=False)
    except CamctlError as exc:
        raise _fail(exc) from None
    _print_bench_tables(table, backends)
    console.print(f"-> {target}", highlight=False)


def _print_bench_tables(table: pd.DataFrame, backends: pd.DataFrame) -> None:
    """Print the per-controller table (a column per controller) and the backends' (times: us)."""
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


@app.command()
def config(
    overrides: OverridesArg = None,
    keys: Annotated[
        bool,
        typer.Option(
            "--keys", help="Every key with its type, value and what it allows, not the YAML."
        ),
    ] = False,
) -> None:
    """The configuration groups with their options, then the resolved configuration as YAML.

    What every key is set to for these overrides (the defaults without any), so that nobody
    needs to read conf/ to know what can be set; --keys lists each key's type and rule too.

    Example: camctl config controller=qp_cam robot.foot_scale=0.7 --keys
    """
    from camctl.config import CONF_DIR, GROUPS, group_options

    try:
        reject_repeats(overrides or [])
        cfg = load_config(overrides or [])
    except CamctlError as exc:
        raise _fail(exc) from None
    if keys:
        _print_keys(cfg)
        return
    defaults = yaml.safe_load((CONF_DIR / "config.yaml").read_text())["defaults"]
    chosen = {k: v for entry in defaults if isinstance(entry, dict) for k, v in entry.items()}
    chosen.update(
        (o.key_or_group, o.value())
        for o in parse_overrides(overrides or [])
        if "." not in o.key_or_group
    )
    table = Table(title="Config groups (group=option)")
    for column in ("group", "options", "chosen"):
        table.add_column(column)
    for group in GROUPS:
        table.add_row(group, ", ".join(group_options(group)), chosen.get(group, ""))
    console.print(table)
    console.print(to_yaml(cfg), highlight=False, markup=False)


BUDGET_HEADERS = {
    "joint": "joint",
    "a_x_nms_per_rad_s": "A_x",
    "a_y_nms_per_rad_s": "A_y",
    "q_init_deg": "q_init",
    "soft_min_deg": "q_min",
    "soft_max_deg": "q_max",
    "hx_to_min_nms2": "H_x to min",
    "hx_to_max_nms2": "H_x to max",
    "hy_to_min_nms2": "H_y to min",
    "hy_to_max_nms2": "H_y to max",
}
"""The per-joint columns ``camctl budget`` prints, with their short headers."""
BUDGET_TOTAL_HEADERS = {
    "h_integral_nms2": "H",
    "j_eq_instant_ns": "J_eq instant",
    "j_eq_velocity_ns": "J_eq velocity",
    "j_eq_torque_cap_ns": "J_eq torque cap",
    "force_equivalent_n": "force",
}
"""Short headers of the totals ``camctl budget`` prints."""


@app.command()
def budget(
    overrides: OverridesArg = None,
    out: Annotated[
        list[Path] | None,
        _out_option(
            "CSV of the per-joint table to write; the totals go beside it "
            "(NAME-totals.csv). Default: print only."
        ),
    ] = None,
) -> None:
    """The upper body's CAM budget: what the CAM joints can deliver before a soft range binds.

    Per CAM joint at the initial pose: its A_cam column, soft range and the integral of h it
    makes driven alone to either end of its range; per push direction: the upper body's
    largest countering integral and its LIPM-equivalent impulse J_eq and force over the push.

    Example: camctl budget controller.cam.soft_ranges_deg.Waist2_Joint=[-40,40]
    """
    from camctl.budget import cam_budget

    try:
        reject_repeats(overrides or [])
        result = cam_budget(load_config(overrides or []))
    except CamctlError as exc:
        raise _fail(exc) from None
    joints = result.joints.rename(columns=BUDGET_HEADERS)[list(BUDGET_HEADERS.values())]
    joints["joint"] = joints["joint"].str.removesuffix("_Joint")
    title = "CAM joints at the initial pose (A: N m s per rad/s, q: deg, H: N m s^2)"
    console.print(_rich_table(title, joints, "{:.3f}"))
    totals = result.totals.rename(columns=BUDGET_TOTAL_HEADERS)
    title = (
        f"Upper body against a {result.push_duration_s:g} s push (H: N m s^2, J_eq: N s, "
        f"force: N; omega {result.omega_rad_s:.3f} rad/s, c_z {result.com_height_m:.3f} m)"
    )
    console.print(_rich_table(title, totals, "{:.2f}"))
    if out:
        target = out[0]
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            result.joints.to_csv(target, index=False)
            result.totals.to_csv(target.with_name(target.stem + "-totals.csv"), index=False)
        except OSError as exc:
            raise _fail(ConfigError("--out", f"cannot write {target}: {exc.strerror}")) from None
        console.print(f"-> {target}", highlight=False)


def _print_keys(cfg: object) -> None:
    """One row per key: type, value for these overrides, and what its field allows."""
    from rich.markup import escape

    from camctl.validation import field_rules

    table = Table(title="Configuration keys (key=value)")
    for column in ("key", "type", "value", "allowed"):
        table.add_column(column)
    for key, kind, value, rule in field_rules(cfg):
        shown = f"{{{len(value)} keys}}" if isinstance(value, dict) else str(value)
        table.add_row(
            *(escape(text) for text in (key, kind, shown, rule))
        )  # "[float]" is not markup
    console.print(table)


def _rich_table(title: str, df: pd.DataFrame, float_format: str = "{:.3g}") -> Table:
    table = Table(title=title)
    for column in df.columns:
        table.add_column(
            str(column), justify="right", no_wrap=not pd.api.types.is_numeric_dtype(df[column])
        )
    for _, row in df.iterrows():
        table.add_row(*(float_format.format(v) if isinstance(v, float) else str(v) for v in row))
    return table


def _fmt(value: object, unit: str) -> str:
    return f"{value:.4f} {unit}" if isinstance(value, float) and math.isfinite(value) else "n/a"


if __name__ == "__main__":
    app()
