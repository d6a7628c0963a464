"""table.csv and table.md of a sweep, with the paper's Table I beside it."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from camctl.sweep.runner import CellResult

PAPER_TABLE_I_N: dict[tuple[str, float], float] = {
    ("zmp_only", 1.0): 316,
    ("zmp_only", 0.85): 266,
    ("zmp_only", 0.7): 210,
    ("qp_cam", 1.0): 349,
    ("qp_cam", 0.85): 297,
    ("qp_cam", 0.7): 237,
    ("hqp_cam", 1.0): 373,
    ("hqp_cam", 0.85): 320,
    ("hqp_cam", 0.7): 256,
}
"""Max withstood force (N) of the paper's Table I by (controller, foot scale)."""


def results_frame(results: list[CellResult]) -> pd.DataFrame:
    """One row per cell of the sweep.

    Columns: its axis values, the max survived force, the bracket, monotonicity, the number
    of trials, the CAM metrics at the max survived force and the fall at the min fallen one.
    """
    rows = []
    for r in results:
        row: dict[str, object] = dict(r.cell.values)
        row["max_force_n"] = r.search.max_survived_n
        row["min_fallen_n"] = r.search.min_fallen_n
        row["monotone"] = r.search.monotone
        row["trials"] = len(r.search.trials)
        row.update(r.threshold)
        controller, scale = row.get("controller"), row.get("robot.foot_scale")
        key = (
            (str(controller), float(str(scale)))
            if controller is not None and scale is not None
            else None
        )
        row["paper_n"] = PAPER_TABLE_I_N.get(key, math.nan) if key else math.nan
        rows.append(row)
    df = pd.DataFrame(rows)
    if {"controller", "robot.foot_scale"} <= set(df.columns):
        base = df[df["controller"] == "zmp_only"].set_index("robot.foot_scale")["max_force_n"]
        df["over_zmp_only_pct"] = [
            100.0 * (f / base[s] - 1.0) if s in base.index else math.nan
            for f, s in zip(df["max_force_n"], df["robot.foot_scale"], strict=True)
        ]
    return df


def write_tables(results: list[CellResult], folder: Path) -> pd.DataFrame:
    """Write table.csv and table.md into the sweep folder; return the frame."""
    df = results_frame(results)
    df.to_csv(folder / "table.csv", index=False)
    lines = ["# Max withstood push force", ""]
    if {"controller", "robot.foot_scale"} <= set(df.columns):
        scales = list(dict.fromkeys(df["robot.foot_scale"]))
        lines.append("| controller | " + " | ".join(f"foot x{s}" for s in scales) + " |")
        lines.append("|---|" + "---|" * len(scales))
        for controller in dict.fromkeys(df["controller"]):
            cells = []
            for s in scales:
                r = df[(df["controller"] == controller) & (df["robot.foot_scale"] == s)].iloc[0]
                pct = "" if controller == "zmp_only" else f" ({r['over_zmp_only_pct']:+.1f} %)"
                paper = "" if math.isnan(r["paper_n"]) else f"; paper {r['paper_n']:.0f}"
                flag = "" if r["monotone"] else " **non-monotone**"
                cells.append(f"{r['max_force_n']:.0f} N{pct}{paper}{flag}")
            lines.append(f"| {controller} | " + " | ".join(cells) + " |")
    else:
        columns = [str(c) for c in df.columns]
        lines.append("| " + " | ".join(columns) + " |")
        lines.append("|" + "---|" * len(columns))
        for _, r in df.iterrows():
            lines.append(
                "| " + " | ".join(f"{v:.4g}" if isinstance(v, float) else str(v) for v in r) + " |"
            )
    lines += [
        "",
        "Max force: the largest force survived, to the sweep's resolution; paper: Table I.",
    ]
    (folder / "table.md").write_text("\n".join(lines) + "\n")
    return df
