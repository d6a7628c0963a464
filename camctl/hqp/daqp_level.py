"""One level of the stack through DAQP's own API, warm-started, with its buffers kept.

qpsolvers builds a ``Problem``, unpacks it, concatenates the bounds and inequalities into new
arrays and then calls ``daqp.solve``: about 20 us per level here, of which DAQP's own work is
about 6. This calls ``daqp.solve`` directly, with the bound arrays and the constraint senses
allocated once per problem size and rewritten in place, and the primal warm start qpsolvers
passes (the last solution). The problem and the start are the same, so the result is the same
to the bit (tests/test_hqp.py, tests/test_golden.py).

``daqp.Model`` (a workspace set up once and updated in place, warm-started from its last active
set) was measured too: 5.4 us per level against 6.1 us for ``daqp.solve``. It was not kept: a
trial is copied (``Trial.branch``) and pickled (sweep checkpoints), which a ``daqp.Model``
refuses, and rebuilding it would start a branched trial from another active set than the same
trial run from t = 0, so that the two would differ at rounding level instead of being equal.
"""

from __future__ import annotations

from ctypes import c_int

import daqp
import numpy as np

INFINITY = 1e30
"""What DAQP takes as an absent bound."""


class DaqpLevel:
    """A level's QP  min 1/2 x'Px + q'x  s.t.  lb <= x <= ub,  G x <= h, solved by DAQP.

    Holds the bound and sense arrays of the last problem size, rewritten in place.
    """

    def __init__(self) -> None:
        self._size: tuple[int, int] = (-1, -1)
        self._bupper = np.empty(0)
        self._blower = np.empty(0)
        self._sense = np.empty(0, dtype=c_int)
        self._no_rows = np.empty((0, 0))

    def solve(
        self,
        P: np.ndarray,
        q: np.ndarray,
        G: np.ndarray | None,
        h: np.ndarray | None,
        lb: np.ndarray | None,
        ub: np.ndarray | None,
        warm: np.ndarray | None = None,
    ) -> tuple[np.ndarray, bool]:
        """Solve the level from the primal start ``warm``; return (x, found)."""
        n = len(q)
        rows = 0 if G is None else len(G)
        if (n, rows) != self._size:
            self._resize(n, rows)
        bupper, blower = self._bupper, self._blower
        bupper[:n] = INFINITY if ub is None else ub
        blower[:n] = -INFINITY if lb is None else lb
        if G is not None and h is not None:
            bupper[n:] = h
        self._sense[:] = 0  # DAQP writes the final active set into it
        A = self._no_rows if G is None else G
        x, _, exitflag, _ = daqp.solve(P, q, A, bupper, blower, self._sense, primal_start=warm)
        return x, exitflag > 0

    def _resize(self, n: int, rows: int) -> None:
        """Buffers for n variables and rows inequalities."""
        self._size = (n, rows)
        self._bupper = np.empty(n + rows)
        self._blower = np.full(n + rows, -INFINITY)
        self._sense = np.zeros(n + rows, dtype=c_int)
        self._no_rows = np.empty((0, n))
