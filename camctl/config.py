"""Compose ``conf/`` with Hydra's compose API into typed, frozen, validated dataclasses.

The schema is ``camctl.schema``; the values live in ``conf/``. Every error a user can make on
the command line (an unknown key, an unknown group option, a wrong type, a value out of range)
becomes one ``ConfigError`` naming the key and what is allowed.
"""

from __future__ import annotations

import dataclasses
import math
import re
import typing
from pathlib import Path
from typing import Any

from hydra import compose, initialize_config_dir
from hydra.core.config_store import ConfigStore
from hydra.core.global_hydra import GlobalHydra
from hydra.errors import ConfigCompositionException, MissingConfigException, OverrideParseException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from camctl.balance.cmp import DAMPING_LIMITS, DAMPING_LIMITS_Y
from camctl.balance.zmp_control import MOMENT_POINTS
from camctl.cam.a_cam import A_CAM_FORMS
from camctl.cam.params import soft_limits_rad
from camctl.errors import ConfigError
from camctl.robot.model import ACTUATOR_SETS, INERTIAL_SETS
from camctl.schema import (
    CONTROLLERS,
    CamctlConfig,
    ControllerConfig,
    PushConfig,
    RobotConfig,
    SimConfig,
    SweepConfig,
)

__all__ = [
    "CONF_DIR",
    "CONTROLLERS",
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

CONF_DIR = Path(__file__).resolve().parents[1] / "conf"
"""The ``conf/`` folder of the project."""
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
        n._set_flag("readonly", None)
        if OmegaConf.is_dict(n):
            for key in n.keys():
                clear(n._get_node(key))
        elif OmegaConf.is_list(n):
            for i in range(len(n)):
                clear(n._get_node(i))

    clear(node)
    return node


ConfigStore.instance().store(name="camctl_schema", node=_writable_schema())


def group_options(group: str) -> list[str]:
    """The option names of a config group (its YAML files without the suffix)."""
    return sorted(p.stem for p in (CONF_DIR / group).glob("*.yaml"))


def _schema_keys(path: str) -> list[str] | None:
    """Field names of the schema node at a dotted path, or None if it is not a dataclass."""
    cls: Any = CamctlConfig
    for part in [p for p in path.split(".") if p]:
        hints = typing.get_type_hints(cls)
        if part not in hints or not dataclasses.is_dataclass(hints[part]):
            return None
        cls = hints[part]
    return [f.name for f in dataclasses.fields(cls)]


def _translate(exc: Exception) -> ConfigError:
    """One clear ``ConfigError`` for a Hydra / OmegaConf composition error."""
    if isinstance(exc, MissingConfigException):
        match = re.search(r"Could not find '([^/']+)/([^']+)'", str(exc))
        if match:
            group, option = match.groups()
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
        if re.match(r"Key '[^']+' (is )?not in", first):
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


def compose_config(overrides: list[str] | tuple[str, ...] = ()) -> DictConfig:
    """Compose ``conf/config.yaml`` with Hydra overrides, without validating ranges.

    Raises:
        ConfigError: An unknown key or group option, a wrong type or a malformed override.
    """
    for override in overrides:
        key = override.split("=", 1)[0].lstrip("+~")
        if "=" not in override:
            raise ConfigError(override, "an override is key=value, e.g. push.force_n=350")
        if key.startswith("+") or override.startswith(("+", "~")):
            raise ConfigError(key, "adding or deleting keys is not allowed; set an existing key")
        top = key.split(".")[0]
        if top not in {f.name for f in dataclasses.fields(CamctlConfig)}:
            allowed = ", ".join(f.name for f in dataclasses.fields(CamctlConfig))
            raise ConfigError(key, f"unknown key; top-level keys: {allowed}")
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


def _require(ok: bool, key: str, message: str) -> None:
    if not ok:
        raise ConfigError(key, message)


def validate(cfg: CamctlConfig) -> CamctlConfig:
    """Check every value's range and the relations between values.

    Returns:
        The same configuration.

    Raises:
        ConfigError: The first value that is out of range, naming the key and what is allowed.
    """
    r, s, p = cfg.robot, cfg.sim, cfg.push
    _require(
        r.foot_scale > 0.0 and math.isfinite(r.foot_scale),
        "robot.foot_scale",
        f"must be > 0 (the paper's study: 1.0, 0.85, 0.7), got {r.foot_scale}",
    )
    _require(
        r.actuators in ACTUATOR_SETS,
        "robot.actuators",
        f"unknown actuator set '{r.actuators}'; choose one of: {', '.join(ACTUATOR_SETS)}",
    )
    _require(
        r.inertials in INERTIAL_SETS,
        "robot.inertials",
        f"unknown inertial set '{r.inertials}'; choose one of: {', '.join(INERTIAL_SETS)}",
    )
    _require(s.dt_s > 0.0, "sim.dt_s", f"must be > 0, got {s.dt_s}")
    _require(s.duration_s > 0.0, "sim.duration_s", f"must be > 0, got {s.duration_s}")
    _require(s.log_every >= 1, "sim.log_every", f"must be an integer >= 1, got {s.log_every}")
    _require(
        s.fall.min_pelvis_height_m >= 0.0,
        "sim.fall.min_pelvis_height_m",
        f"must be >= 0, got {s.fall.min_pelvis_height_m}",
    )
    _require(
        0.0 < s.fall.max_trunk_tilt_deg <= 180.0,
        "sim.fall.max_trunk_tilt_deg",
        f"must be in (0, 180], got {s.fall.max_trunk_tilt_deg}",
    )
    _require(
        p.force_n >= 0.0 and math.isfinite(p.force_n),
        "push.force_n",
        f"must be >= 0 (set the sign with push.direction), got {p.force_n}",
    )
    _require(p.duration_s >= 0.0, "push.duration_s", f"must be >= 0, got {p.duration_s}")
    _require(p.start_s >= 0.0, "push.start_s", f"must be >= 0, got {p.start_s}")
    _require(
        len(p.direction) == 3,
        "push.direction",
        f"must have 3 components [x, y, z], got {list(p.direction)}",
    )
    _require(math.hypot(*p.direction) > 0.0, "push.direction", "must not be the zero vector")
    if p.force_n > 0.0 and p.duration_s > 0.0:
        _require(
            p.start_s < s.duration_s,
            "push.start_s",
            f"the push starts at {p.start_s} s, after the trial ends "
            f"(sim.duration_s={s.duration_s})",
        )
    _require(
        cfg.controller.name in CONTROLLERS,
        "controller.name",
        f"unknown controller '{cfg.controller.name}'; choose one of: {', '.join(CONTROLLERS)}",
    )
    soft_limits_rad(cfg.controller.cam)
    _require(
        cfg.controller.cam.a_cam in A_CAM_FORMS,
        "controller.cam.a_cam",
        f"unknown form '{cfg.controller.cam.a_cam}'; choose one of: {', '.join(A_CAM_FORMS)}",
    )
    import qpsolvers

    installed = sorted(qpsolvers.available_solvers)
    _require(
        cfg.solver.name in installed,
        "solver.name",
        f"QP solver '{cfg.solver.name}' is not installed; available: {', '.join(installed)}",
    )
    w = cfg.walking
    _require(w.n_steps >= 0, "walking.n_steps", f"must be >= 0, got {w.n_steps}")
    _require(
        w.step_s > w.dsp_start_s + w.dsp_end_s and min(w.dsp_start_s, w.dsp_end_s) >= 0,
        "walking.step_s",
        "must exceed dsp_start_s + dsp_end_s (both >= 0)",
    )
    for name in ("stand_s", "swing_height_m", "preview_com_height_m", "preview_horizon_s"):
        _require(
            getattr(w, name) > 0.0 or (name == "swing_height_m" and getattr(w, name) >= 0.0),
            f"walking.{name}",
            f"must be > 0, got {getattr(w, name)}",
        )
    c = cfg.balance.cmp
    _require(
        0.0 < c.margin_ratio <= 1.0,
        "balance.cmp.margin_ratio",
        f"must be in (0, 1], got {c.margin_ratio}",
    )
    for name in ("torque_cap_nm", "cam_cap_nms", "damping_gain_per_s"):
        _require(
            getattr(c, name) >= 0.0, f"balance.cmp.{name}", f"must be >= 0, got {getattr(c, name)}"
        )
    for key, form, allowed in (
        ("balance.cmp.damping_limit", c.damping_limit, DAMPING_LIMITS),
        ("balance.cmp.damping_limit_y", c.damping_limit_y, DAMPING_LIMITS_Y),
        (
            "balance.zmp.admittance_moment_point",
            cfg.balance.zmp.admittance_moment_point,
            MOMENT_POINTS,
        ),
    ):
        _require(
            form in allowed,
            key,
            f"unknown form '{form}'; choose one of: {', '.join(allowed)}",
        )
    _require(
        cfg.balance.cp_velocity_cutoff_hz > 0.0,
        "balance.cp_velocity_cutoff_hz",
        f"must be > 0, got {cfg.balance.cp_velocity_cutoff_hz}",
    )
    sw = cfg.sweep
    _require(
        0.0 <= sw.lo_n < sw.hi_n,
        "sweep.lo_n",
        f"must satisfy 0 <= lo_n < hi_n, got {sw.lo_n}, {sw.hi_n}",
    )
    _require(sw.resolution_n > 0.0, "sweep.resolution_n", f"must be > 0, got {sw.resolution_n}")
    _require(0.0 < sw.split < 1.0, "sweep.split", f"must be in (0, 1), got {sw.split}")
    _require(sw.jobs >= 0, "sweep.jobs", f"must be >= 0 (0 = one per core), got {sw.jobs}")
    _require(
        sw.executor in ("local", "dask"),
        "sweep.executor",
        f"unknown executor '{sw.executor}'; choose one of: local, dask",
    )
    for key, values in sw.axes.items():
        _require(len(values) > 0, f"sweep.axes.{key}", "must list at least one value")
    for joint, gains in cfg.gains.joints.items():
        _require(
            len(gains) == 2 and min(gains) >= 0.0,
            f"gains.joints.{joint}",
            f"must be [kp, kd] with both >= 0, got {list(gains)}",
        )
    return cfg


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
