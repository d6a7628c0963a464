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
from matplotlib.patches import Patch

from camctl.report.folders import Run

COLORS = {
    "hqp_cam": "#d62728",
    "qp_cam": "#1f77b4",
    "zmp_only": "#2ca02c",
    "busy_arms": "#9467bd",
    "zmp_step": "#8c564b",
    "hqp_cam_step": "#ff7f0e",
    "reference": "black",
}
STYLE: dict[Any, Any] = {
    "figure.dpi": 120,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "font.size": 9,
    "legend.fontsize": 8,
}


def _push_span(ax: plt.Axes, run: Run) -> None:
    """Shade the push interval: a pulse's duration, or a pendulum's contact."""
    push, m = run.config["push"], run.metrics
    peak_n = float(m.get("push_peak_n", push["force_n"]))  # as resolved (by impulse)
    start_s, duration_s = run.push_start_s, float(push["duration_s"])
    label = f"push {peak_n:.0f} N"
    if "pendulum_contact_s" in m:
        start_s, duration_s = float(m["pendulum_contact_start_s"]), float(m["pendulum_contact_s"])
        label = f"impact {m['push_impulse_ns']:.1f} N s, {1000 * duration_s:.0f} ms"
    if peak_n > 0 and duration_s > 0:
        ax.axvspan(start_s, start_s + duration_s, color="#87ceeb", alpha=0.5, lw=0, label=label)


def save(fig: Figure, out: Path, name: str) -> list[Path]:
    """Save a figure as PNG and PDF; return the paths."""
    paths = [out / f"{name}.png", out / f"{name}.pdf"]
    for path in paths:
        fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
    return paths


def _in_window(ts: pd.DataFrame, window_s: tuple[float, float]) -> pd.DataFrame:
    """The rows of a time series from ``window_s[0]`` to ``window_s[1]`` (s), both included."""
    return ts[(ts["t_s"] >= window_s[0]) & (ts["t_s"] <= window_s[1])]


def _plot_cam_and_cp(
    ax_cam: plt.Axes, ax_cp: plt.Axes, run: Run, window_s: tuple[float, float]
) -> None:
    """A run's desired and commanded CAM y (N m s), where it has them, and its CP x (cm)."""
    ts = _in_window(run.timeseries, window_s)
    color = COLORS.get(run.controller, None)
    if "cam_cmd_y_nms" in ts:
        for column, style, width, what in (
            ("cam_des_y_nms", "--", 1.0, "desired"),
            ("cam_cmd_y_nms", "-", 1.4, "commanded"),
        ):
            label = f"{run.label} {what}"
            ax_cam.plot(ts["t_s"], ts[column], style, color=color, lw=width, label=label)
    ax_cp.plot(ts["t_s"], 100 * ts["cp_x_m"], "-", color=color, lw=1.2, label=f"{run.label}")


def _plot_reference(
    ax_cam: plt.Axes, ax_cp: plt.Axes, run: Run, window_s: tuple[float, float]
) -> None:
    """A run's reference CP x (cm), and its push shaded on both axes."""
    ref = _in_window(run.timeseries, window_s)
    ax_cp.plot(
        ref["t_s"],
        100 * ref["cp_ref_x_m"],
        ":",
        color=COLORS["reference"],
        lw=1.2,
        label="reference",
    )
    _push_span(ax_cam, run)
    _push_span(ax_cp, run)


def _label_cam_and_cp(ax_cam: plt.Axes, ax_cp: plt.Axes) -> None:
    """Titles, axis labels and legends; the CP axis cut at -40 cm."""
    ax_cam.set_ylabel("CAM about y (N m s)")
    ax_cam.set_title("(a) desired and commanded centroidal angular momentum, y")
    ax_cp.set_ylabel("capture point x (cm)")
    ax_cp.set_xlabel("time (s)")
    ax_cp.set_title("(b) reference and measured capture point, x")
    ax_cp.set_ylim(bottom=max(ax_cp.get_ylim()[0], -40))
    for ax in (ax_cam, ax_cp):  # beside the axes: no curve is hidden
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)


