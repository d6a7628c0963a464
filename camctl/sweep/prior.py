"""Where a cell's threshold is expected, from the thresholds its grid already knows."""

from __future__ import annotations

import statistics
from collections.abc import Mapping
from typing import Any

Values = tuple[tuple[str, Any], ...]
"""A cell's axis values, in axis order (``Cell.values``)."""


def _changed(a: Values, b: Values) -> int | None:
    """The index of the one axis in which two cells differ, or None (none, or several)."""
    diff = [i for i, (x, y) in enumerate(zip(a, b, strict=True)) if x != y]
    return diff[0] if len(diff) == 1 else None


def _with(values: Values, axis: int, value: Any) -> Values:
    """The cell with one axis set to ``value``."""
    key = values[axis][0]
    return (*values[:axis], (key, value), *values[axis + 1 :])


def _axis_ratios(known: Mapping[Values, float], axis: int, to: Any, frm: Any) -> list[float]:
    """How thresholds scale when ``axis`` goes from ``frm`` to ``to`` elsewhere in the grid.

    The ratios of the known pairs of cells that differ only there.
    """
    ratios = []
    for values, threshold in known.items():
        if values[axis][1] == to:
            other = known.get(_with(values, axis, frm))
            if other is not None and other > 0.0:
                ratios.append(threshold / other)
    return ratios


def expected_threshold(cell: Values, known: Mapping[Values, float]) -> float | None:
    """The threshold expected for ``cell`` from the known (finite) thresholds of other cells.

    Each known neighbour (a cell that differs from ``cell`` in one axis) predicts its own
    threshold times the median ratio that change of that axis makes where it is known
    (``_axis_ratios``). The expectation is the median of the predictions whose ratio is known,
    or, when none is, of the neighbours' own thresholds. None without a known neighbour.
    """
    scaled, plain = [], []
    for values, threshold in known.items():
        axis = _changed(cell, values)
        if axis is not None:
            plain.append(threshold)
            ratios = _axis_ratios(known, axis, cell[axis][1], values[axis][1])
            if ratios:
                scaled.append(threshold * statistics.median(ratios))
    predictions = scaled or plain
    return statistics.median(predictions) if predictions else None
