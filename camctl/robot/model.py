"""Load the TOCABI model into MuJoCo and Pinocchio from one MJCF file.

Load-time edits (foot scale, actuator set, inertial set) go through ``mujoco.MjSpec``, so the
file on disk is never rewritten. Foot scale and actuators change collision geometry and actuation
only; an inertial set replaces whole body inertials, and the same replacement is made in the
Pinocchio model, so both always describe the same rigid bodies.
"""

from __future__ import annotations

import dataclasses
import importlib.resources
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import yaml

from camctl.errors import ConfigError, ModelError
from camctl.robot.joints import JointMap, build_joint_map
from camctl.robot.mismatch import InertiaEdits, apply_mismatch
from camctl.robot.params import RobotConfig
from camctl.robot.spec_inertia import set_spec_inertia, spec_inertia
from camctl.validation import check_fields

MODELS_DIR = Path(str(importlib.resources.files("camctl") / "models"))
"""One subfolder per robot model (``camctl/models/tocabi/tocabi.xml``): package data."""

SIDES = ("L", "R")


@dataclass(frozen=True, slots=True)
class Robot:
    """A loaded robot: the MuJoCo model, the Pinocchio model and every index looked up once.

    Attributes:
        mj_model: Compiled MuJoCo model (foot scale and actuator set applied).
        pin_model: Pinocchio model of the same rigid bodies.
        joints: Name-based joint index maps.
        foot_scale: Scale applied to both sole boxes (length, width, forward offset).
        mass_kg: Total mass.
        q_keyframe: MuJoCo ``qpos`` of the initial keyframe.
        pelvis_body: MuJoCo body id of the pelvis (``base_link``).
        floor_geom: MuJoCo geom id of the floor.
        sole_geoms: MuJoCo geom ids of the left and right sole boxes.
        sole_frames: Pinocchio frame ids of the left and right sole frames (below each ankle).
        sole_sites: MuJoCo site ids of the same sole frames.
        ft_sites: MuJoCo site ids of the left and right force/torque sensors.
        ft_force_adr: ``sensordata`` address of the left and right force sensors.
        ft_torque_adr: ``sensordata`` address of the left and right torque sensors.
        imu_site: MuJoCo site id of the pelvis IMU.
        torque_limit_nm: Actuator torque limit per actuated joint (actuator order).
        ankle_height_m: Height of the ankle joints above the sole plane.
        simulated_pin_model: The Pinocchio model of the robot MuJoCo simulates: ``pin_model``
            itself unless ``robot.mismatch`` changes a body's inertial.
    """

    mj_model: mujoco.MjModel
    pin_model: pin.Model
    joints: JointMap
    foot_scale: float
    mass_kg: float
    q_keyframe: np.ndarray
    pelvis_body: int
    floor_geom: int
    sole_geoms: tuple[int, int]
    sole_frames: tuple[int, int]
    sole_sites: tuple[int, int]
    ft_sites: tuple[int, int]
    ft_force_adr: tuple[int, int]
    ft_torque_adr: tuple[int, int]
    imu_site: int
    torque_limit_nm: np.ndarray
    ankle_height_m: float
    simulated_pin_model: pin.Model

    def simulated(self) -> Robot:
        """This robot as MuJoCo simulates it: the simulated robot's Pinocchio model and mass.

        What the exact state (judge, fall check, log) is computed with; the controller keeps
        the nominal ``self``.
        """
        if self.simulated_pin_model is self.pin_model:
            return self
        mass_kg = float(pin.computeTotalMass(self.simulated_pin_model))
        return dataclasses.replace(self, pin_model=self.simulated_pin_model, mass_kg=mass_kg)


def model_path(name: str) -> Path:
    """Path of the MJCF file of a model under ``camctl/models/``.

    Raises:
        ConfigError: No such model.
    """
    path = MODELS_DIR / name / f"{name}.xml"
    if not path.is_file():
        available = sorted(p.name for p in MODELS_DIR.iterdir() if (p / f"{p.name}.xml").is_file())
        raise ConfigError(
            "robot.model", f"unknown model '{name}'; choose one of: {', '.join(available)}"
        )
    return path


def _scale_soles(spec: mujoco.MjSpec, foot_scale: float) -> None:
    """Scale each sole box's length, width and forward offset; keep its thickness and height."""
    for side in SIDES:
        geom = spec.geom(f"{side}_Sole_Box")
        if geom is None:
            raise ModelError(f"the model has no geom '{side}_Sole_Box'")
        geom.size[0] *= foot_scale
        geom.size[1] *= foot_scale
        geom.pos[0] *= foot_scale


