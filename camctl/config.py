"""Compose ``conf/`` with Hydra's compose API into typed, frozen, validated dataclasses.

The schema is ``camctl.schema``; the values live in ``conf/``. Every error a user can make on
the command line (an unknown key, an unknown group option, a wrong type, a value out of range)
becomes one ``ConfigError`` naming the key and what is allowed.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import importlib.resources
import types
import typing
from pathlib import Path
from typing import Any

from hydra import compose, initialize_config_dir
from hydra.core.config_store import ConfigStore
from hydra.core.global_hydra import GlobalHydra
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.types import Override
from hydra.errors import (
    ConfigCompositionException,
    HydraException,
    MissingConfigException,
    OverrideParseException,
)
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import ConfigAttributeError, ConfigKeyError, OmegaConfBaseException

from camctl.cam.params import soft_limits_rad
from camctl.errors import ConfigError
from camctl.push.params import check_push
from camctl.schema import (
    CamctlConfig,
    ControllerConfig,
    PushConfig,
    RobotConfig,
    SimConfig,
    SweepConfig,
)
from camctl.sweep.scheduler import check_scheduler
from camctl.validation import ANY, KEY, check_fields, check_value

__all__ = [
    "CONF_DIR",
    "GROUPS",
    "CamctlConfig",
    "ControllerConfig",
    "PushConfig",
    "RobotConfig",
    "SimConfig",
    "SweepConfig",
    "compose_config",
    "group_options",
    "load_config",
    "to_yaml",
    "validate",
]

CONF_DIR = Path(str(importlib.resources.files("camctl") / "conf"))
"""The configuration's groups, ``camctl/conf/``: package data, there in a wheel's install too."""
GROUPS = (
    "robot",
    "sim",
    "push",
    "controller",
    "gains",
    "walking",
    "balance",
    "solver",
    "sweep",
)
"""Config groups: each is a folder of ``conf/`` whose files are the group's options."""


def _writable_schema() -> DictConfig:
    """The schema as an OmegaConf node that Hydra can merge into.

    OmegaConf marks every node of a frozen dataclass read-only; Hydra must merge the YAML files
    and overrides into it first, so the flags are cleared here. ``OmegaConf.to_object`` still
    builds the frozen dataclasses at the end.
    """
    node = OmegaConf.structured(CamctlConfig)

    def clear(n: Any) -> None:
        OmegaConf.set_readonly(n, None)
        keys = list(n.keys()) if OmegaConf.is_dict(n) else range(len(n))
        for key in keys:
            if not OmegaConf.is_missing(n, key) and OmegaConf.is_config(child := n[key]):
                clear(child)

    clear(node)
    return node


ConfigStore.instance().store(name="camctl_schema", node=_writable_schema())


@functools.cache
def group_options(group: str) -> tuple[str, ...]:
    """The option names of a config group (its YAML files without the suffix)."""
    return tuple(sorted(p.stem for p in (CONF_DIR / group).glob("*.yaml")))


def _schema_type(key: str) -> Any:
    """The schema's type hint of a dotted key (the schema itself for ""), or None if no field."""
    hint: Any = CamctlConfig
    for part in [p for p in key.split(".") if p]:
        if not dataclasses.is_dataclass(hint):
            return None
        hint = typing.get_type_hints(hint).get(part)
        if hint is None:
            return None
    return hint


def _schema_keys(path: str) -> list[str] | None:
    """Field names of the schema node at a dotted path, or None if it is not a dataclass."""
    node = _schema_type(path)
    return [f.name for f in dataclasses.fields(node)] if dataclasses.is_dataclass(node) else None


def _translate(exc: Exception) -> ConfigError:
    """One clear ``ConfigError`` for a Hydra / OmegaConf composition error."""
    if isinstance(exc, MissingConfigException):
        group, _, option = (exc.missing_cfg_file or "").partition("/")
        if option:
            return ConfigError(
                group,
                f"unknown option '{option}'; choose one of: {', '.join(group_options(group))}",
            )
        return ConfigError("config", str(exc).splitlines()[0])
    if isinstance(exc, OverrideParseException):
        return ConfigError("overrides", str(exc).splitlines()[0])
    cause = exc.__cause__ if exc.__cause__ is not None else exc
    if isinstance(cause, OmegaConfBaseException):
        key = getattr(cause, "full_key", None) or "config"
        first = str(cause).splitlines()[0]
        if isinstance(cause, ConfigAttributeError | ConfigKeyError):  # an unknown key
            parent = key.rpartition(".")[0]
            allowed = _schema_keys(parent)
            listing = (
                f"; allowed keys{' in ' + parent if parent else ''}: {', '.join(allowed)}"
                if allowed
                else ""
            )
            return ConfigError(key, f"unknown key{listing}")
        return ConfigError(key, first)
    return ConfigError("config", str(exc).splitlines()[0])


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
    if _schema_type(key) is bool and not isinstance(value, bool):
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


