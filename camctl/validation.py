"""Validation where each value lives: every schema field declares what it allows.

A field's allowed values sit in its ``metadata`` (``field(default=..., metadata=allowed(...))``)
next to its default and docstring; ``check_fields`` walks a configuration and raises one
``ConfigError`` naming the first value that breaks its field's rule. Without a declaration a
float must still be finite and a bool a real bool; lists and dicts are checked element by
element.
"""

from __future__ import annotations

import dataclasses
import importlib
import math
import types
import typing
from typing import Any

from camctl.errors import ConfigError

KEY = "camctl.allowed"
"""The metadata key of a field's ``Allowed``."""


@dataclasses.dataclass(frozen=True, slots=True)
class Allowed:
    """What a field (or each element of a list or dict field) allows.

    Attributes:
        gt, ge, lt, le: Bounds (exclusive, inclusive); None for none.
        choices: The allowed strings, if the field is a name.
        choices_of: Or the dotted path of a registry (a dict) whose keys are the allowed
            names, imported when a value is checked (``camctl.controllers.registry.REGISTRY``):
            the schema names a registry without importing what it registers.
        length: The required number of elements of a list.
        hint: Appended to the message (for example the paper's values).
    """

    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    choices: tuple[str, ...] | None = None
    choices_of: str | None = None
    length: int | None = None
    hint: str = ""

    def names(self) -> tuple[str, ...] | None:
        """The allowed names: ``choices``, or the keys of the ``choices_of`` registry."""
        if self.choices_of is None:
            return self.choices
        module, _, name = self.choices_of.rpartition(".")
        return tuple(getattr(importlib.import_module(module), name))

    def describe(self) -> str:
        """The rule in words, e.g. "in (0, 2]" or "> 0"."""
        low = (
            f"({self.gt:g}"
            if self.gt is not None
            else (f"[{self.ge:g}" if self.ge is not None else None)
        )
        high = (
            f"{self.lt:g})"
            if self.lt is not None
            else (f"{self.le:g}]" if self.le is not None else None)
        )
        if low and high:
            return f"in {low}, {high}"
        if low:
            return f"{'>' if self.gt is not None else '>='} {low[1:]}"
        if high:
            return f"{'<' if self.lt is not None else '<='} {high[:-1]}"
        return "finite"

    def check_number(self, key: str, value: float) -> None:
        """Raise unless value is finite and within the bounds."""
        ok = math.isfinite(value)
        ok = ok and (self.gt is None or value > self.gt) and (self.ge is None or value >= self.ge)
        ok = ok and (self.lt is None or value < self.lt) and (self.le is None or value <= self.le)
        if not ok:
            hint = f" ({self.hint})" if self.hint else ""
            rule = "" if self.describe() == "finite" else f" {self.describe()}"
            raise ConfigError(key, f"must be a finite number{rule}{hint}, got {value}")


def allowed(**rule: Any) -> dict[str, Allowed]:
    """Field metadata declaring what the field allows (the keyword arguments of ``Allowed``)."""
    if "choices" in rule:
        rule["choices"] = tuple(rule["choices"])
    return {KEY: Allowed(**rule)}


ANY = Allowed()


def check_value(key: str, value: object, hint: Any, rule: Allowed) -> None:
    """Check one value against its type hint and rule; recurse into lists, dicts, dataclasses.

    Raises:
        ConfigError: Naming the key (an element as ``key[i]``) and what is allowed.
    """
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin in (types.UnionType, typing.Union) and type(None) in args:  # X | None
        if value is not None:
            (inner,) = (a for a in args if a is not type(None))
            check_value(key, value, inner, rule)
    elif dataclasses.is_dataclass(hint):
        check_fields(value, key)
    elif hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(key, f"must be true or false, got {value!r}")
    elif hint in (int, float):
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(key, f"must be a number, got {value!r}")
        rule.check_number(key, float(value))
    elif hint is str:
        if not isinstance(value, str):
            raise ConfigError(key, f"must be a name, got {value!r}")
        names = rule.names()
        if names is not None and value not in names:
            raise ConfigError(key, f"unknown name '{value}'; choose one of: {', '.join(names)}")
    elif origin is list:
        if not isinstance(value, list | tuple):
            raise ConfigError(key, f"must be a list, got {value!r}")
        if rule.length is not None and len(value) != rule.length:
            raise ConfigError(key, f"must have {rule.length} elements, got {list(value)}")
        for i, item in enumerate(value):
            check_value(f"{key}[{i}]", item, args[0], dataclasses.replace(rule, length=None))
    elif origin is dict:
        for name, item in value.items():  # type: ignore[attr-defined]
            check_value(f"{key}.{name}", item, args[1], rule)


def check_fields(obj: object, prefix: str = "") -> None:
    """Check every field of a configuration dataclass against its type and what it allows.

    Args:
        obj: A dataclass instance (nested dataclasses are checked too).
        prefix: Its dotted key (``balance.cmp``); empty at the top.

    Raises:
        ConfigError: The first value its field does not allow, naming its key.
    """
    hints = typing.get_type_hints(type(obj))
    for f in dataclasses.fields(obj):  # type: ignore[arg-type]
        key = f"{prefix}.{f.name}" if prefix else f.name
        check_value(key, getattr(obj, f.name), hints[f.name], f.metadata.get(KEY, ANY))


def _type_name(hint: Any) -> str:
    """A type hint as the configuration's reader would write it (``list[float]``)."""
    if typing.get_origin(hint) is None and isinstance(hint, type):
        return hint.__name__
    return str(hint).replace("typing.", "").replace("NoneType", "None")


def _rule_text(hint: Any, rule: Allowed) -> str:
    """What a field allows, in words ("in (0.25, 2]", "one of a, b", "each >= 0; 3 elements")."""
    name = _type_name(hint)
    if hint is bool:
        return "true or false"
    words = []
    names = rule.names()
    if names is not None:
        words.append(f"one of {', '.join(names)}")
    elif "float" in name or "int" in name:
        each = "each " if typing.get_origin(hint) in (list, dict) else ""
        words.append(each + rule.describe())
    if rule.length is not None:
        words.append(f"{rule.length} elements")
    text = "; ".join(words)
    return f"{text} ({rule.hint})" if rule.hint else text


def field_rules(obj: object, prefix: str = "") -> list[tuple[str, str, object, str]]:
    """(dotted key, type, value, what it allows) of every leaf field of a configuration.

    Args:
        obj: A configuration dataclass instance.
        prefix: Its dotted key; empty at the top.
    """
    rows: list[tuple[str, str, object, str]] = []
    hints = typing.get_type_hints(type(obj))
    for f in dataclasses.fields(obj):  # type: ignore[arg-type]
        key = f"{prefix}.{f.name}" if prefix else f.name
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            rows += field_rules(value, key)
        else:
            hint = hints[f.name]
            rows.append((key, _type_name(hint), value, _rule_text(hint, f.metadata.get(KEY, ANY))))
    return rows