def _apply_actuator_set(spec: mujoco.MjSpec, path: Path, actuator_set: str) -> None:
    """Replace torque limits, damping and friction loss by a named actuator set."""
    if actuator_set == "paper_era":
        return
    table_path = path.parent / f"actuators_{actuator_set}.yaml"
    if not table_path.is_file():  # the name is checked by RobotConfig; the file by the model
        raise ConfigError("robot.actuators", f"the model has no {table_path.name}")
    table = yaml.safe_load(table_path.read_text())
    classes = table["classes"]
    for joint_name, entry in table["joints"].items():
        joint = spec.joint(joint_name)
        actuator = spec.actuator(joint_name.replace("_Joint", "_Motor"))
        if joint is None or actuator is None:
            raise ModelError(f"{table_path.name}: no joint or motor for '{joint_name}'")
        limit = float(entry["torque_limit_nm"])
        actuator.ctrlrange = np.array([-limit, limit])
        joint.damping = np.full_like(
            np.atleast_1d(joint.damping), classes[entry["class"]]["damping"]
        )
        joint.frictionloss = float(classes[entry["class"]]["frictionloss"])


def _inertial_table(path: Path, inertial_set: str) -> dict[str, dict[str, list[float] | float]]:
    """The bodies an inertial set replaces: name -> mass, pos, fullinertia (empty for paper_era)."""
    if inertial_set == "paper_era":
        return {}
    table_path = path.parent / f"inertials_{inertial_set}.yaml"
    if not table_path.is_file():  # the name is checked by RobotConfig; the file by the model
        raise ConfigError("robot.inertials", f"the model has no {table_path.name}")
    bodies: dict[str, dict[str, list[float] | float]] = yaml.safe_load(table_path.read_text())[
        "bodies"
    ]
    return bodies


def _pin_inertia(entry: dict[str, list[float] | float]) -> pin.Inertia:
    """A Pinocchio inertia from mass (kg), pos (m) and fullinertia about the CoM (kg m^2)."""
    xx, yy, zz, xy, xz, yz = entry["fullinertia"]  # type: ignore[misc]
    about_com = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    return pin.Inertia(float(entry["mass"]), np.array(entry["pos"], dtype=float), about_com)  # type: ignore[arg-type]


def _replace_inertials(
    spec: mujoco.MjSpec, pin_model: pin.Model, bodies: dict[str, dict[str, list[float] | float]]
) -> None:
    """Replace body inertials in the MuJoCo spec and, identically, in the Pinocchio model.

    Pinocchio keeps one inertia per joint, the sum of the bodies it moves: the old body's
    inertia is taken out and the new one added, both moved into the joint frame.
    """
    for name, entry in bodies.items():
        body = spec.body(name)
        if body is None or not pin_model.existBodyName(name):
            raise ModelError(f"inertials: the model has no body '{name}'")
        new = _pin_inertia(entry)
        _swap_pin_inertia(pin_model, name, spec_inertia(body), new)
        set_spec_inertia(body, new)


def _swap_pin_inertia(pin_model: pin.Model, name: str, old: pin.Inertia, new: pin.Inertia) -> None:
    """Replace a body's inertial (body frame) in the Pinocchio joint inertia that holds it."""
    frame = pin_model.frames[pin_model.getBodyId(name)]
    params = (
        pin_model.inertias[frame.parentJoint].toDynamicParameters()
        - frame.placement.act(old).toDynamicParameters()
        + frame.placement.act(new).toDynamicParameters()
    )
    pin_model.inertias[frame.parentJoint] = pin.Inertia.FromDynamicParameters(params)


def _simulated_pin_model(pin_model: pin.Model, edits: InertiaEdits) -> pin.Model:
    """The Pinocchio model of the simulated robot: the nominal one with the mismatch's bodies."""
    if not edits:
        return pin_model
    simulated = pin_model.copy()
    for name, (old, new) in edits.items():
        _swap_pin_inertia(simulated, name, old, new)
    return simulated


SceneEdit = Callable[[mujoco.MjSpec], None]
"""An addition to the MuJoCo scene beside the robot (a push rig); Pinocchio never sees it."""


def _build_models(
    path: Path, c: RobotConfig, scene: SceneEdit | None
) -> tuple[mujoco.MjModel, pin.Model, pin.Model, np.ndarray]:
    """The compiled MuJoCo model with the edits, the Pinocchio models, the nominal torque limits.

    Args:
        path: The MJCF file.
        c: ``robot.*``: the foot scale and actuator set (MuJoCo), the inertial set (both
            models), the mismatch (MuJoCo only, after the limits are read).
        scene: What else the scene holds, added after the robot (its qpos after the robot's).

    Returns:
        The MuJoCo model; the Pinocchio model (nominal: the controller's) and that of the
        simulated robot (the same object without an inertial mismatch); each actuator's
        nominal torque limit (N m, actuator order): what the controller's joint PD clips to.

    Raises:
        ConfigError: A mismatch that leaves MuJoCo a body it cannot simulate.
    """
    spec = mujoco.MjSpec.from_file(str(path))
    _scale_soles(spec, c.foot_scale)
    _apply_actuator_set(spec, path, c.actuators)
    pin_model = pin.buildModelFromMJCF(str(path))
    _replace_inertials(spec, pin_model, _inertial_table(path, c.inertials))
    limits_nm = np.array([float(a.ctrlrange[1]) for a in spec.actuators])
    simulated = _simulated_pin_model(pin_model, apply_mismatch(spec, c.mismatch))
    if scene is not None:
        scene(spec)
    try:
        mj_model = spec.compile()
    except ValueError as exc:  # MuJoCo's compiler: e.g. a mass or inertia below mjMINVAL
        raise ConfigError("robot.mismatch", f"MuJoCo cannot compile the model: {exc}") from exc
    return mj_model, pin_model, simulated, limits_nm


