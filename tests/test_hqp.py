"""Invariants of the strict-priority QP stack, on random problems and on every backend."""

import itertools

import numpy as np
import pytest
import qpsolvers

from camctl.hqp import Bounds, Inequality, Task, solve_stack
from camctl.hqp.stack import INSTALLED, SolverError

N = 8
BACKENDS = sorted(
    s for s in ("daqp", "daqp_qpsolvers", "piqp", "proxqp", "osqp", "quadprog") if s in INSTALLED
)


def random_problem(rng, bound=0.5):
    """A CAM-like stack: 2 rows to track at level 1, a full-rank return task at level 2."""
    A1 = rng.normal(size=(2, N))
    b1 = rng.normal(size=2) * 2.0
    b2 = rng.normal(size=N)
    lb, ub = -bound * np.ones(N), bound * np.ones(N)
    return A1, b1, b2, lb, ub


@pytest.mark.parametrize("tol", [0.0, 0.05, 0.4])
def test_level_2_keeps_level_1_task_values_within_the_tolerance(rng, tol):
    for _ in range(30):
        A1, b1, b2, lb, ub = random_problem(rng)
        alone = solve_stack(
            [[Task(A1, b1, tolerance=tol), Task(np.eye(N), np.zeros(N), 0.02, None)]], lb, ub
        )
        stack = solve_stack(
            [
                [Task(A1, b1, tolerance=tol), Task(np.eye(N), np.zeros(N), 0.02, None)],
                [Task(np.eye(N), b2)],
            ],
            lb,
            ub,
        )
        assert stack.success
        np.testing.assert_allclose(stack.levels[0].x, alone.x, atol=1e-7)
        drift = np.abs(A1 @ stack.x - A1 @ alone.x)
        assert np.all(drift <= tol + 1e-6)
        assert np.all(stack.x >= lb - 1e-9) and np.all(stack.x <= ub + 1e-9)
        assert stack.levels[0].tolerances == (tol,)


def test_without_active_inequalities_the_stack_is_the_null_space_projection(rng):
    for _ in range(20):
        A1 = rng.normal(size=(2, N))
        b1, b2 = rng.normal(size=2), rng.normal(size=N)
        A2 = rng.normal(size=(N, N))
        stack = solve_stack([[Task(A1, b1)], [Task(A2, b2)]], -1e3 * np.ones(N), 1e3 * np.ones(N))
        pinv1 = np.linalg.pinv(A1)
        null1 = np.eye(N) - pinv1 @ A1
        x1 = pinv1 @ b1
        closed = x1 + null1 @ np.linalg.pinv(A2 @ null1) @ (b2 - A2 @ x1)
        assert not np.any(stack.levels[-1].active_bounds)
        np.testing.assert_allclose(stack.x, closed, atol=1e-6)


def test_the_lower_level_cost_does_not_increase_as_the_tolerance_grows(rng):
    for _ in range(20):
        A1, b1, b2, lb, ub = random_problem(rng)
        costs = []
        for tol in (0.0, 0.01, 0.1, 0.4, 1.0, 5.0):
            stack = solve_stack([[Task(A1, b1, tolerance=tol)], [Task(np.eye(N), b2)]], lb, ub)
            costs.append(stack.levels[1].residual)
        assert all(b <= a + 1e-7 for a, b in itertools.pairwise(costs))


@pytest.mark.parametrize("backend", BACKENDS)
def test_every_backend_gives_the_same_solution(rng, backend):
    for _ in range(10):
        A1, b1, b2, lb, ub = random_problem(rng)
        levels = [
            [Task(A1, b1, tolerance=0.1), Task(np.eye(N), np.zeros(N), 0.02, None)],
            [Task(np.eye(N), b2)],
        ]
        reference = solve_stack(
            levels, lb, ub, solver="quadprog" if "quadprog" in BACKENDS else "daqp"
        )
        other = solve_stack(levels, lb, ub, solver=backend)
        assert other.success
        np.testing.assert_allclose(other.x, reference.x, atol=1e-5)


def test_the_native_daqp_workspace_solves_what_daqp_through_qpsolvers_solves(rng):
    """One workspace over a sequence of stacks (as in the loop) against a fresh qpsolvers
    problem for each: the same solution."""
    workspace = []
    for k in range(60):
        A1, b1, b2, lb, ub = random_problem(rng, bound=0.2 + 0.3 * (k % 3))
        levels = [
            [Task(A1, b1, tolerance=0.05 * (k % 4)), Task(None, np.zeros(N), 0.02, None)],
            [Task(None, b2)],
        ]
        native = solve_stack(levels, lb, ub, solver="daqp", workspace=workspace)
        through = solve_stack(levels, lb, ub, solver="daqp_qpsolvers")
        assert native.success and through.success
        np.testing.assert_allclose(native.x, through.x, rtol=0, atol=1e-12)
        for a, b in zip(native.levels, through.levels, strict=True):
            np.testing.assert_allclose(a.x, b.x, rtol=0, atol=1e-12)
    assert len(workspace) == 2  # one per level, reused


