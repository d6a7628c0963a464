"""The strategies compared over an atlas: the ankle, the CAM, stepping, and the CAM with stepping.

Drawn when an atlas frame (``atlas.atlas_frame``) holds zmp_only, hqp_cam and a stepping
controller: what each strategy adds to another, as the change of the max withstood force (%) at
the same push direction and onset, and what stopped the stepping controllers (the fall reason
and the bounds their last steps were at, in the smallest fallen trial of each cell).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from camctl.report.atlas import AZIMUTH, STEPPING, onset_axis
from camctl.report.figures import STYLE

COMPARISONS = (
    ("stepping alone", "zmp_step", "zmp_only"),
    ("CAM alone", "hqp_cam", "zmp_only"),
    ("CAM with stepping", "hqp_cam_step", "zmp_step"),
    ("stepping over CAM", "zmp_step", "hqp_cam"),
)
"""(what, controller, the controller it is compared with): its max force over the other's."""
LIMITS = (
    ("steps_at_length_bound", "at the length bound"),
    ("steps_at_width_bound", "at a width bound"),
    ("steps_at_shortest", "at the shortest single support"),
)
"""The step metrics of the limits table (table.csv's ``<metric>_at_min_fallen``) and their
columns: how many of the cells had a re-planned step there."""


def has_strategies(df: pd.DataFrame) -> bool:
    """Whether an atlas frame holds a stepping controller and a comparison with it."""
    return bool(set(STEPPING) & set(df["controller"])) and bool(comparison_grids(df))


def comparison_grids(df: pd.DataFrame) -> dict[str, pd.DataFrame]:
    """The onset x azimuth grid of each comparison's gain (%), where its controllers share cells."""
    onset = onset_axis(df)
    forces = df.pivot_table(index=[onset, AZIMUTH], columns="controller", values="max_force_n")
    grids = {}
    for what, a, b in COMPARISONS:
        if a in forces.columns and b in forces.columns:
            gain = 100.0 * (forces[a] / forces[b] - 1.0)
            if gain.notna().any():
                grids[f"{what}: {a} over {b}"] = gain.unstack(AZIMUTH)
    return grids


def strategy_figure(df: pd.DataFrame) -> Figure:
    """One heat map per comparison, each on its own colour scale (stepping's gains are ~10x)."""
    grids = comparison_grids(df)
    with plt.rc_context({**STYLE, "axes.grid": False}):
        fig, axes = plt.subplots(
            1, len(grids), figsize=(4.4 * len(grids), 3.0), squeeze=False, sharey=True
        )
        for ax, (title, g) in zip(axes[0], grids.items(), strict=True):
            values = g.to_numpy(dtype=float)
            limit = float(np.nanmax(np.abs(values))) or 1.0
            image = ax.imshow(values, cmap="RdBu", vmin=-limit, vmax=limit, aspect="auto")
            for (r, c), value in np.ndenumerate(values):
                ax.text(
                    c,
                    r,
                    f"{value:+.0f}" if math.isfinite(value) else "-",
                    ha="center",
                    va="center",
                    fontsize=7,
                    color="white" if abs(value) > 0.6 * limit else "black",
                )
            ax.set_xticks(range(g.shape[1]), [f"{a:g}" for a in g.columns])
            ax.set_yticks(range(g.shape[0]), [f"{o:g}" for o in g.index])
            ax.set_title(title, fontsize=8)
            fig.colorbar(image, ax=ax, shrink=0.8, label="%")
        axes[0][0].set_ylabel(onset_axis(df))
        fig.supxlabel("push azimuth (deg): 0 = +x forward, 90 = +y left, 180 = -x", y=-0.02)
        fig.suptitle("What each strategy adds: max withstood force over the other's (%)", y=1.03)
    return fig


def strategy_markdown(df: pd.DataFrame) -> str:
    """The comparisons' mean (min to max) gain by onset and by direction, and the limits."""
    grids = comparison_grids(df)
    onset = onset_axis(df)
    parts = []
    for by, axis in ((onset, 1), (AZIMUTH, 0)):
        rows = {}
        for title, g in grids.items():
            values = g.to_numpy(dtype=float)
            mean, lo, hi = (f(values, axis=axis) for f in (np.nanmean, np.nanmin, np.nanmax))
            rows[title] = [
                f"{m:+.0f} ({a:+.0f} to {b:+.0f})" for m, a, b in zip(mean, lo, hi, strict=True)
            ]
        first = next(iter(grids.values()))
        index = first.index if axis == 1 else first.columns
        table = pd.DataFrame(rows, index=[f"{v:g}" for v in index]).rename_axis(by)
        parts.append(f"Mean gain (%), min to max, by {by}:\n\n" + table.to_markdown())
    limits = limits_table(df)
    if not limits.empty:
        parts.append(
            "What stopped stepping: at each cell's smallest fallen force, the fall reason, and "
            "the cells with a re-planned step whose last solution was at the reach's length "
            "bound, at a width bound, or at the shortest single support allowed:\n\n"
            + limits.to_markdown(index=False)
        )
    return "\n\n".join(parts)


def limits_table(df: pd.DataFrame) -> pd.DataFrame:
    """Per stepping controller and onset: fall reasons and the cells at each kind of bound."""
    onset = onset_axis(df)
    rows = []
    for (controller, at), cells in df[df["controller"].isin(STEPPING)].groupby(
        ["controller", onset]
    ):
        reasons = cells["fall_reason_at_min_fallen"].fillna("none").value_counts()
        row = {
            "controller": controller,
            onset: f"{at:g}",
            "fall reasons": ", ".join(f"{r} {n}" for r, n in reasons.items()),
        }
        for metric, what in LIMITS:
            column = f"{metric}_at_min_fallen"
            bound = cells[column] if column in cells else pd.Series(math.nan, index=cells.index)
            known = bound.notna().sum()
            row[what] = f"{int((bound > 0).sum())} of {known}" if known else "-"
        rows.append(row)
    return pd.DataFrame(rows)
