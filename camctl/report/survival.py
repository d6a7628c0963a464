"""A seed sweep's survival curves: each group's fitted P(survive | F) over its seeds' thresholds."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from camctl.report.figures import COLORS, STYLE
from camctl.sweep.survival import SEED_AXIS, SurvivalFit


def _group_cells(table: pd.DataFrame, row: pd.Series, others: list[str]) -> pd.DataFrame:
    """The cells of ``table`` in the survival row's group (its values of the other axes)."""
    mask = np.ones(len(table), dtype=bool)
    for key in others:
        mask &= (table[key] == row[key]).to_numpy()
    return table[mask]


def survival_figure(folder: Path) -> Figure:
    """P(survive | F) per group: the fitted probit, the seeds' empirical curve, F50's interval.

    The empirical curve is the fraction of the group's seeds whose threshold (the middle of
    its bracket) is at or above F, stepping down past each; a mark is each seed's threshold.
    """
    table = pd.read_csv(folder / "table.csv")
    survival = pd.read_csv(folder / "survival.csv")
    leaf = next(c[len("max_") :] for c in table.columns if c.startswith("max_"))  # force_n
    others = [c for c in survival.columns if c in table.columns and c != SEED_AXIS]
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(6.4, 3.4))
        for i, row in survival.iterrows():
            cells = _group_cells(table, row, others)
            thresholds = np.sort(
                ((cells[f"max_{leaf}"] + cells[f"min_fallen_{leaf}"]) / 2.0).dropna().to_numpy()
            )
            fit = SurvivalFit(
                row[f"f50_{leaf}"],
                row[f"f50_lo_{leaf}"],
                row[f"f50_hi_{leaf}"],
                row[f"f10_{leaf}"],
                row[f"sigma_{leaf}"],
                int(row["seeds"]),
            )
            label = ", ".join(f"{row[k]}" for k in others) or "all"
            color = COLORS.get(str(row.get("controller")), f"C{i}")
            span = max(3.0 * fit.sigma, 5.0)
            f = np.linspace(thresholds.min() - span, thresholds.max() + span, 400)
            ax.plot(
                f,
                fit.probability(f),
                color=color,
                label=f"{label}: F50 {fit.f50:.0f}, F10 {fit.f10:.0f}",
            )
            above = 1.0 - np.arange(1, len(thresholds) + 1) / len(thresholds)  # past each one
            ax.step(
                np.r_[thresholds[0] - span, thresholds],
                np.r_[1.0, above],
                where="post",
                color=color,
                alpha=0.5,
                lw=1,
            )
            ax.plot(thresholds, np.full(len(thresholds), -0.04), "|", color=color, ms=8)
            ax.axvspan(fit.f50_lo, fit.f50_hi, color=color, alpha=0.15)
        ax.set_xlabel(f"searched value ({leaf})")
        ax.set_ylabel("P(survive)")
        ax.set_ylim(-0.08, 1.05)
        ax.set_title("Survival over seeds: probit fit, seeds' thresholds, F50's interval")
        ax.legend(loc="lower left", fontsize="small")
        fig.tight_layout()
    return fig
