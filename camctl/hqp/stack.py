"""Hierarchical quadratic programming: levels of weighted least-squares tasks, solved in order.

A level is a list of tasks (``Task``) and limits (``Bounds``, ``Inequality``). Level k minimises
sum_i w_i |A_i x - b_i|^2 over its tasks, subject to the limits of its own and every higher
level (a limit is a hard constraint from the level that states it down), and to every task of a
higher level staying within +-tolerance of the value it had at that level's optimum (eq. 14 of
the paper generalised to N levels; a tolerance of 0 is a strict hierarchy, enforced as a band
of +-1e-9 rather than an equality, because equalities that coincide with active bounds make
quadprog and piqp report failure). A task whose tolerance is None is a regulariser: lower
levels do not preserve it. One level is the plain weighted QP.

Each level is a ``qpsolvers.Problem`` handed to the backend named by ``solver``, except for the
default ``daqp``: DAQP's own API with buffers kept from tick to tick (``daqp_level``);
``daqp_qpsolvers`` is the same solver through qpsolvers, to compare the two paths.
"""

from __future__ import annotations

import functools
import math
import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import qpsolvers
from qpsolvers.warnings import SparseConversionWarning

from camctl.errors import CamctlError
from camctl.hqp.daqp_level import DaqpLevel


@dataclass(frozen=True, slots=True)
class Task:
    """A weighted linear least-squares task A x ~ b.

    Attributes:
        A: Task matrix (m x n); None means the identity (a task on x itself, m = n), which
            the stack handles without forming the matrix.
        b: Target (m,).
        weight: Weight of the task in its level's cost.
        tolerance: How far lower levels may move A x from this level's optimum (per row, same
            units as b); 0 is strict, None means lower levels do not preserve this task.
    """

    A: np.ndarray | None
    b: np.ndarray
    weight: float = 1.0
    tolerance: float | None = 0.0

    def matrix(self, n: int) -> np.ndarray:
        """The task matrix, the identity of size n when A is None."""
        return np.eye(n) if self.A is None else self.A

    def values(self, x: np.ndarray) -> np.ndarray:
        """A x."""
        return x if self.A is None else self.A @ x

    def relaxed(self, tolerance: float | None) -> Task:
        """The same task (arrays shared) with another tolerance."""
        return Task(self.A, self.b, self.weight, tolerance)

    def weighted(self, weight: float) -> Task:
        """The same task (arrays shared) with another weight."""
        return Task(self.A, self.b, weight, self.tolerance)


@dataclass(frozen=True, slots=True)
class Bounds:
    """The limit lb <= x <= ub (per variable, units of x), in its level and every lower one."""

    lb: np.ndarray
    ub: np.ndarray


@dataclass(frozen=True, slots=True)
class Inequality:
    """The limit G x <= h (G: m x n), in its level and every lower one."""

    G: np.ndarray
    h: np.ndarray


Limit = Bounds | Inequality
"""A hard constraint of a level."""
Item = Task | Limit
"""What a level lists."""


@dataclass(frozen=True, slots=True)
class LevelResult:
    """What one level produced.

    Attributes:
        x: The level's solution (NaN if it failed).
        tasks: The level's tasks (by reference: a caller that rewrites their arrays in place,
            as the CAM controller does every tick, changes what ``residual`` reports).
        found: Whether the backend found a solution.
        solve_time_s: Wall time of the backend call.
        lb: The lower bounds the level was solved under (None if unbounded).
        ub: The upper bounds.
    """

    x: np.ndarray
    tasks: tuple[Task, ...]
    found: bool
    solve_time_s: float
    lb: np.ndarray | None = None
    ub: np.ndarray | None = None

    @property
    def residual(self) -> float:
        """sum_i w_i |A_i x - b_i|^2 of the level's tasks at x (NaN if the level failed)."""
        if not self.found:
            return math.nan
        return float(
            sum(t.weight * float(np.sum((t.values(self.x) - t.b) ** 2)) for t in self.tasks)
        )

    @property
    def tolerances(self) -> tuple[float, ...]:
        """Tolerance this level's preserved tasks handed down (one per task)."""
        return tuple(float(t.tolerance) for t in self.tasks if t.tolerance is not None)

    @property
    def active_bounds(self) -> np.ndarray:
        """Mask of variables at a bound (within 1e-9)."""
        active = np.zeros(len(self.x), dtype=bool)
        for bound in (self.lb, self.ub):
            if bound is not None:
                active |= np.abs(self.x - bound) <= ACTIVE_BOUND
        return active