def hydra_compose(overrides: tuple[str, ...] = ()) -> DictConfig:
    """Compose ``conf/config.yaml`` with every override through Hydra's compose API (0.3-2 s).

    The plain formulation ``compose_config`` caches; a test holds the two equal.

    Raises:
        ConfigError: An unknown key or group option, a wrong type or a malformed override.
    """
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            return compose(config_name="config", overrides=list(overrides))
    except (ConfigCompositionException, MissingConfigException, OverrideParseException) as exc:
        raise _translate(exc) from exc
    except OmegaConfBaseException as exc:
        raise _translate(exc) from exc
    finally:
        GlobalHydra.instance().clear()


@functools.lru_cache(maxsize=32)
def _composed_groups(group_overrides: tuple[str, ...]) -> DictConfig:
    """``hydra_compose`` of the group choices alone, once per process and set of choices."""
    return hydra_compose(group_overrides)


def compose_config(overrides: list[str] | tuple[str, ...] = ()) -> DictConfig:
    """Compose ``conf/config.yaml`` with Hydra overrides, without validating ranges.

    Hydra composes the group choices (``push=none``) once per process (``_composed_groups``);
    the values (``push.force_n=350``) are then merged into a copy of that as Hydra merges them
    (``OmegaConf.update`` with ``merge=True``, in order, into the struct-mode config), so the
    result equals ``hydra_compose`` of all the overrides, in milliseconds.

    Raises:
        ConfigError: An unknown key or group option, a wrong type or a malformed override.
    """
    parsed = parse_overrides(overrides)
    groups = tuple(o.input_line for o in parsed if o.key_or_group in GROUPS)
    cfg = copy.deepcopy(_composed_groups(groups))
    for override in parsed:
        if override.key_or_group not in GROUPS:
            try:
                OmegaConf.update(cfg, override.key_or_group, override.value(), merge=True)
            except OmegaConfBaseException as exc:
                raise _translate(exc) from exc
    return cfg


def _require(ok: bool, key: str, message: str) -> None:
    if not ok:
        raise ConfigError(key, message)


def validate(cfg: CamctlConfig) -> CamctlConfig:
    """Check every value against its field's rule, then the relations between values.

    Returns:
        The same configuration.

    Raises:
        ConfigError: The first value that is not allowed, naming the key and what is allowed.
    """
    check_fields(cfg)
    _check_sim(cfg)
    check_push(cfg.push, cfg.sim.dt_s, cfg.sim.duration_s, cfg.walking)
    _check_controller(cfg)
    w = cfg.walking
    _require(
        w.step_s > w.dsp_start_s + w.dsp_end_s,
        "walking.step_s",
        f"must exceed dsp_start_s + dsp_end_s, got {w.step_s} <= {w.dsp_start_s + w.dsp_end_s}",
    )
    cmp = cfg.balance.cmp
    _require(
        cmp.foot_toe_m + cmp.foot_heel_m > 0.0, "balance.cmp.foot_toe_m", "the sole has no length"
    )
    sw = cfg.sweep
    _check_search_key(cfg)
    _require(sw.lo < sw.hi, "sweep.lo", f"must be below sweep.hi, got {sw.lo} >= {sw.hi}")
    check_scheduler(sw.executor, sw.scheduler)
    check_grid_size(sw.axes, "sweep.axes")
    return cfg


MAX_CELLS = 1000
"""The most cells a sweep's grid may have (at some 14 trials a cell, 1000 cells is weeks)."""