def test_the_stack_agrees_with_daqp_hierarchical_mode(rng):
    daqp = pytest.importorskip("daqp")
    for _ in range(10):
        A1 = rng.normal(size=(2, N))
        b1, b2 = rng.normal(size=2), rng.normal(size=N)
        stack = solve_stack([[Task(A1, b1)], [Task(np.eye(N), b2)]])
        A = np.vstack([A1, np.eye(N)])
        b = np.concatenate([b1, b2])
        x, _, flag, _ = daqp.solve(
            1e-9 * np.eye(N),
            np.zeros(N),
            A,
            b.copy(),
            b.copy(),
            np.zeros(len(b), dtype=np.int32),
            break_points=np.array([2, 2 + N], dtype=np.int32),
        )
        assert flag > 0
        np.testing.assert_allclose(stack.x, x, atol=1e-6)


def test_one_level_is_the_plain_weighted_qp(rng):
    A1, b1, b2, lb, ub = random_problem(rng)
    stack = solve_stack([[Task(A1, b1, 3.0), Task(np.eye(N), b2, 1.0)]], lb, ub)
    P = 2 * (3.0 * A1.T @ A1 + np.eye(N))
    q = -2 * (3.0 * A1.T @ b1 + b2)
    direct = qpsolvers.solve_qp(
        P, q, lb=lb, ub=ub, solver="quadprog" if "quadprog" in BACKENDS else "daqp"
    )
    np.testing.assert_allclose(stack.x, direct, atol=1e-7)


def test_an_unknown_backend_lists_the_installed_ones():
    with pytest.raises(SolverError, match=r"solver 'gurobi' is not installed; available: .*daqp"):
        solve_stack([[Task(np.eye(2), np.zeros(2))]], solver="gurobi")


def test_an_infeasible_level_is_reported_not_raised():
    lb, ub = np.ones(2), np.zeros(2)  # empty box
    result = solve_stack([[Task(np.eye(2), np.zeros(2))]], lb, ub, solver="daqp")
    assert not result.success
    assert np.all(np.isnan(result.x))


@pytest.mark.parametrize("backend", BACKENDS)
def test_bounds_listed_in_the_first_level_are_the_bounds_given_to_the_stack(rng, backend):
    for _ in range(10):
        A1, b1, b2, lb, ub = random_problem(rng)
        level_1 = [Task(A1, b1, tolerance=0.05), Task(None, np.zeros(N), 0.02, None)]
        given = solve_stack([level_1, [Task(None, b2)]], lb, ub, solver=backend)
        listed = solve_stack([[*level_1, Bounds(lb, ub)], [Task(None, b2)]], solver=backend)
        assert listed.success
        np.testing.assert_allclose(listed.x, given.x, atol=1e-9)


def test_a_limit_holds_from_its_level_down_and_not_above(rng):
    """Bounds stated in level 2 leave level 1 free and bind level 2; two bounds intersect."""
    for _ in range(10):
        A1, b1, b2, lb, ub = random_problem(rng, bound=0.1)
        loose = Bounds(-10 * np.ones(N), 10 * np.ones(N))
        stack = solve_stack(
            [[Task(A1, b1, tolerance=None), loose], [Task(None, b2), Bounds(lb, ub), loose]]
        )
        assert stack.success
        x1, x2 = stack.levels[0].x, stack.levels[1].x
        np.testing.assert_allclose(A1 @ x1, b1, atol=1e-7)  # unconstrained at level 1
        assert np.abs(x1).max() > 0.1  # ... where the tight bounds would have bound it
        assert np.all(x2 >= lb - 1e-9) and np.all(x2 <= ub + 1e-9)
        np.testing.assert_array_equal(stack.levels[1].lb, lb)


def test_a_level_may_list_its_limits_first_and_a_stack_needs_a_task(rng):
    A1, b1, b2, lb, ub = random_problem(rng)
    first = solve_stack([[Bounds(lb, ub), Task(A1, b1, tolerance=0.0)], [Task(None, b2)]])
    last = solve_stack([[Task(A1, b1, tolerance=0.0), Bounds(lb, ub)], [Task(None, b2)]])
    np.testing.assert_array_equal(first.x, last.x)
    with pytest.raises(ValueError, match="at least one task"):
        solve_stack([[Bounds(lb, ub)]])


@pytest.mark.parametrize("backend", BACKENDS)
def test_an_inequality_of_level_1_holds_in_level_2_with_the_preserved_task(rng, backend):
    # ADMM (osqp) to 1e-6; the others to 1e-8 (level 1 is rank 2 plus a 1e-12 regulariser)
    tol = 1e-6 if backend == "osqp" else 1e-8
    for _ in range(10):
        A1, b1, b2, lb, ub = random_problem(rng)
        G, h = rng.normal(size=(3, N)), np.full(3, 0.05)
        stack = solve_stack(
            [[Task(A1, b1, tolerance=0.2), Bounds(lb, ub), Inequality(G, h)], [Task(None, b2)]],
            solver=backend,
        )
        assert stack.success
        for level in stack.levels:
            assert np.all(G @ level.x <= h + tol)
            assert np.all(level.x >= lb - tol) and np.all(level.x <= ub + tol)
        drift = np.abs(A1 @ stack.x - A1 @ stack.levels[0].x)
        assert np.all(drift <= 0.2 + tol)  # the level-1 task held within its tolerance
        assert np.abs(G @ stack.x - h).min() < 1e-5  # binding: the limit did something
