"""Joint names, joint groups and index maps, looked up by name once at load time."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
import pinocchio as pin

from camctl.errors import ModelError
from camctl.robot.joint_names import (
    ARM_JOINTS,
    CAM_JOINTS,
    LEG_JOINTS,
    NECK_JOINTS,
    WAIST_JOINTS,
)


def as_index(idx: np.ndarray) -> slice | np.ndarray:
    """A slice equal to the index array when it is a contiguous increasing range, else the array.

    Indexing with a slice is a view and several times cheaper than fancy indexing; the joint maps
    of this model are such ranges, but nothing may assume it.
    """
    idx = np.asarray(idx)
    if len(idx) and np.array_equal(idx, np.arange(idx[0], idx[0] + len(idx))):
        return slice(int(idx[0]), int(idx[0]) + len(idx))
    return idx


@dataclass(frozen=True, slots=True)
class JointGroups:
    """Index arrays of each joint group into the actuated-joint vector (MuJoCo actuator order).

    Attributes:
        legs: 12 leg joints, left then right, hip yaw to ankle roll.
        waist: Waist yaw, pitch, roll.
        arms: 16 arm joints, left then right.
        neck: Neck yaw, head pitch.
        upper: Every joint above the pelvis (waist, arms, neck).
        cam: The 8 CAM joints, in the order of ``CAM_JOINTS``.
    """

    legs: np.ndarray
    waist: np.ndarray
    arms: np.ndarray
    neck: np.ndarray
    upper: np.ndarray
    cam: np.ndarray


@dataclass(frozen=True, slots=True)
class JointMap:
    """Name-based index maps between MuJoCo and Pinocchio for the actuated joints.

    The actuated-joint vector of camctl follows MuJoCo's actuator order. Every array below has
    one entry per actuated joint, in that order.

    Attributes:
        names: Joint names, in actuator order.
        mj_qpos: Address of each joint in MuJoCo ``qpos``.
        mj_dof: Address of each joint in MuJoCo ``qvel``.
        pin_q: Index of each joint in Pinocchio ``q``.
        pin_v: Index of each joint in Pinocchio ``v``.
        groups: The joint groups.
    """

    names: tuple[str, ...]
    mj_qpos: np.ndarray
    mj_dof: np.ndarray
    pin_q: np.ndarray
    pin_v: np.ndarray
    groups: JointGroups

    @property
    def n(self) -> int:
        """Number of actuated joints."""
        return len(self.names)

    def index(self, names: tuple[str, ...] | list[str]) -> np.ndarray:
        """Indices of joints into the actuated-joint vector.

        Raises:
            ModelError: A name is not an actuated joint of the model.
        """
        lookup = {name: i for i, name in enumerate(self.names)}
        missing = [name for name in names if name not in lookup]
        if missing:
            raise ModelError(
                f"unknown joint(s) {', '.join(missing)}; the model has: {', '.join(self.names)}"
            )
        return np.array([lookup[name] for name in names], dtype=np.intp)


def build_joint_map(mj_model: mujoco.MjModel, pin_model: pin.Model) -> JointMap:
    """Build the name-based index maps from the actuators of a MuJoCo model.

    Raises:
        ModelError: An actuator drives something other than a hinge joint, or a joint is
            missing from the Pinocchio model.
    """
    names = []
    for a in range(mj_model.nu):
        if mj_model.actuator_trntype[a] != mujoco.mjtTrn.mjTRN_JOINT:
            raise ModelError(f"actuator {mj_model.actuator(a).name} does not drive a joint")
        names.append(mj_model.joint(int(mj_model.actuator_trnid[a, 0])).name)
    mj_qpos = np.array([mj_model.joint(n).qposadr[0] for n in names], dtype=np.intp)
    mj_dof = np.array([mj_model.joint(n).dofadr[0] for n in names], dtype=np.intp)
    pin_q, pin_v = [], []
    for n in names:
        if not pin_model.existJointName(n):
            raise ModelError(f"joint {n} is in the MuJoCo model but not in the Pinocchio model")
        jid = pin_model.getJointId(n)
        pin_q.append(pin_model.idx_qs[jid])
        pin_v.append(pin_model.idx_vs[jid])
    partial = JointMap(
        names=tuple(names),
        mj_qpos=mj_qpos,
        mj_dof=mj_dof,
        pin_q=np.array(pin_q, dtype=np.intp),
        pin_v=np.array(pin_v, dtype=np.intp),
        groups=JointGroups(*(np.zeros(0, dtype=np.intp) for _ in range(6))),
    )
    groups = JointGroups(
        legs=partial.index(LEG_JOINTS),
        waist=partial.index(WAIST_JOINTS),
        arms=partial.index(ARM_JOINTS),
        neck=partial.index(NECK_JOINTS),
        upper=partial.index(WAIST_JOINTS + ARM_JOINTS + NECK_JOINTS),
        cam=partial.index(CAM_JOINTS),
    )
    return JointMap(
        names=partial.names,
        mj_qpos=mj_qpos,
        mj_dof=mj_dof,
        pin_q=partial.pin_q,
        pin_v=partial.pin_v,
        groups=groups,
    )