def cam_and_cp_figure(
    runs: Sequence[Run], paper_peak_nms: dict[str, float] | None = None
) -> Figure:
    """(a) desired and commanded CAM y of the CAM controllers, (b) reference and measured CP x.

    From 0.5 s before the push to 3 s after it; ``paper_peak_nms`` (controller -> the paper's
    peak commanded CAM y) is drawn as a dash-dot line per controller.
    """
    start = runs[0].push_start_s if runs else 7.5
    window_s = (start - 0.5, start + 3.0)
    with plt.rc_context(STYLE):
        fig, (ax_cam, ax_cp) = plt.subplots(2, 1, figsize=(6.4, 5.2), sharex=True)
        for run in runs:
            _plot_cam_and_cp(ax_cam, ax_cp, run, window_s)
        if runs:
            _plot_reference(ax_cam, ax_cp, runs[0], window_s)
        for controller, peak in (paper_peak_nms or {}).items():
            if any(r.controller == controller for r in runs):
                ax_cam.axhline(
                    peak,
                    ls="-.",
                    lw=0.9,
                    color=COLORS.get(controller),
                    label=f"paper peak, {controller}",
                )
        _label_cam_and_cp(ax_cam, ax_cp)
        fig.tight_layout()
    return fig


def table_figure(table: pd.DataFrame) -> Figure:
    """Max withstood force per controller and foot size; a non-monotone cell's bar hatched.

    Beside it the paper's Table I, when the sweep is at the paper's push and has a cell the
    paper ran (``paper_n``).
    """
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(6.4, 3.4))
        scales = list(dict.fromkeys(table["robot.foot_scale"]))
        controllers = list(dict.fromkeys(table["controller"]))
        width = 0.8 / len(controllers)
        paper = "paper_n" in table and bool(table["paper_n"].notna().any())
        for i, controller in enumerate(controllers):
            rows = table[table["controller"] == controller].set_index("robot.foot_scale")
            xs = [j + (i - (len(controllers) - 1) / 2) * width for j in range(len(scales))]
            bars = ax.bar(
                xs,
                [rows.loc[s, "max_force_n"] for s in scales],
                width,
                color=COLORS.get(controller),
                label=f"{controller} (camctl)",
            )
            for bar, s in zip(bars, scales, strict=True):
                if "monotone" in rows and not bool(rows.loc[s, "monotone"]):
                    bar.set_hatch("//")
                    bar.set_edgecolor("black")
            if paper:
                ax.scatter(
                    xs,
                    [rows.loc[s, "paper_n"] for s in scales],
                    marker="_",
                    s=250,
                    color="black",
                    zorder=3,
                    label="paper, Table I" if i == 0 else None,
                )
        ax.set_xticks(range(len(scales)), [f"foot x{s}" for s in scales])
        ax.set_ylabel("max withstood push (N)")
        ax.set_title(
            "Max -x push for 0.1 s from 7.5 s (Table I); black: the paper"
            if paper
            else "Max withstood push per controller and foot size"
        )
        handles, labels = ax.get_legend_handles_labels()
        handles = [  # a bar's own colour, not its first bar's hatch
            Patch(facecolor=h.patches[0].get_facecolor()) if hasattr(h, "patches") else h
            for h in handles
        ]
        if "monotone" in table and not table["monotone"].astype(bool).all():
            handles.append(Patch(facecolor="white", edgecolor="black", hatch="//"))
            labels.append("non-monotone")
        ax.legend(
            handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=3, frameon=False
        )
        fig.tight_layout()
    return fig


def ablation_figure(runs: Sequence[Run], paper_nms: dict[str, float] | None = None) -> Figure:
    """Peak commanded CAM y and survival of the QP weight ratios against the HQP.

    ``paper_nms`` (label -> the paper's peak) is drawn as a black marker on each bar.
    """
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
        paper = [(i, (paper_nms or {}).get(label)) for i, label in enumerate(labels)]
        paper = [(i, v) for i, v in paper if v is not None]
        if paper:
            ax.plot(*zip(*paper, strict=True), "_", ms=18, mew=2, color="black", label="paper")
            ax.legend(loc="lower right")
        ax.set_ylabel("peak commanded CAM y (N m s)")
        ax.set_title(
            f"QP weight ratio w_cam:w_init vs HQP, {runs[0].force_n:.0f} N push" if runs else ""
        )
        fig.tight_layout()
    return fig
