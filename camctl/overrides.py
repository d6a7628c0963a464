"""Command-line overrides: parsed by Hydra's parser, refused early, before Hydra composes.

The config groups (``camctl/conf/``), their options, and the checks of ``key=value`` and
``group=option`` overrides that need no composition: malformed, unknown, repeated, too many or
too long, a value its field does not allow. ``camctl.config`` composes what passes.
"""

from __future__ import annotations

import dataclasses
import functools
import importlib.resources
import typing
from pathlib import Path
from typing import Any

from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.types import Override
from hydra.errors import HydraException

from camctl.errors import ConfigError
from camctl.schema import CamctlConfig
from camctl.validation import ANY, KEY, check_value

CONF_DIR = Path(str(importlib.resources.files("camctl") / "conf"))
"""The configuration's groups, ``camctl/conf/``: package data, there in a wheel's install too."""
GROUPS = (
    "robot",
    "sim",
    "sensing",
    "push",
    "controller",
    "gains",
    "walking",
    "balance",
    "solver",
    "sweep",
)
"""Config groups: each is a folder of ``conf/`` whose files are the group's options."""


@functools.cache
def group_options(group: str) -> tuple[str, ...]:
    """The option names of a config group (its YAML files without the suffix)."""
    return tuple(sorted(p.stem for p in (CONF_DIR / group).glob("*.yaml")))


def schema_type(key: str) -> Any:
    """The schema's type hint of a dotted key (the schema itself for ""), or None if no field."""
    hint: Any = CamctlConfig
    for part in [p for p in key.split(".") if p]:
        if not dataclasses.is_dataclass(hint):
            return None
        hint = typing.get_type_hints(hint).get(part)
        if hint is None:
            return None
    return hint


TOP_KEYS = tuple(f.name for f in dataclasses.fields(CamctlConfig))
"""The top-level keys (and config groups) of the configuration."""


def parse_overrides(overrides: list[str] | tuple[str, ...]) -> list[Override]:
    """Parse the overrides with Hydra's parser and refuse what composition would get wrong.

    Refused: a malformed override, adding or deleting keys, a sweep (``key=a,b``) or a package
    (``group@pkg=x``), an unknown top-level key, a group set to anything but one of its options
    (``push=null``, ``push=../push/none``), and a bool key set to anything but true or false
    (OmegaConf reads 2 as true). A key given twice
    is allowed here (camctl layers a sweep cell's overrides on the base ones); the command
    line refuses it (``reject_repeats``).

    Raises:
        ConfigError: Naming the override and what is allowed.
    """
    if len(overrides) > MAX_OVERRIDES:
        raise ConfigError(
            "overrides", f"{len(overrides)} given; at most {MAX_OVERRIDES}, one per key"
        )
    parsed = []
    for text in overrides:
        if "=" not in text or text.startswith("="):
            shown = text if text else "''"
            raise ConfigError("overrides", f"{shown} is not key=value, e.g. push.force_n=350")
        if len(text) > MAX_OVERRIDE_CHARS:
            raise ConfigError(
                text.split("=", 1)[0][:60],
                f"the override is {len(text)} characters long; at most {MAX_OVERRIDE_CHARS}",
            )
        try:
            override = _parse_override(text)
        except (HydraException, ValueError) as exc:
            reason = "".join(c if c.isprintable() else "?" for c in str(exc).splitlines()[0])
            raise ConfigError(
                text.split("=", 1)[0] or "overrides",
                f"cannot read the value of {text[:60]!r} ({reason[:80]}); values are numbers, "
                "true / false, names, or [lists] of them",
            ) from None
        _check_override(override)
        parsed.append(override)
    return parsed


MAX_OVERRIDES = 1000
"""More overrides than this repeat a key: the configuration has fewer (refused unparsed)."""
MAX_OVERRIDE_CHARS = 4096
"""The longest override read (Hydra's parser takes about 1 ms per list element)."""


