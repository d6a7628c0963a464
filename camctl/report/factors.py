"""A factor study: several sweep folders side by side, one factor changed per folder (a row).

Each row is a sweep over controller x ``robot.foot_scale``; its meta.json records the overrides
it was run with (the factor). The CAM gain of a cell is its max force over zmp_only's at the same
foot in the same row or, where the row has no zmp_only, in a row run with no override (the
defaults): the factors such a row changes leave zmp_only's trials unchanged
(tests/test_factors.py).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
import yaml
from matplotlib.figure import Figure

from camctl.report.figures import COLORS, STYLE
from camctl.sweep.table import PAPER_TABLE_I_N

DEFAULTS = "(defaults)"
"""The factor of a row run with no override; its zmp_only serves rows that have none."""
COLUMNS = {
    "max_force_n": "max force (N)",
    "over_zmp_only_pct": "% over zmp_only",
    "peak_cam_cmd_y_nms": "peak cmd CAM y (N m s)",
    "peak_cam_y_nms": "peak CAM y (N m s)",
    "cam_cmd_y_integral_nms2": "integral of h_y (N m s^2)",
    "j_eq_x_ns": "J_eq (N s)",
    "waist_limit_after_push_s": "waist at limit (s after push)",
}
"""The per-cell columns of the factor table, with their headers; CAM metrics are those of the
trial at the max survived force."""


def _factor(folder: Path) -> str:
    """The overrides a row's sweep was run with, less the sweep's own settings."""
    meta_path = folder / "meta.json"
    overrides = (
        json.loads(meta_path.read_text()).get("overrides", []) if meta_path.is_file() else []
    )
    kept = [o for o in overrides if not o.startswith("sweep.")]
    return " ".join(kept) if kept else DEFAULTS


def _push_start_s(folder: Path) -> float:
    """push.start_s of a sweep folder's configuration."""
    text = (folder / "config.yaml").read_text().split("\n# axes\n")[0]
    return float(yaml.safe_load(text)["push"]["start_s"])


def factor_table(sweeps: list[Path]) -> pd.DataFrame:
    """One row per (row, controller, foot): the max force, its gain over zmp_only, CAM metrics."""
    frames = []
    for folder in sweeps:
        table = pd.read_csv(folder / "table.csv")
        table.insert(0, "row", folder.name)
        table.insert(1, "factor", _factor(folder))
        table["waist_limit_after_push_s"] = table.get(
            "soft_limit_time_Waist2_s", pd.Series(math.nan, index=table.index)
        ) - _push_start_s(folder)
        frames.append(table)
    df = pd.concat(frames, ignore_index=True)
    baselines = df[df["controller"] == "zmp_only"]
    default = baselines[baselines["factor"] == DEFAULTS]
    gains, sources = [], []
    for _, r in df.iterrows():
        own = baselines[
            (baselines["row"] == r["row"])
            & (baselines["robot.foot_scale"] == r["robot.foot_scale"])
        ]
        base = own if len(own) else default[default["robot.foot_scale"] == r["robot.foot_scale"]]
        zmp = float(base["max_force_n"].iloc[0]) if len(base) else math.nan
        gains.append(
            100.0 * (r["max_force_n"] / zmp - 1.0) if r["controller"] != "zmp_only" else math.nan
        )
        sources.append("row" if len(own) else "defaults")
    df["over_zmp_only_pct"] = gains
    df["zmp_only_from"] = sources
    return df


def _cell(value: object, digits: int) -> str:
    return f"{value:.{digits}f}" if isinstance(value, float) and math.isfinite(value) else "-"


def factor_markdown(df: pd.DataFrame, title: str) -> str:
    """The factor table as markdown, the paper's gains in the caption."""
    headers = ["row", "factor", "controller", "foot", *COLUMNS.values(), "monotone"]
    lines = [f"# {title}", "", "| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    digits = {"max_force_n": 0, "over_zmp_only_pct": 1, "j_eq_x_ns": 2}
    for _, r in df.iterrows():
        values = [_cell(float(r[k]), digits.get(k, 2)) for k in COLUMNS]
        if r["controller"] != "zmp_only" and r["zmp_only_from"] == "defaults":
            values[1] += " *"
        lines.append(
            f"| {r['row']} | `{r['factor']}` | {r['controller']} | {r['robot.foot_scale']} | "
            + " | ".join(values)
            + f" | {'yes' if r['monotone'] else '**no**'} |"
        )
    paper = ", ".join(
        f"{c} {_paper_gain(c, s):+.1f} %" for c in ("qp_cam", "hqp_cam") for s in (1.0, 0.85, 0.7)
    )
    lines += [
        "",
        "Max force to the sweep's resolution; CAM metrics of the trial at the max force; "
        "% over zmp_only of the same row, or (*) of the defaults row, whose zmp_only the "
        "row's factor leaves unchanged. The waist time is its first time within 0.5 deg of a "
        f"soft limit. The paper's gains (foot 1.0, 0.85, 0.7): {paper}.",
    ]
    return "\n".join(lines) + "\n"


def _paper_gain(controller: str, scale: float) -> float:
    """The paper's Table I gain of a controller over zmp_only at a foot scale (%)."""
    return 100.0 * (
        PAPER_TABLE_I_N[(controller, scale)] / PAPER_TABLE_I_N[("zmp_only", scale)] - 1.0
    )


def factor_figure(df: pd.DataFrame) -> Figure:
    """The CAM gain of every row (hqp_cam bars, qp_cam dots) per foot, the paper's band shaded."""
    cam = df[df["controller"].isin(["hqp_cam", "qp_cam"])]
    scales = sorted(set(cam["robot.foot_scale"]), reverse=True)
    rows = list(dict.fromkeys(df["row"]))
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(
            1, len(scales), figsize=(3.2 * len(scales) + 1.5, 0.3 * len(rows) + 1.6), sharey=True
        )
        axes = [axes] if len(scales) == 1 else list(axes)
        for ax, scale in zip(axes, scales, strict=True):
            for controller in ("hqp_cam", "qp_cam"):
                paper = _paper_gain(controller, float(scale))
                ax.axvline(
                    paper, color=COLORS[controller], ls="--", lw=1, label=f"paper {controller}"
                )
            hqp = cam[(cam["controller"] == "hqp_cam") & (cam["robot.foot_scale"] == scale)]
            ax.barh(
                [rows.index(r) for r in hqp["row"]],
                hqp["over_zmp_only_pct"],
                color=COLORS["hqp_cam"],
                alpha=0.8,
                label="hqp_cam (camctl)",
            )
            qp = cam[(cam["controller"] == "qp_cam") & (cam["robot.foot_scale"] == scale)]
            ax.scatter(
                qp["over_zmp_only_pct"],
                [rows.index(r) for r in qp["row"]],
                color=COLORS["qp_cam"],
                zorder=3,
                label="qp_cam (camctl)",
            )
            ax.set_title(f"foot x{scale}")
            ax.set_xlabel("max force over zmp_only (%)")
            ax.axvline(0.0, color="black", lw=0.8)
        axes[0].set_yticks(range(len(rows)), rows)
        axes[0].invert_yaxis()
        axes[-1].legend(loc="lower right", fontsize=7)
        fig.suptitle("CAM gain per factor (one factor changed per row); dashed: the paper")
        fig.tight_layout()
    return fig
