"""Kajita preview control of the cart-table model, gains from the discrete Riccati equation.

Per axis, state x = [c, c_dot, c_ddot], input jerk, output ZMP p = c - (z_c / g) c_ddot. The
incremental (integral-action) form of Katayama et al.: the augmented state [e, dx] with
e = p - p_ref, cost sum Qe e^2 + dx' Qx dx + R du^2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg


@dataclass(frozen=True, slots=True)
class PreviewGains:
    """Gains of the incremental preview controller.

    Attributes:
        A: Cart-table state matrix (3x3).
        B: Input vector (3,).
        C: Output row (3,).
        Gi: Integral gain on the ZMP error.
        Gx: State-increment gain (3,).
        Gd: Preview gains on future reference increments, j = 1..NL.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    Gi: float
    Gx: np.ndarray
    Gd: np.ndarray


def preview_gains(
    dt_s: float,
    com_height_m: float,
    horizon: int,
    gravity_mps2: float = 9.81,
    q_e: float = 1.0,
    q_x: float = 0.0,
    r: float = 1e-6,
) -> PreviewGains:
    """Solve the DARE of the augmented cart-table system and build the preview gains.

    Args:
        dt_s: Sample time.
        com_height_m: Cart-table height z_c.
        horizon: Preview length NL in samples.
        gravity_mps2: Gravity in the output equation (the authors' code uses 9.81).
        q_e: Weight of the ZMP error.
        q_x: Weight of each state increment.
        r: Weight of the jerk increment.
    """
    A = np.array([[1.0, dt_s, dt_s**2 / 2], [0.0, 1.0, dt_s], [0.0, 0.0, 1.0]])
    B = np.array([dt_s**3 / 6, dt_s**2 / 2, dt_s])
    C = np.array([1.0, 0.0, -com_height_m / gravity_mps2])
    At = np.zeros((4, 4))
    At[0, 0] = 1.0
    At[0, 1:] = C @ A
    At[1:, 1:] = A
    Bt = np.concatenate([[C @ B], B]).reshape(4, 1)
    Q = np.diag([q_e, q_x, q_x, q_x])
    R = np.array([[r]])
    P = scipy.linalg.solve_discrete_are(At, Bt, Q, R)
    denom = r + float((Bt.T @ P @ Bt).item())
    K = (Bt.T @ P @ At).ravel() / denom
    Ac = At - Bt @ K.reshape(1, 4)
    It = np.array([1.0, 0.0, 0.0, 0.0])
    Gd = np.zeros(horizon)
    X = -Ac.T @ P @ It
    for j in range(horizon):
        Gd[j] = float((Bt.T @ X).item()) / denom
        X = Ac.T @ X
    return PreviewGains(A=A, B=B, C=C, Gi=float(K[0]), Gx=K[1:].copy(), Gd=Gd)


def preview_trajectory(gains: PreviewGains, p_ref: np.ndarray, x0: np.ndarray) -> np.ndarray:
    """Run the preview controller open-loop over a whole ZMP reference.

    Args:
        gains: Preview gains (horizon NL = len(gains.Gd)).
        p_ref: Reference ZMP per tick for one axis, length N + NL (the last NL samples are the
            preview of the final ticks).
        x0: Initial state [c, c_dot, c_ddot].

    Returns:
        States per tick, shape (N, 3), N = len(p_ref) - NL.
    """
    horizon = len(gains.Gd)
    n = len(p_ref) - horizon
    dp = np.diff(p_ref)  # dp[k] = p_ref[k + 1] - p_ref[k]
    # preview[k] = sum_{j=1..NL} Gd[j-1] * dp[k + j - 1 + 1 - 1]: the future increments after k.
    preview = np.correlate(dp, gains.Gd, mode="valid")[:n]
    A, B, C = gains.A, gains.B, gains.C
    xs = np.zeros((n, 3))
    x = np.asarray(x0, dtype=float).copy()
    x_prev = x.copy()
    u = 0.0
    Gi, Gx = gains.Gi, gains.Gx
    for k in range(n):
        xs[k] = x
        e = C @ x - p_ref[k]
        u += -Gi * e - Gx @ (x - x_prev) - preview[k]
        x_prev = x
        x = A @ x + B * u
    return xs