@dataclass(frozen=True, slots=True)
class StackResult:
    """The result of a whole stack.

    Attributes:
        x: Solution of the last level that succeeded (NaN if the first failed).
        levels: Per-level results, up to and including the first failure.
    """

    x: np.ndarray
    levels: tuple[LevelResult, ...]

    @property
    def success(self) -> bool:
        """Whether every level was solved."""
        return all(level.found for level in self.levels)

    @property
    def solve_time_s(self) -> float:
        """Total backend time over the levels."""
        return sum(level.solve_time_s for level in self.levels)


# OSQP takes sparse matrices; the 8-variable problems here are dense on purpose.
warnings.filterwarnings("ignore", category=SparseConversionWarning)

STRICT_BAND = 1e-9
"""Half-width (task units) of the band that enforces a tolerance of 0."""
ACTIVE_BOUND = 1e-9
"""Distance to a bound (units of x) within which a variable counts as at the bound."""
SOLVER_OPTIONS: dict[str, dict[str, Any]] = {
    "osqp": {
        "eps_abs": 1e-9,
        "eps_rel": 1e-9,
        "polishing": False,
        "max_iter": 200000,
        "raise_error": False,
    },
    "proxqp": {"eps_abs": 1e-10, "eps_rel": 0.0, "max_iter": 10000},
    "piqp": {"eps_abs": 1e-10, "eps_rel": 1e-10, "max_iter": 1000},
}
"""Backend settings that bring the ADMM and interior-point backends to active-set accuracy."""


class SolverError(CamctlError):
    """An unknown or uninstalled QP backend."""


NATIVE = "daqp"
"""The backend solved through its own API (``daqp_level``)."""
THROUGH_QPSOLVERS = {"daqp_qpsolvers": "daqp"}
"""Names for a native backend's path through qpsolvers (to compare the two)."""
_QPSOLVERS = frozenset(qpsolvers.available_solvers)
INSTALLED = tuple(
    sorted(_QPSOLVERS | {a for a, name in THROUGH_QPSOLVERS.items() if name in _QPSOLVERS})
)
"""Every ``solver`` name this machine can run."""


def check_solver(solver: str) -> None:
    """Raise SolverError unless this backend is installed."""
    if solver not in INSTALLED:
        raise SolverError(f"solver '{solver}' is not installed; available: {', '.join(INSTALLED)}")


@functools.lru_cache(maxsize=64)
def _scaled_identity(n: int, diagonal: float) -> np.ndarray:
    """A read-only n x n diagonal matrix (the Hessian of a level of identity tasks); copy it."""
    P = np.diag(np.full(n, diagonal))
    P.flags.writeable = False
    return P


def _cost(tasks: Sequence[Task], n: int, regularization: float) -> tuple[np.ndarray, np.ndarray]:
    """P and q of 1/2 x'Px + q'x = sum w |A x - b|^2 (+ regularization |x|^2), constant dropped.

    A level of identity tasks only has a constant P, built once.
    """
    if all(t.A is None for t in tasks):
        q = np.zeros(n)
        weights = 0.0
        for t in tasks:
            w2 = 2.0 * t.weight
            weights += w2
            q -= w2 * t.b
        # A copy: some backends (quadprog) take the Hessian as a writable buffer.
        return _scaled_identity(n, weights + 2.0 * regularization).copy(), q
    P = np.zeros((n, n))
    q = np.zeros(n)
    diagonal = P.reshape(-1)[:: n + 1]  # a view on the diagonal
    for t in tasks:
        w2 = 2.0 * t.weight
        if t.A is None:
            diagonal += w2
            q -= w2 * t.b
        else:
            P += w2 * (t.A.T @ t.A)
            q -= w2 * (t.A.T @ t.b)
    diagonal += 2.0 * regularization
    return P, q


def _bands(
    tasks: Sequence[Task], x: np.ndarray, G: np.ndarray | None, h: np.ndarray | None
) -> tuple[np.ndarray | None, np.ndarray | None]:
    """G x <= h extended by  value - band <= A x <= value + band  for each preserved task."""
    preserved = [t for t in tasks if t.tolerance is not None]
    if not preserved:
        return G, h
    n = len(x)
    start = 0 if G is None else len(G)
    rows = start + 2 * sum(n if t.A is None else len(t.A) for t in preserved)
    G_out, h_out = np.empty((rows, n)), np.empty(rows)
    if G is not None and h is not None:
        G_out[:start], h_out[:start] = G, h
    for t in preserved:
        band = max(float(t.tolerance), STRICT_BAND)  # type: ignore[arg-type]
        value = t.values(x)
        m = len(value)
        upper, lower = slice(start, start + m), slice(start + m, start + 2 * m)
        G_out[upper] = t.matrix(n)
        np.negative(G_out[upper], out=G_out[lower])
        np.add(value, band, out=h_out[upper])
        np.subtract(band, value, out=h_out[lower])
        start += 2 * m
    return G_out, h_out


