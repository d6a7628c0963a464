"""A generic strict-priority QP stack (hierarchical least squares) of tasks and limits."""

from camctl.hqp.stack import (
    Bounds,
    Inequality,
    Item,
    LevelResult,
    Limit,
    StackResult,
    Task,
    solve_stack,
)

__all__ = [
    "Bounds",
    "Inequality",
    "Item",
    "LevelResult",
    "Limit",
    "StackResult",
    "Task",
    "solve_stack",
]
