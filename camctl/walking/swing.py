"""Swing-foot trajectories: cubic blends with zero end velocities, and their re-targeting."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


def smoothstep(tau: Any) -> Any:
    """The cubic 3 tau^2 - 2 tau^3 on [0, 1] (clipped outside): 0 -> 1 with zero end slopes.

    ``tau`` is an array or a float (a float is clipped without a NumPy call).
    """
    tau = min(max(tau, 0.0), 1.0) if isinstance(tau, float) else np.clip(tau, 0.0, 1.0)
    return tau * tau * (3.0 - 2.0 * tau)


def swing_height(tau: np.ndarray, height_m: float) -> np.ndarray:
    """Swing-foot lift over single support: a cubic up to height_m at mid-swing, then down.

    Args:
        tau: Fraction of the single-support phase elapsed, in [0, 1].
        height_m: Peak lift.
    """
    up = smoothstep(2.0 * tau)
    down = smoothstep(2.0 * tau - 1.0)
    return height_m * np.where(tau < 0.5, up, 1.0 - down)


@dataclass(frozen=True, slots=True)
class Hermite:
    """The cubic from (p0, v0) at t0 to (p1, v1) at t1 (s; positions m, velocities m/s).

    With zero end velocities it is ``smoothstep`` scaled between its ends.
    """

    t0: float
    t1: float
    p0: np.ndarray
    v0: np.ndarray
    p1: np.ndarray
    v1: np.ndarray

    def at(self, t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions and velocities at times ``t_s`` (clipped to [t0, t1]), each (len(t_s), dim)."""
        h = self.t1 - self.t0
        s = np.clip((np.asarray(t_s, dtype=float) - self.t0) / h, 0.0, 1.0)[:, None]
        s2, s3 = s * s, s * s * s
        pos = (
            (2 * s3 - 3 * s2 + 1) * self.p0
            + (s3 - 2 * s2 + s) * h * self.v0
            + (3 * s2 - 2 * s3) * self.p1
            + (s3 - s2) * h * self.v1
        )
        vel = (
            (6 * s2 - 6 * s) * self.p0
            + (3 * s2 - 4 * s + 1) * h * self.v0
            + (6 * s - 6 * s2) * self.p1
            + (3 * s2 - 2 * s) * h * self.v1
        ) / h
        return pos, vel


def _rest(value: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    value = np.atleast_1d(np.asarray(value, dtype=float))
    return value, np.zeros_like(value)


@dataclass(frozen=True, slots=True)
class SwingPath:
    """A swing foot's path over single support: x, y in one cubic, the lift z in one or two.

    Attributes:
        start_s: When the single support began (s).
        xy: The horizontal cubic (plan coordinates, m).
        lift: The lift cubics in time order (m above the ankle's standing height).
    """

    start_s: float
    xy: Hermite
    lift: tuple[Hermite, ...]

    @classmethod
    def nominal(
        cls, start_xy_m: np.ndarray, end_xy_m: np.ndarray, t0_s: float, t1_s: float, height_m: float
    ) -> SwingPath:
        """The planned swing (``_ankle_targets``): a smoothstep across, a lift up and down."""
        mid_s = 0.5 * (t0_s + t1_s)
        zero = np.zeros(2)
        return cls(
            t0_s,
            Hermite(
                t0_s,
                t1_s,
                np.array(start_xy_m, dtype=float),
                zero,
                np.array(end_xy_m, dtype=float),
                zero,
            ),
            (
                Hermite(t0_s, mid_s, *_rest(0.0), *_rest(height_m)),
                Hermite(mid_s, t1_s, *_rest(height_m), *_rest(0.0)),
            ),
        )

    def at(self, t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions and velocities (x, y, lift) at times ``t_s``, each (len(t_s), 3)."""
        t_s = np.asarray(t_s, dtype=float)
        pos, vel = np.zeros((len(t_s), 3)), np.zeros((len(t_s), 3))
        pos[:, :2], vel[:, :2] = self.xy.at(t_s)
        starts = [piece.t0 for piece in self.lift]
        which = np.clip(np.searchsorted(starts, t_s, side="right") - 1, 0, len(starts) - 1)
        for i, piece in enumerate(self.lift):
            p, v = piece.at(t_s[which == i])
            pos[which == i, 2], vel[which == i, 2] = p[:, 0], v[:, 0]
        return pos, vel

    def retarget(
        self, t_s: float, end_xy_m: np.ndarray, t1_s: float, height_m: float, min_piece_s: float
    ) -> SwingPath:
        """The path from its state at ``t_s`` to ``end_xy_m`` at ``t1_s``, continuous at ``t_s``.

        Position and velocity are this path's at ``t_s``. The lift climbs to ``height_m`` at
        the new mid-swing if that is more than ``min_piece_s`` away, then comes down;
        otherwise it comes straight down.
        """
        (p,), (v,) = self.at(np.array([t_s]))
        zero = np.zeros(2)
        xy = Hermite(t_s, t1_s, p[:2], v[:2], np.array(end_xy_m, dtype=float), zero)
        mid_s = 0.5 * (self.start_s + t1_s)
        if mid_s - t_s > min_piece_s:
            lift: tuple[Hermite, ...] = (
                Hermite(t_s, mid_s, np.array([p[2]]), np.array([v[2]]), *_rest(height_m)),
                Hermite(mid_s, t1_s, *_rest(height_m), *_rest(0.0)),
            )
        else:
            lift = (Hermite(t_s, t1_s, np.array([p[2]]), np.array([v[2]]), *_rest(0.0)),)
        return SwingPath(self.start_s, xy, lift)
