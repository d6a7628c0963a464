"""Compose ``conf/`` with Hydra's compose API into typed, frozen, validated dataclasses.

The schema lives here; the values live in ``conf/``. Every error a user can make on the command
line (an unknown key, an unknown group option, a wrong type, a value out of range) becomes one
``ConfigError`` naming the key and what is allowed.
"""

from __future__ import annotations

import dataclasses
import math
import re
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hydra import compose, initialize_config_dir
from hydra.core.config_store import ConfigStore
from hydra.core.global_hydra import GlobalHydra
from hydra.errors import ConfigCompositionException, MissingConfigException, OverrideParseException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from camctl.balance.cmp import CmpParams
from camctl.balance.zmp_control import ZmpParams
from camctl.cam.params import CamParams
from camctl.errors import ConfigError
from camctl.robot.model import ACTUATOR_SETS
from camctl.walking.pattern import WalkingParams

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


@dataclass(frozen=True, slots=True)
class RobotConfig:
    """Which robot model and how it is modified at load time."""

    model: str = "tocabi"
    foot_scale: float = 1.0
    actuators: str = "paper_era"
    keyframe: str = "front"


@dataclass(frozen=True, slots=True)
class FallConfig:
    """Fall-detection thresholds; a fall ends the trial."""

    min_pelvis_height_m: float = 0.55
    max_trunk_tilt_deg: float = 45.0
    non_sole_contact: bool = True


@dataclass(frozen=True, slots=True)
class SimConfig:
    """Simulation rate, length and logging.

    Attributes:
        dt_s: Physics and control tick (s).
        duration_s: Trial length (s).
        log_every: Ticks between time-series rows.
        snapshot_times_s: Times (s) at which the full MuJoCo qpos is saved (snapshots.csv),
            for the report's snapshot strip.
        fall: Fall-detection thresholds.
    """

    dt_s: float = 0.0005
    duration_s: float = 12.0
    log_every: int = 10
    snapshot_times_s: list[float] = field(default_factory=list)
    fall: FallConfig = field(default_factory=FallConfig)


@dataclass(frozen=True, slots=True)
class PushConfig:
    """A constant push at a body's CoM: ``force_n * direction``, direction normalised."""

    force_n: float = 350.0
    direction: list[float] = field(default_factory=lambda: [-1.0, 0.0, 0.0])
    start_s: float = 7.5
    duration_s: float = 0.1
    body: str = "base_link"


@dataclass(frozen=True, slots=True)
class ControllerConfig:
    """The controller under study.

    Attributes:
        name: One of ``CONTROLLERS``.
        gravity_compensation: Add contact-consistent gravity torques to the joint PD.
        upper_body_init_deg: Initial upper-body pose (deg) by joint name; other joints keep
            the keyframe. The authors' CAM initial pose.
        cam: Parameters of the CAM controllers (qp_cam, hqp_cam).
    """

    name: str = "stand"
    gravity_compensation: bool = True
    upper_body_init_deg: dict[str, float] = field(default_factory=dict)
    cam: CamParams = field(default_factory=CamParams)


@dataclass(frozen=True, slots=True)
class SolverConfig:
    """QP backend of the CAM controllers, by its qpsolvers name."""

    name: str = "daqp"


@dataclass(frozen=True, slots=True)
class BalanceConfig:
    """CP feedback, Algorithm 1 (``cmp``), ZMP control (``zmp``) and the pelvis target.

    Attributes:
        cp_gain_x: CP feedback gain (1 - k_p / omega) in x.
        cp_gain_y: The same in y.
        cp_velocity_cutoff_hz: Low-pass of the CoM velocity in the measured CP.
        com_feedback_gain: Pelvis target = measured pelvis + gain (c_ref - shift - c).
        pelvis_height_m: Pelvis height above the support ankle.
        pelvis_pitch_gain_per_s: IMU pitch feedback of the pelvis target.
        leg_blend_s: Blend of the leg targets from the initial joints to the IK.
        support_switch_blend_s: Blend of the support-frame offset at a stance change.
        thigh_m: Hip-to-knee length of the leg IK.
        shank_m: Knee-to-ankle length of the leg IK.
        cmp: Algorithm 1 parameters.
        zmp: ZMP-controller parameters.
    """

    cp_gain_x: float = 1.4
    cp_gain_y: float = 1.3
    cp_velocity_cutoff_hz: float = 6.0
    com_feedback_gain: float = 0.7
    pelvis_height_m: float = 0.77172
    pelvis_pitch_gain_per_s: float = 1.5
    leg_blend_s: float = 1.0
    support_switch_blend_s: float = 0.05
    thigh_m: float = 0.35
    shank_m: float = 0.35
    cmp: CmpParams = field(default_factory=CmpParams)
    zmp: ZmpParams = field(default_factory=ZmpParams)


@dataclass(frozen=True, slots=True)
class GainsConfig:
    """Joint PD gains: joint name -> [kp N m/rad, kd N m s/rad]."""

    joints: dict[str, list[float]] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class SweepConfig:
    """A max-force sweep over a grid of config values (``camctl sweep``).

    Attributes:
        axes: Config key -> the values it takes; the grid is their product.
        lo_n: A force every cell should survive (N); checked first.
        hi_n: A force every cell should fall under (N); checked first.
        resolution_n: Resolution of the max force (N).
        neighbourhood_n: Offsets (N) re-checked below and above the threshold.
        branch: Simulate each cell's walk up to the push once and branch every force from it.
        jobs: Local worker processes (0: one per core).
        executor: ``local`` or ``dask``.
        scheduler: Dask scheduler address; empty starts a LocalCluster.
        retries: Dask retries of a trial whose worker died.
    """

    axes: dict[str, list[Any]] = field(default_factory=dict)
    lo_n: float = 150.0
    hi_n: float = 600.0
    resolution_n: float = 1.0
    neighbourhood_n: list[float] = field(default_factory=lambda: [5.0, 10.0])
    branch: bool = True
    jobs: int = 0
    executor: str = "local"
    scheduler: str = ""
    retries: int = 1


@dataclass(frozen=True, slots=True)
class CamctlConfig:
    """The whole configuration of one trial."""

    robot: RobotConfig = field(default_factory=RobotConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    push: PushConfig = field(default_factory=PushConfig)
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    gains: GainsConfig = field(default_factory=GainsConfig)
    walking: WalkingParams = field(default_factory=WalkingParams)
    balance: BalanceConfig = field(default_factory=BalanceConfig)
    solver: SolverConfig = field(default_factory=SolverConfig)
    sweep: SweepConfig = field(default_factory=SweepConfig)


CONTROLLERS = ("stand", "zmp_only", "qp_cam", "hqp_cam")
"""Controller names ``controller.name`` accepts."""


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