def _keyframe_id(mj_model: mujoco.MjModel, keyframe: str) -> int:
    """The MuJoCo id of a keyframe.

    Raises:
        ConfigError: No such keyframe.
    """
    key_id = mujoco.mj_name2id(mj_model, mujoco.mjtObj.mjOBJ_KEY, keyframe)
    if key_id < 0:
        keys = [mj_model.key(k).name for k in range(mj_model.nkey)]
        raise ConfigError(
            "robot.keyframe", f"unknown keyframe '{keyframe}'; choose one of: {', '.join(keys)}"
        )
    return key_id


def _mj_id(mj_model: mujoco.MjModel, kind: mujoco.mjtObj, name: str) -> int:
    """The MuJoCo id of a named object (body, geom, site, sensor).

    Raises:
        ModelError: No such object.
    """
    oid = mujoco.mj_name2id(mj_model, kind, name)
    if oid < 0:
        raise ModelError(f"the model has no {kind.name[6:].lower()} '{name}'")
    return int(oid)


def _sensor_adr(mj_model: mujoco.MjModel, name: str) -> int:
    """The ``sensordata`` address of a named sensor.

    Raises:
        ModelError: No such sensor.
    """
    return int(mj_model.sensor_adr[_mj_id(mj_model, mujoco.mjtObj.mjOBJ_SENSOR, name)])


def _pin_frame(pin_model: pin.Model, name: str) -> int:
    """The Pinocchio id of a named frame.

    Raises:
        ModelError: No such frame.
    """
    if not pin_model.existFrame(name):
        raise ModelError(f"the Pinocchio model has no frame '{name}'")
    return int(pin_model.getFrameId(name))


def _per_side(lookup: Callable[[str], int], pattern: str) -> tuple[int, int]:
    """``lookup`` of the left then the right name, ``pattern`` with ``{}`` replaced by the side."""
    left, right = SIDES
    return lookup(pattern.format(left)), lookup(pattern.format(right))


def _robot(
    mj_model: mujoco.MjModel,
    pin_model: pin.Model,
    joints: JointMap,
    foot_scale: float,
    key_id: int,
    torque_limit_nm: np.ndarray,
    simulated_pin_model: pin.Model,
) -> Robot:
    """The robot of two loaded models, every index looked up by name.

    Raises:
        ModelError: The model lacks a required element.
    """
    site = partial(_mj_id, mj_model, mujoco.mjtObj.mjOBJ_SITE)
    geom = partial(_mj_id, mj_model, mujoco.mjtObj.mjOBJ_GEOM)
    sensor_adr = partial(_sensor_adr, mj_model)
    sole_sites = _per_side(site, "{}_Sole")
    return Robot(
        mj_model=mj_model,
        pin_model=pin_model,
        joints=joints,
        foot_scale=float(foot_scale),
        mass_kg=float(pin.computeTotalMass(pin_model)),
        q_keyframe=mj_model.key_qpos[key_id].copy(),  # a scene's additions at their qpos0
        pelvis_body=_mj_id(mj_model, mujoco.mjtObj.mjOBJ_BODY, "base_link"),
        floor_geom=geom("floor"),
        sole_geoms=_per_side(geom, "{}_Sole_Box"),
        sole_frames=_per_side(partial(_pin_frame, pin_model), "{}_Sole"),
        sole_sites=sole_sites,
        ft_sites=_per_side(site, "{}F_FT"),
        ft_force_adr=_per_side(sensor_adr, "{}F_Force"),
        ft_torque_adr=_per_side(sensor_adr, "{}F_Torque"),
        imu_site=site("Pelvis_IMU"),
        torque_limit_nm=torque_limit_nm,
        simulated_pin_model=simulated_pin_model,
        ankle_height_m=float(-mj_model.site_pos[sole_sites[0]][2]),
    )


def load_robot(config: RobotConfig | None = None, scene: SceneEdit | None = None) -> Robot:
    """Load a robot model into MuJoCo and Pinocchio.

    Args:
        config: ``robot.*`` (default: ``RobotConfig()``, the paper's model), checked against
            its fields' rules first.
        scene: What the MuJoCo scene holds beside the robot (a push rig), if anything.

    Returns:
        The loaded robot.

    Raises:
        ConfigError: A value outside its rule, or an unknown model, actuator set, inertial set
            or keyframe.
        ModelError: The model lacks a required element.
    """
    c = RobotConfig() if config is None else config
    check_fields(c, "robot")
    mj_model, pin_model, simulated, limits_nm = _build_models(model_path(c.model), c, scene)
    joints = build_joint_map(mj_model, pin_model)
    key_id = _keyframe_id(mj_model, c.keyframe)
    return _robot(mj_model, pin_model, joints, c.foot_scale, key_id, limits_nm, simulated)
