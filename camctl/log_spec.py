"""Time-series columns as a spec: each block declares its columns (name, unit, getter) beside it.

A ``Column`` is one quantity (a scalar or a small vector, one name per component); a
``LogSpec`` is a block's list of them and writes one row of values read from the block. The
getters take the block as their argument (no closures), so a ``copy.deepcopy`` of a trial logs
its own objects.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

import numpy as np

Owner = TypeVar("Owner")


@dataclass(frozen=True, slots=True)
class Column(Generic[Owner]):
    """One logged quantity.

    Attributes:
        names: One name per component, without the unit (``("com_x", "com_y")``).
        unit: The unit suffix of every component's column (``"m"``; ``""`` for counts, flags).
        get: The values from the owning block: a float, or an array of ``len(names)``.
    """

    names: tuple[str, ...]
    unit: str
    get: Callable[[Owner], Any]

    @property
    def headers(self) -> tuple[str, ...]:
        """The column names with their unit suffix (``com_x_m``)."""
        return tuple(f"{n}_{self.unit}" if self.unit else n for n in self.names)


class LogSpec(Generic[Owner]):
    """A block's columns in order, and the writer of their values into a row.

    Args:
        columns: The block's columns.
    """

    def __init__(self, columns: Sequence[Column[Owner]]) -> None:
        self.columns = tuple(columns)
        self.headers: tuple[str, ...] = tuple(h for c in self.columns for h in c.headers)
        """Every column name, in row order."""
        starts = np.cumsum([0, *(len(c.names) for c in self.columns)])
        self._slots = [
            (c, slice(int(a), int(b)), int(b - a))
            for c, a, b in zip(self.columns, starts[:-1], starts[1:], strict=True)
        ]

    def __len__(self) -> int:
        return len(self.headers)

    def write(self, owner: Owner, out: np.ndarray) -> None:
        """Write the values read from ``owner`` into ``out[: len(self)]``.

        Raises:
            ValueError: A getter returned another number of values than its column has names.
        """
        for column, where, width in self._slots:
            value = column.get(owner)
            if np.size(value) != width:
                raise ValueError(f"column {column.headers}: {np.size(value)} values for {width}")
            out[where] = value


def xy(name: str) -> tuple[str, str]:
    """The x and y component names of a quantity."""
    return (f"{name}_x", f"{name}_y")


def xyz(name: str) -> tuple[str, str, str]:
    """The x, y and z component names of a quantity."""
    return (f"{name}_x", f"{name}_y", f"{name}_z")