@functools.lru_cache(maxsize=4096)
def _parse_override(text: str) -> Override:
    """One override parsed by Hydra's parser, once per text and process."""
    return _override_parser().parse_override(text)


_override_parser = functools.cache(OverridesParser.create)
"""Hydra's override parser, built once."""


def _check_override(override: Override) -> None:
    """Refuse what ``parse_overrides`` lists as refused, naming the key.

    Raises:
        ConfigError: Naming the key and what is allowed.
    """
    key = override.key_or_group
    if override.is_add() or override.is_delete() or override.is_force_add():
        raise ConfigError(key, "adding or deleting keys is not allowed; set an existing key")
    if override.is_sweep_override():
        raise ConfigError(
            key,
            f"{override.input_line!r} lists several values; a list is [a,b], a sweep's axis "
            "is camctl sweep --axis KEY=a,b",
        )
    if override.package is not None:
        raise ConfigError(key, "a package (@) is not allowed; choose a group option: group=option")
    if key.split(".")[0] not in TOP_KEYS:
        raise ConfigError(key, f"unknown key; top-level keys: {', '.join(TOP_KEYS)}")
    value = override.value()
    if key in GROUPS and (not isinstance(value, str) or value not in group_options(key)):
        raise ConfigError(
            key, f"unknown option {value!r}; choose one of: {', '.join(group_options(key))}"
        )
    if schema_type(key) is bool and not isinstance(value, bool):
        raise ConfigError(key, f"must be true or false, got {value!r}")
    if key not in GROUPS:
        _check_early(key, value)


def _check_early(key: str, value: object) -> None:
    """Refuse an unknown key, or a value its field does not allow, before Hydra composes.

    A refused override so costs no composition (the first one in a process takes about 0.4 s).
    A key inside a dict field (``gains.joints.<joint>``), an interpolation and a value
    assigned to a whole section are left to the checks after composition, which see them all.

    Raises:
        ConfigError: The key is no field of the schema (listing its parent's keys), or the
            value breaks the field's rule.
    """
    node: Any = CamctlConfig
    parts = key.split(".")
    for i, part in enumerate(parts):
        if not dataclasses.is_dataclass(node):
            return  # inside a dict or list field
        fields = {f.name: f for f in dataclasses.fields(node)}
        if part not in fields:
            parent = ".".join(parts[:i])
            where = f" in {parent}" if parent else ""
            raise ConfigError(key, f"unknown key; allowed keys{where}: {', '.join(fields)}")
        rule = fields[part].metadata.get(KEY, ANY)
        node = typing.get_type_hints(node)[part]
    if _as_composed(value, node):
        check_value(key, value, node, rule)


def _as_composed(value: object, hint: Any) -> bool:
    """Whether OmegaConf would keep the value as it is in a field of this type.

    Only such values are checked before composition, so that the early check refuses exactly
    what the check after it would; a value OmegaConf converts ('350' to 350.0, True to 'True')
    or refuses with its own message is left to composition.
    """
    number = (int, float) if hint is float else (int,) if hint is int else ()
    if number:
        return isinstance(value, number) and not isinstance(value, bool)
    if hint is str:
        return isinstance(value, str) and "${" not in value
    if typing.get_origin(hint) is list and typing.get_args(hint)[0] in (float, int):
        return isinstance(value, list) and all(
            _as_composed(v, typing.get_args(hint)[0]) for v in value
        )
    return False


def reject_repeats(overrides: list[str] | tuple[str, ...]) -> None:
    """Refuse a key or group given twice on the command line (the last would silently win).

    Raises:
        ConfigError: Naming the repeated key.
    """
    seen: set[str] = set()
    for text in overrides:  # a repeat is refused before thousands of overrides are parsed
        key = text.partition("=")[0].strip()
        if key in seen:
            raise ConfigError(key, "given twice; give each key or group once")
        seen.add(key)
    seen.clear()
    for override in parse_overrides(overrides):
        key = override.key_or_group
        if key in seen:
            raise ConfigError(key, "given twice; give each key or group once")
        seen.add(key)
