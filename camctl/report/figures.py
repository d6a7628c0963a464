"""The paper's figures as matplotlib figures, one consistent style, saved as PNG and PDF."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd
from matplotlib.figure import Figure

from camctl.report.folders import Run
from camctl.sweep.table import PAPER_TABLE_I_N

COLORS = {"hqp_cam": "#d62728", "qp_cam": "#1f77b4", "zmp_only": "#2ca02c", "reference": "black"}
STYLE: dict[Any, Any] = {
    "figure.dpi": 120,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "font.size": 9,
    "legend.fontsize": 8,
}


def _push_span(ax: plt.Axes, run: Run) -> None:
    """Shade the push interval."""
    push = run.config["push"]
    if push["force_n"] > 0 and push["duration_s"] > 0:
        ax.axvspan(
            push["start_s"],
            push["start_s"] + push["duration_s"],
            color="#87ceeb",
            alpha=0.5,
            lw=0,
            label=f"push {push['force_n']:.0f} N",
        )


def save(fig: Figure, out: Path, name: str) -> list[Path]:
    """Save a figure as PNG and PDF; return the paths."""
    paths = [out / f"{name}.png", out / f"{name}.pdf"]
    for path in paths:
        fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
    return paths


def cam_and_cp_figure(runs: Sequence[Run], window_s: tuple[float, float] = (7.0, 10.5)) -> Figure:
    """(a) desired and commanded CAM y of the CAM controllers, (b) reference and measured CP x."""
    with plt.rc_context(STYLE):
        fig, (ax_cam, ax_cp) = plt.subplots(2, 1, figsize=(6.4, 5.2), sharex=True)
        for run in runs:
            ts = run.timeseries
            ts = ts[(ts["t_s"] >= window_s[0]) & (ts["t_s"] <= window_s[1])]
            color = COLORS.get(run.controller, None)
            if "cam_cmd_y_nms" in ts:
                ax_cam.plot(
                    ts["t_s"],
                    ts["cam_des_y_nms"],
                    "--",
                    color=color,
                    lw=1.0,
                    label=f"{run.label} desired",
                )
                ax_cam.plot(
                    ts["t_s"],
                    ts["cam_cmd_y_nms"],
                    "-",
                    color=color,
                    lw=1.4,
                    label=f"{run.label} commanded",
                )
            ax_cp.plot(
                ts["t_s"], 100 * ts["cp_x_m"], "-", color=color, lw=1.2, label=f"{run.label}"
            )
        if runs:
            ref = runs[0].timeseries
            ref = ref[(ref["t_s"] >= window_s[0]) & (ref["t_s"] <= window_s[1])]
            ax_cp.plot(
                ref["t_s"],
                100 * ref["cp_ref_x_m"],
                ":",
                color=COLORS["reference"],
                lw=1.2,
                label="reference",
            )
            _push_span(ax_cam, runs[0])
            _push_span(ax_cp, runs[0])
        ax_cam.set_ylabel("CAM about y (N m s)")
        ax_cam.set_title("(a) desired and commanded centroidal angular momentum, y")
        ax_cp.set_ylabel("capture point x (cm)")
        ax_cp.set_xlabel("time (s)")
        ax_cp.set_title("(b) reference and measured capture point, x")
        ax_cp.set_ylim(bottom=max(ax_cp.get_ylim()[0], -40))
        for ax in (ax_cam, ax_cp):
            ax.legend(loc="best", ncol=2)
        fig.tight_layout()
    return fig


def table_figure(table: pd.DataFrame) -> Figure:
    """Max withstood force per controller and foot size, beside the paper's Table I."""
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(6.4, 3.4))
        scales = list(dict.fromkeys(table["robot.foot_scale"]))
        controllers = list(dict.fromkeys(table["controller"]))
        width = 0.8 / len(controllers)
        for i, controller in enumerate(controllers):
            rows = table[table["controller"] == controller].set_index("robot.foot_scale")
            xs = [j + (i - (len(controllers) - 1) / 2) * width for j in range(len(scales))]
            ax.bar(
                xs,
                [rows.loc[s, "max_force_n"] for s in scales],
                width,
                color=COLORS.get(controller),
                label=f"{controller} (camctl)",
            )
            ax.scatter(
                xs,
                [PAPER_TABLE_I_N.get((controller, float(s)), float("nan")) for s in scales],
                marker="_",
                s=250,
                color="black",
                zorder=3,
                label="paper" if i == 0 else None,
            )
        ax.set_xticks(range(len(scales)), [f"foot x{s}" for s in scales])
        ax.set_ylabel("max withstood push (N)")
        ax.set_title("Max -x push for 0.1 s from 7.5 s (Table I); black: the paper")
        ax.legend(loc="upper right", ncol=2)
        fig.tight_layout()
    return fig


def ablation_figure(runs: Sequence[Run]) -> Figure:
    """Peak commanded CAM y and survival of the QP weight ratios against the HQP."""
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(5.2, 3.2))
        labels = [r.label for r in runs]
        peaks = [float(r.metrics["peak_cam_cmd_y_nms"]) for r in runs]
        colors = [COLORS.get(r.controller) for r in runs]
        bars = ax.bar(labels, peaks, color=colors)
        for bar, run in zip(bars, runs, strict=True):
            ax.annotate(
                "survived" if bool(run.metrics["survived"]) else "fell",
                (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                ha="center",
                va="top",
                xytext=(0, -4),
                textcoords="offset points",
                fontsize=8,
            )
        ax.set_ylabel("peak commanded CAM y (N m s)")
        ax.set_title(
            f"QP weight ratio w_cam:w_init vs HQP, {runs[0].force_n:.0f} N push" if runs else ""
        )
        fig.tight_layout()
    return fig