def check_grid_size(axes: dict[str, list[Any]], key: str) -> None:
    """Every axis lists a value, and the grid (their product) has at most ``MAX_CELLS`` cells.

    Args:
        axes: Config key -> its values.
        key: What the axes were given as (``sweep.axes``, ``--axis``), for the message.

    Raises:
        ConfigError: An empty axis, or too many cells.
    """
    cells = 1
    for name, values in axes.items():
        _require(len(values) > 0, f"{key}.{name}", "must list at least one value")
        cells *= len(values)
    _require(
        cells <= MAX_CELLS,
        key,
        f"the grid has {cells} cells; at most {MAX_CELLS} per sweep (split the study)",
    )


def _is_optional(hint: Any) -> bool:
    """Whether a type hint is ``X | None``."""
    return typing.get_origin(hint) in (types.UnionType, typing.Union) and type(None) in (
        typing.get_args(hint)
    )


def numeric_keys(cls: type = CamctlConfig, prefix: str = "") -> tuple[str, ...]:
    """Every dotted key of a number (int or float, or either or None) in the schema."""
    keys: list[str] = []
    for name, hint in typing.get_type_hints(cls).items():
        options = set(typing.get_args(hint)) - {type(None)} if _is_optional(hint) else {hint}
        if dataclasses.is_dataclass(hint):
            keys += numeric_keys(hint, f"{prefix}{name}.")  # type: ignore[arg-type]
        elif options in ({int}, {float}):
            keys.append(f"{prefix}{name}")
    return tuple(keys)


def _check_search_key(cfg: CamctlConfig) -> None:
    """sweep.key names a number of the config; only a push's may branch from one walk."""
    key = cfg.sweep.key
    _require(
        key in numeric_keys(),
        "sweep.key",
        f"'{key}' is not a number of the configuration; e.g. push.force_n or push.impulse_ns",
    )
    _require(
        not cfg.sweep.branch or key.startswith("push."),
        "sweep.branch",
        f"a branch may change only the push, and sweep.key={key} is not a push value; "
        "set sweep.branch=false",
    )


def with_value(cfg: CamctlConfig, key: str, value: float) -> CamctlConfig:
    """The configuration with one dotted key set to a number, validated.

    Raises:
        ConfigError: The key is not a number of the configuration, or the value not allowed.
    """
    if key not in numeric_keys():
        raise ConfigError(key, "not a number of the configuration")

    def replaced(obj: Any, path: list[str]) -> Any:
        if len(path) == 1:
            return dataclasses.replace(obj, **{path[0]: value})
        return dataclasses.replace(obj, **{path[0]: replaced(getattr(obj, path[0]), path[1:])})

    return validate(replaced(cfg, key.split(".")))


def _check_sim(cfg: CamctlConfig) -> None:
    """The trial must log at least two rows (snapshot times past its end are not reached)."""
    s = cfg.sim
    ticks = s.duration_s / s.dt_s
    _require(
        ticks >= 2 * s.log_every,
        "sim.duration_s",
        f"must last at least two logged rows (2 x sim.log_every x sim.dt_s = "
        f"{2 * s.log_every * s.dt_s:g} s), got {s.duration_s}",
    )


def _check_controller(cfg: CamctlConfig) -> None:
    """An installed QP backend, sound CAM soft ranges and tolerance."""
    from camctl.hqp.stack import INSTALLED

    _require(
        cfg.solver.name in INSTALLED,
        "solver.name",
        f"QP solver '{cfg.solver.name}' is not installed; available: {', '.join(INSTALLED)}",
    )
    cam = cfg.controller.cam
    soft_limits_rad(cam)
    _require(
        cam.eps_h_min_nms < cam.eps_h_max_nms,
        "controller.cam.eps_h_min_nms",
        f"must be below eps_h_max_nms, got {cam.eps_h_min_nms} >= {cam.eps_h_max_nms}",
    )


def load_config(overrides: list[str] | tuple[str, ...] = ()) -> CamctlConfig:
    """Compose, convert to dataclasses and validate.

    Raises:
        ConfigError: Anything wrong in the configuration.
    """
    composed = compose_config(overrides)
    try:
        cfg = OmegaConf.to_object(composed)
    except OmegaConfBaseException as exc:
        raise _translate(exc) from exc
    if not isinstance(cfg, CamctlConfig):
        raise ConfigError("config", "conf/config.yaml does not compose into the camctl schema")
    return validate(cfg)


def to_yaml(cfg: CamctlConfig) -> str:
    """The resolved configuration as YAML."""
    return OmegaConf.to_yaml(OmegaConf.structured(cfg))