def _with_limits(
    level: Sequence[Item],
    lb: np.ndarray | None,
    ub: np.ndarray | None,
    G: np.ndarray | None,
    h: np.ndarray | None,
) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray | None, np.ndarray | None]:
    """The constraints (lb, ub, G, h) tightened by a level's limits (the arrays kept if none)."""
    for limit in level:
        if isinstance(limit, Bounds):
            lb = limit.lb if lb is None else np.maximum(lb, limit.lb)
            ub = limit.ub if ub is None else np.minimum(ub, limit.ub)
        elif isinstance(limit, Inequality):
            G = limit.G if G is None else np.vstack([G, limit.G])
            h = limit.h if h is None else np.concatenate([h, limit.h])
    return lb, ub, G, h


def _solve_level(
    P: np.ndarray,
    q: np.ndarray,
    G: np.ndarray | None,
    h: np.ndarray | None,
    lb: np.ndarray | None,
    ub: np.ndarray | None,
    warm: np.ndarray | None,
    solver: str,
    workspace: DaqpLevel | None,
) -> tuple[np.ndarray | None, bool]:
    """One level's QP with the native workspace when given, else through qpsolvers.

    Returns:
        The solution (None or non-finite if none was found) and whether one was found.
    """
    if workspace is not None:
        return workspace.solve(P, q, G, h, lb, ub, warm)
    problem = qpsolvers.Problem(P, q, G, h, None, None, lb, ub)
    backend = THROUGH_QPSOLVERS.get(solver, solver)
    options = SOLVER_OPTIONS.get(solver, {})
    solution = qpsolvers.solve_problem(problem, solver=backend, initvals=warm, **options)
    return solution.x, bool(solution.found)


def _variables(levels: Sequence[Sequence[Item]]) -> int:
    """The number of variables, from the first task of the stack.

    Raises:
        ValueError: The stack lists no task.
    """
    first = next((t for level in levels for t in level if isinstance(t, Task)), None)
    if first is None:
        raise ValueError("a stack needs at least one task")
    return len(first.b) if first.A is None else first.A.shape[1]


def _level_workspace(workspace: list[DaqpLevel], k: int) -> DaqpLevel:
    """Level k's native buffers, the list grown to hold them."""
    while len(workspace) <= k:
        workspace.append(DaqpLevel())
    return workspace[k]


def solve_stack(
    levels: Sequence[Sequence[Item]],
    lb: np.ndarray | None = None,
    ub: np.ndarray | None = None,
    G: np.ndarray | None = None,
    h: np.ndarray | None = None,
    solver: str = "daqp",
    regularization: float = 1e-12,
    initvals: np.ndarray | None = None,
    workspace: list[DaqpLevel] | None = None,
) -> StackResult:
    """Solve a stack of levels in priority order.

    Args:
        levels: Levels, highest priority first; each a sequence of tasks and limits.
        lb: Lower bounds on x in every level (a ``Bounds`` in the first level, given apart).
        ub: Upper bounds on x in every level.
        G: Linear inequalities G x <= h in every level.
        h: Their right-hand side.
        solver: Backend name (``INSTALLED``).
        regularization: Tiny weight on |x|^2 that keeps every level's Hessian positive definite.
        initvals: Warm start for the first level, where the backend supports it; each lower
            level starts from the solution of the one above.
        workspace: For the native backend: one ``DaqpLevel`` per level, kept by the caller
            from tick to tick (grown as needed); None uses fresh ones.

    Raises:
        SolverError: The backend is not installed.
    """
    check_solver(solver)
    n = _variables(levels)
    native = solver == NATIVE
    if native and workspace is None:
        workspace = []
    results: list[LevelResult] = []
    x_last = None
    warm = initvals
    last = len(levels) - 1
    for k, level in enumerate(levels):
        tasks = [t for t in level if isinstance(t, Task)]
        if len(tasks) < len(level):
            lb, ub, G, h = _with_limits(level, lb, ub, G, h)
        P, q = _cost(tasks, n, regularization)
        level_workspace = _level_workspace(workspace, k) if native else None  # type: ignore[arg-type]
        start = time.perf_counter()
        x, found = _solve_level(P, q, G, h, lb, ub, warm, solver, level_workspace)
        elapsed = time.perf_counter() - start
        # A sum is finite only if every term is: one reduction instead of isfinite + all.
        if not found or x is None or not math.isfinite(x.sum()):
            results.append(LevelResult(np.full(n, np.nan), tuple(tasks), False, elapsed))
            break
        x = np.asarray(x, dtype=float)
        results.append(LevelResult(x, tuple(tasks), True, elapsed, lb, ub))
        if k < last:
            G, h = _bands(tasks, x, G, h)
        x_last = warm = x
    if x_last is None:
        x_last = np.full(n, np.nan)
    return StackResult(x=x_last, levels=tuple(results))
