"""The survival probability of a push, from the exact thresholds of several seeds.

With sensing noise a trial's outcome depends on its seed (``sim.seed``), and "the max force"
becomes P(survive | F). A sweep with a ``sim.seed`` axis searches each seed's threshold T_s
exactly (to the resolution, between its largest survived and smallest fallen value); the cells
that differ only in their seed form one group. Over the group's seeds the thresholds are taken
as normal, T ~ N(F50, sigma^2), which is the probit model

    P(survive | F) = P(T >= F) = Phi((F50 - F) / sigma).

A seed's trials are not independent draws of that model (they share the seed's T_s, which
they pin down exactly), so the model is fitted to the thresholds, one per seed: F50 is their
mean with a ``LEVEL`` Student-t interval, sigma their standard deviation, and F10 = F50 -
z_0.9 sigma the value survived 90 % of the time. Without noise every seed has the same
threshold: sigma is 0 and F50 the middle of the resolution step above the max force.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import special, stats

LEVEL = 0.9
"""The confidence level of F50's interval."""
Z_F10 = float(stats.norm.ppf(0.9))
"""F10 = F50 - Z_F10 sigma: the value survived 90 % of the time."""


@dataclass(frozen=True, slots=True)
class SurvivalFit:
    """P(survive | F) = Phi((f50 - F) / sigma), in the searched key's unit.

    Attributes:
        f50: The value survived half the time.
        f50_lo: Lower end of f50's ``LEVEL`` interval.
        f50_hi: Upper end.
        f10: The value survived 90 % of the time.
        sigma: The spread of the seeds' thresholds (0: they are equal).
        seeds: Seeds with a threshold inside the search's bounds.
    """

    f50: float
    f50_lo: float
    f50_hi: float
    f10: float
    sigma: float
    seeds: int

    def probability(self, value: np.ndarray) -> np.ndarray:
        """P(survive) at each value."""
        v = np.asarray(value, dtype=float)
        if self.sigma == 0.0:
            return np.where(v <= self.f50, 1.0, 0.0)
        return np.asarray(special.ndtr((self.f50 - v) / self.sigma))


def fit_thresholds(max_survived: np.ndarray, min_fallen: np.ndarray) -> SurvivalFit:
    """The normal (probit) fit of seeds' thresholds, each between its two bracketing values.

    A seed whose threshold is outside the search's bounds (a NaN end: censored) is left out,
    which biases the fit towards the bounds' inside; ``seeds`` says how many were kept. With
    none kept every value is NaN.
    """
    lo, hi = np.asarray(max_survived, dtype=float), np.asarray(min_fallen, dtype=float)
    inside = np.isfinite(lo) & np.isfinite(hi)
    thresholds = (lo[inside] + hi[inside]) / 2.0
    n = thresholds.size
    if n == 0:
        return SurvivalFit(math.nan, math.nan, math.nan, math.nan, math.nan, 0)
    f50 = float(thresholds.mean())
    sigma = float(thresholds.std(ddof=1)) if n > 1 else 0.0
    if sigma == 0.0:  # one seed, or equal thresholds: the interval is the resolution step
        return SurvivalFit(f50, float(lo[inside].max()), float(hi[inside].min()), f50, 0.0, n)
    half = float(stats.t.ppf(0.5 + LEVEL / 2.0, n - 1)) * sigma / math.sqrt(n)
    return SurvivalFit(f50, f50 - half, f50 + half, f50 - Z_F10 * sigma, sigma, n)


SEED_AXIS = "sim.seed"
"""The axis whose cells form one survival group."""


def survival_frame(table: pd.DataFrame, axes: list[str], leaf: str) -> pd.DataFrame:
    """One row per group of a sweep's cells that differ only in ``sim.seed``: its fit.

    Args:
        table: The sweep's table (``max_<leaf>`` and ``min_fallen_<leaf>`` per cell).
        axes: The grid's axes, ``SEED_AXIS`` among them.
        leaf: The searched key's column stem (``force_n``).

    Columns: the other axes, ``seeds``, ``f50_<leaf>``, ``f50_lo_<leaf>``, ``f50_hi_<leaf>``,
    ``f10_<leaf>``, ``sigma_<leaf>``, and the lowest and highest seed's max value.
    """
    others = [a for a in axes if a != SEED_AXIS]
    groups = table.groupby(others, sort=False) if others else [((), table)]
    rows = []
    for values, cells in groups:
        keys = values if isinstance(values, tuple) else (values,)
        fit = fit_thresholds(
            cells[f"max_{leaf}"].to_numpy(), cells[f"min_fallen_{leaf}"].to_numpy()
        )
        rows.append(
            {
                **dict(zip(others, keys, strict=True)),
                "seeds": fit.seeds,
                f"f50_{leaf}": fit.f50,
                f"f50_lo_{leaf}": fit.f50_lo,
                f"f50_hi_{leaf}": fit.f50_hi,
                f"f10_{leaf}": fit.f10,
                f"sigma_{leaf}": fit.sigma,
                f"lowest_max_{leaf}": cells[f"max_{leaf}"].min(),
                f"highest_max_{leaf}": cells[f"max_{leaf}"].max(),
            }
        )
    return pd.DataFrame(rows)
