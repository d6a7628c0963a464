"""A generic strict-priority QP stack over qpsolvers (hierarchical least squares)."""

from camctl.hqp.stack import LevelResult, StackResult, Task, solve_stack

__all__ = ["LevelResult", "StackResult", "Task", "solve_stack"]
