"""Typed metric records whose field names are metrics.csv's columns.

A record is a frozen dataclass of metrics, each field named as its column (units in the name).
A field may hold another record, which is flattened into the same row: a record field typed
``X | None`` is an optional group, present only for the trials (controllers) that have it, and
its columns are then left out of the row, as metrics.csv has always done.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from collections.abc import Mapping, Sequence
from typing import Any, ClassVar, Self

from camctl.errors import CamctlError

Metric = float | bool | str
"""One value of metrics.csv."""


class UnknownMetricError(CamctlError, LookupError):
    """A metric name that no record has, or a record's metric that was not given.

    The message names the metric and where it was looked for.
    """


@dataclasses.dataclass(frozen=True, slots=True)
class _Slot:
    """One field of a record: its name, the record type it holds (if any), optional or not."""

    name: str
    record: type[MetricRecord] | None
    optional: bool


def _slot(name: str, hint: Any) -> _Slot:
    """The slot of a field from its resolved type hint."""
    args = typing.get_args(hint) if isinstance(hint, types.UnionType) else (hint,)
    records = [a for a in args if isinstance(a, type) and issubclass(a, MetricRecord)]
    return _Slot(name, records[0] if records else None, type(None) in args)


def _slots(cls: type[MetricRecord]) -> tuple[_Slot, ...]:
    """The fields of a record class, in order."""
    hints = typing.get_type_hints(cls)
    return tuple(_slot(f.name, hints[f.name]) for f in dataclasses.fields(cls))


class MetricRecord:
    """Base of the metric records (frozen, slotted dataclasses).

    Subclasses are plain dataclasses; a record whose columns are not its fields (one column
    per joint, say) overrides ``columns``, ``column_names``, ``_from_given`` and ``_absent``.
    """

    __slots__ = ()
    __dataclass_fields__: ClassVar[dict[str, dataclasses.Field[Any]]]

    def columns(self) -> dict[str, Metric]:
        """The record as metrics.csv's columns, in order; absent optional groups left out."""
        out: dict[str, Metric] = {}
        for slot in _slots(type(self)):
            value = getattr(self, slot.name)
            if isinstance(value, MetricRecord):
                out.update(value.columns())
            elif value is not None:
                out[slot.name] = value
        return out

    @classmethod
    def column_names(cls) -> tuple[str, ...]:
        """Every column a record of this type can have (optional groups included), in order."""
        names: list[str] = []
        for slot in _slots(cls):
            names += slot.record.column_names() if slot.record else [slot.name]
        return tuple(names)

    @classmethod
    def from_columns(cls, values: Mapping[str, Metric]) -> Self:
        """The record of a row of columns (as a block reports its metrics in a dict).

        An optional group is built when any of its columns is given and left out (None) when
        none is.

        Raises:
            UnknownMetricError: A column that is no field of this record, or a field that is
                not given (of a group that is).
        """
        known = cls.column_names()
        for name in values:
            if name not in known:
                raise UnknownMetricError(_unknown(cls, name))
        return cls._from_given(values)

    @classmethod
    def _from_given(cls, values: Mapping[str, Metric]) -> Self:
        """``from_columns`` without the check for unknown columns."""
        kwargs: dict[str, Any] = {}
        for slot in _slots(cls):
            if slot.record is None:
                if slot.name not in values:
                    raise UnknownMetricError(f"{cls.__name__}: metric '{slot.name}' not given")
                kwargs[slot.name] = values[slot.name]
            elif slot.optional and not set(slot.record.column_names()) & set(values):
                kwargs[slot.name] = None
            else:
                kwargs[slot.name] = slot.record._from_given(values)
        return cls(**kwargs)

    def __getitem__(self, name: str) -> Metric:
        """The value of one column of metrics.csv.

        Raises:
            UnknownMetricError: ``name`` is no column of this record type, or one of an
                optional group this trial does not have.
        """
        columns = self.columns()
        if name not in columns:
            why = "of a group this trial does not have" if self._absent(name) else "missing"
            raise UnknownMetricError(f"{type(self).__name__}: metric '{name}' {why}")
        return columns[name]

    def pick(self, names: Sequence[str]) -> dict[str, Metric | None]:
        """The named columns, None for those of an optional group this trial does not have.

        Raises:
            UnknownMetricError: A name that is no column of this record type, or one that a
                group this record has did not give.
        """
        columns = self.columns()
        for name in names:
            if name not in columns and not self._absent(name):
                raise UnknownMetricError(f"{type(self).__name__}: metric '{name}' missing")
        return {name: columns.get(name) for name in names}

    def _absent(self, name: str) -> bool:
        """Whether column ``name`` is left out of the row because its optional group is.

        Raises:
            UnknownMetricError: ``name`` is no column of this record type.
        """
        for slot in _slots(type(self)):
            if slot.record is None and slot.name == name:
                return False
            if slot.record is not None and name in slot.record.column_names():
                group = getattr(self, slot.name)
                return group is None or group._absent(name)
        raise UnknownMetricError(_unknown(type(self), name))


def _unknown(cls: type[MetricRecord], name: str) -> str:
    """The message for a metric name that records of ``cls`` do not have."""
    return f"{cls.__name__} has no metric '{name}'; metrics: {', '.join(cls.column_names())}"


def check_metric_names(names: Sequence[str], allowed: Sequence[str], where: str) -> tuple[str, ...]:
    """``names`` if each is in ``allowed``, for lists of metric names kept by hand.

    Raises:
        UnknownMetricError: The first name that is not allowed, with ``where`` it was listed.
    """
    for name in names:
        if name not in allowed:
            raise UnknownMetricError(
                f"{where}: '{name}' is not a metric; metrics: {', '.join(allowed)}"
            )
    return tuple(names)
