"""The robustness study (``experiments/robustness.sh``): F50 against each imperfection.

A study folder holds one folder per push, and in each one sweep per axis level set, named as
the script names them: ``baseline`` (no imperfection: level 0 of every axis), ``noise_1x`` and
``noise_2x`` (a ``sim.seed`` axis: F50 from ``survival.csv``), ``delay`` (a
``sensing.delay_ticks`` axis), ``payload``, ``mass_0.9`` and ``mass_1.1``, ``friction``. A
deterministic cell's F50 is the middle of its bracket, its interval the bracket itself.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
from matplotlib.figure import Figure

from camctl.report.figures import COLORS, STYLE

FAMILIES: dict[str, tuple[str, list[tuple[str, str | None, float]]]] = {
    "noise": (
        "sensing noise (x typical)",
        [("baseline", None, 0.0), ("noise_1x", None, 1.0), ("noise_2x", None, 2.0)],
    ),
    "delay": ("latency (ms)", [("baseline", None, 0.0), ("delay", "sensing.delay_ticks", 0.5)]),
    "payload": (
        "payload (kg)",
        [("baseline", None, 0.0), ("payload", "robot.mismatch.payload_kg", 1.0)],
    ),
    "mass": (
        "mass scale",
        [("mass_0.9", None, 0.9), ("baseline", None, 1.0), ("mass_1.1", None, 1.1)],
    ),
    "friction": (
        "floor friction scale",
        [("baseline", None, 1.0), ("friction", "robot.mismatch.friction_scale", 1.0)],
    ),
}
"""Axis -> its label and its sweeps: (folder, the level's axis key or None, the level: with a
key, the factor from the key's value to the level (0.5 ms a tick at the paper's 2 kHz), else
the level itself)."""


def is_robustness(folder: Path) -> bool:
    """Whether a folder is one push of the robustness study: a ``baseline`` sweep and more."""
    names = (
        {p.name for p in folder.iterdir() if (p / "table.csv").is_file()}
        if folder.is_dir()
        else set()
    )
    known = {name for _, sweeps in FAMILIES.values() for name, _, _ in sweeps}
    return "baseline" in names and len(names & known) >= 2


def _cells(sweep: Path) -> pd.DataFrame:
    """A sweep's cells as controller, level value (if an axis), F50 and its interval."""
    table = pd.read_csv(sweep / "table.csv")
    survival = sweep / "survival.csv"
    if survival.is_file():
        s = pd.read_csv(survival)
        return s.rename(
            columns={"f50_force_n": "f50", "f50_lo_force_n": "lo", "f50_hi_force_n": "hi"}
        )
    table["f50"] = (table["max_force_n"] + table["min_fallen_force_n"]) / 2.0
    table["lo"], table["hi"] = table["max_force_n"], table["min_fallen_force_n"]
    return table


def robustness_frame(push_folder: Path) -> pd.DataFrame:
    """One row per (axis, level, controller): F50, its interval and the gain over zmp_only."""
    rows = []
    for axis, (_, sweeps) in FAMILIES.items():
        for name, key, level in sweeps:
            if not (push_folder / name / "table.csv").is_file():
                continue
            for _, r in _cells(push_folder / name).iterrows():
                value = level * float(r[key]) if key else level
                rows.append(
                    {
                        "axis": axis,
                        "level": value,
                        "controller": r["controller"],
                        "f50_n": r["f50"],
                        "f50_lo_n": r["lo"],
                        "f50_hi_n": r["hi"],
                    }
                )
    df = pd.DataFrame(rows)
    base = df[df["controller"] == "zmp_only"].set_index(["axis", "level"])["f50_n"]
    df["gain_pct"] = [
        100.0 * (f / base[(a, v)] - 1.0) if c != "zmp_only" and (a, v) in base.index else math.nan
        for a, v, c, f in zip(df["axis"], df["level"], df["controller"], df["f50_n"], strict=True)
    ]
    return df.sort_values(["axis", "level"], kind="stable").reset_index(drop=True)


def robustness_figure(df: pd.DataFrame, title: str) -> Figure:
    """F50 with its interval against each axis's level: a panel per axis, a line per controller."""
    axes_present = [a for a in FAMILIES if a in set(df["axis"])]
    with plt.rc_context(STYLE):
        fig, panels = plt.subplots(
            1, len(axes_present), figsize=(3.0 * len(axes_present), 3.2), sharey=True, squeeze=False
        )
        for ax, axis in zip(panels[0], axes_present, strict=True):
            rows = df[df["axis"] == axis]
            for controller, cells in rows.groupby("controller", sort=False):
                ax.errorbar(
                    cells["level"],
                    cells["f50_n"],
                    yerr=[cells["f50_n"] - cells["f50_lo_n"], cells["f50_hi_n"] - cells["f50_n"]],
                    marker="o",
                    capsize=3,
                    color=COLORS.get(str(controller)),
                    label=str(controller),
                )
            ax.set_xlabel(FAMILIES[axis][0])
        panels[0][0].set_ylabel("F50 (N), 90 % interval")
        panels[0][0].legend(loc="lower left", fontsize="small")
        fig.suptitle(title)
        fig.tight_layout()
    return fig


def robustness_markdown(df: pd.DataFrame, title: str) -> str:
    """The study's table: per axis and level, each controller's F50 [interval] and gain."""
    lines = [
        f"## {title}",
        "",
        "| axis | level | controller | F50 (N) | 90 % interval (N) | gain over zmp_only |",
        "|---|---|---|---|---|---|",
    ]
    for _, r in df.iterrows():
        gain = f"{r['gain_pct']:+.1f} %" if math.isfinite(r["gain_pct"]) else "-"
        lines.append(
            f"| {r['axis']} | {r['level']:g} | {r['controller']} | {r['f50_n']:.1f} | "
            f"{r['f50_lo_n']:.1f}-{r['f50_hi_n']:.1f} | {gain} |"
        )
    return "\n".join(lines)
