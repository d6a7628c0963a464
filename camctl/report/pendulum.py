"""The pendulum runs' section: the Fig. 9 analog, its table beside the paper's, the Fig. 8 strip."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import pandas as pd
import yaml

from camctl.metrics.walking import EXCURSION_WINDOW_S, cp_excursion_x_m
from camctl.push.pendulum_rig import MUJOCO_GRAVITY_MPS2
from camctl.report.figures import cam_and_cp_figure, save
from camctl.report.folders import PushScenario, Run, fmt

PAPER_FIG9 = {
    "hqp_cam": ("-4.5", "0.17", "-10.1"),
    "qp_cam": ("-4.3", "0.5", "-9.7"),
    "zmp_only": ("-", "-", "not stabilised"),
}
"""The paper's walking experiment (Fig. 9): peak commanded CAM y and RMS CAM error over 0.5 s
after the push (N m s), and how far the CP x was pushed (cm), measured on the real robot."""
ORDER = {"hqp_cam": 0, "qp_cam": 1, "zmp_only": 2}


def cp_excursion_cm(run: Run) -> float:
    """The CP x's furthest move back from its value at the onset (cm; ``cp_excursion_x_m``)."""
    return 100.0 * cp_excursion_x_m(run.timeseries, run.push_start_s)


def _row(run: Run, paper: bool) -> str:
    """A run's row: what it received, its CAM and CP, beside the paper's experiment."""
    m = run.metrics
    outcome = "survives" if bool(m["survived"]) else f"falls at {m['fall_time_s']:.2f} s"
    if str(m.get("outcome", "")) == "undecided":
        outcome = "undecided"
    received = f"{fmt(m.get('push_impulse_ns'), 1)} ({fmt(m.get('pendulum_received_ratio'))})"
    theirs = " / ".join(PAPER_FIG9.get(run.controller, ("-",) * 3)) if paper else "-"
    return (
        f"| {run.label} | {outcome} | {received} | {fmt(m.get('peak_cam_cmd_y_nms'))} | "
        f"{fmt(m.get('rms_cam_error_nms'), 3)} | {fmt(cp_excursion_cm(run), 1)} | "
        f"{fmt(m.get('cp_recovery_time_s'))} | {theirs} | `{run.path}` |"
    )


def pendulum_section(
    group: list[Run],
    out: Path,
    scenario: PushScenario,
    written: list[Path],
    snapshots: Callable[[list[Run]], list[str]],
) -> list[str]:
    """The CAM and CP figure, the table and the snapshot strip of a pendulum push's runs.

    Args:
        group: The runs of this push.
        out: The report's folder.
        scenario: Their push.
        written: The files written so far, appended to.
        snapshots: Makes the snapshot strip of some runs; its report.md lines.
    """
    runs = sorted((r for r in group if r.label in ORDER), key=lambda r: ORDER[r.label])
    if not runs:
        return []
    name = f"cam_cp_{scenario.slug}"
    peaks = {"hqp_cam": -4.5, "qp_cam": -4.3} if scenario.paper_pendulum else {}
    written += save(cam_and_cp_figure(runs, peaks), out, name)
    first = runs[0].metrics
    return [
        f"## {scenario.title}",
        "",
        f"![]({name}.png)",
        "",
        f"Nominal impulse m v = {fmt(first.get('pendulum_nominal_ns'), 1)} N s; the bob is "
        f"released at {fmt(first.get('pendulum_release_s'))} s. CP x excursion: its furthest "
        f"move back within {EXCURSION_WINDOW_S:g} s of the onset; CP recovery: from the onset "
        "until the CP error is back under 1 cm.",
        "",
        "| controller | outcome | impulse received, N s (/ m v) | peak commanded CAM y "
        "(N m s) | RMS CAM error, 0.5 s (N m s) | CP x excursion (cm) | CP recovery (s) | "
        "paper (robot): peak / RMS / CP x | run folder |",
        "|---|---|---|---|---|---|---|---|---|",
        *(_row(r, scenario.paper_pendulum) for r in runs),
        "",
        *snapshots(runs),
    ]


def is_pendulum_sweep(table: pd.DataFrame) -> bool:
    """Whether a sweep's table searched a pendulum's drop height."""
    return "max_drop_height_m" in table.columns


def _pulse_impulses_ns(tables: list[pd.DataFrame]) -> dict[str, float]:
    """Per controller, the impulse of its Table I threshold at the nominal foot (N s)."""
    out: dict[str, float] = {}
    for table in tables:
        if {"controller", "robot.foot_scale", "max_force_n", "push_impulse_ns"} <= set(table):
            nominal = table[table["robot.foot_scale"] == 1.0]
            out.update(zip(nominal["controller"], nominal["push_impulse_ns"], strict=True))
    return out


def pendulum_sweep_section(folder: Path, table1: list[pd.DataFrame]) -> list[str]:
    """A drop-height sweep's thresholds as drop, m v and impulse received, beside Table I's.

    Args:
        folder: The sweep folder (table.csv, config.yaml with the bob's mass).
        table1: Other sweeps' tables: a Table I among them gives the force-pulse thresholds.
    """
    table = pd.read_csv(folder / "table.csv")
    config = yaml.safe_load((folder / "config.yaml").read_text())
    mass_kg = float(config["push"]["pendulum"]["mass_kg"])
    pulses = _pulse_impulses_ns(table1)
    md = [
        f"## Pendulum thresholds `{folder}`",
        "",
        f"The highest drop of the {mass_kg:g} kg bob each controller survives, to the sweep's "
        "resolution; m v = m sqrt(2 g h), the paper's nominal impact; the impulse the robot "
        "received in that trial; Table I's threshold (a 0.1 s pulse at 7.5 s, nominal foot) "
        "as an impulse, where a Table I is among the folders.",
        "",
        "| controller | max drop (m) | m v (N s) | received (N s) | received / m v | "
        "Table I pulse (N s) | received / pulse | monotone |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for _, row in table.iterrows():
        drop_m = float(row["max_drop_height_m"])
        nominal = mass_kg * math.sqrt(2.0 * -MUJOCO_GRAVITY_MPS2[2] * drop_m)
        received = float(row["push_impulse_ns"])
        pulse = pulses.get(str(row.get("controller")), math.nan)
        md.append(
            f"| {row.get('controller', '-')} | {drop_m:.2f} | {nominal:.1f} | {received:.1f} | "
            f"{fmt(received / nominal)} | {fmt(pulse, 1)} | {fmt(received / pulse)} | "
            f"{row['monotone']} |"
        )
    return [*md, ""]
