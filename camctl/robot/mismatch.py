"""``robot.mismatch``: the simulated robot made to differ from the controller's model.

Applied to the MuJoCo spec after the Pinocchio model is built, so only the simulation sees
it. A default ``MismatchConfig`` leaves the spec untouched (each edit runs only when its keys
differ from nominal), so the nominal model compiles to the same bits.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin

from camctl.errors import ModelError
from camctl.robot.params import BodyGroupError, MismatchConfig
from camctl.robot.spec_inertia import set_spec_inertia, spec_inertia

GROUP_ROOTS = {
    "legs": ("L_HipRoll_Link", "R_HipRoll_Link"),
    "arms": ("L_Shoulder1_Link", "R_Shoulder1_Link"),
}
"""The first body of each limb group; every other moving body is the torso's."""
PAYLOAD_BODY = "Upperbody_Link"
"""The body a payload is fixed to."""
FRICTION_GEOMS = ("floor", "L_Sole_Box", "R_Sole_Box")
"""The geoms whose sliding friction ``friction_scale`` scales: the floor and the soles."""


def body_group(body: mujoco.MjsBody) -> str:
    """``legs``, ``arms`` or ``torso``: the group of the first group root at or above the body."""
    b: mujoco.MjsBody | None = body
    while b is not None and b.name != "world":
        for group, roots in GROUP_ROOTS.items():
            if b.name in roots:
                return group
        b = b.parent
    return "torso"


def _body_inertia(body: mujoco.MjsBody, group: BodyGroupError, m: MismatchConfig) -> pin.Inertia:
    """A body's simulated inertial: mass scaled, CoM offset, rotational inertia scaled."""
    nominal = spec_inertia(body)
    scale = group.mass_scale
    about_com = nominal.inertia * scale * m.inertia_scale
    lever = nominal.lever + np.asarray(group.com_offset_m, dtype=float)
    inertia = pin.Inertia(nominal.mass * scale, lever, about_com)
    if body.name == PAYLOAD_BODY and m.payload_kg > 0.0:
        point = np.asarray(m.payload_pos_m, dtype=float)
        inertia = inertia + pin.Inertia(m.payload_kg, point, np.zeros((3, 3)))
    return inertia


def _inertials_nominal(m: MismatchConfig) -> bool:
    """Whether no key of ``m`` changes a body's inertial."""
    groups = (m.torso, m.arms, m.legs)
    return (
        all(g == BodyGroupError() for g in groups)
        and m.inertia_scale == 1.0
        and m.payload_kg == 0.0
    )


InertiaEdits = dict[str, tuple[pin.Inertia, pin.Inertia]]
"""Body name -> its (nominal, simulated) inertial."""


def _edit_inertials(spec: mujoco.MjSpec, m: MismatchConfig) -> InertiaEdits:
    """Every moving body's inertial per its group's error, the payload on the upper body."""
    if m.payload_kg > 0.0 and spec.body(PAYLOAD_BODY) is None:
        raise ModelError(f"the model has no body '{PAYLOAD_BODY}' for a payload")
    edits: InertiaEdits = {}
    for body in spec.bodies:
        if body.name != "world":
            nominal = spec_inertia(body)
            edits[body.name] = (nominal, _body_inertia(body, getattr(m, body_group(body)), m))
            set_spec_inertia(body, edits[body.name][1])
    return edits


def _edit_joints(spec: mujoco.MjSpec, m: MismatchConfig) -> None:
    """Joint damping, friction loss and armature; motor torque limits."""
    for joint in spec.joints:
        if joint.type == mujoco.mjtJoint.mjJNT_FREE:
            continue
        joint.damping = np.asarray(joint.damping) * m.damping_scale
        joint.frictionloss = joint.frictionloss * m.frictionloss_scale
        joint.armature = joint.armature + m.armature_kgm2
    for actuator in spec.actuators:
        actuator.ctrlrange = np.asarray(actuator.ctrlrange) * m.torque_limit_scale


def apply_mismatch(spec: mujoco.MjSpec, m: MismatchConfig) -> InertiaEdits:
    """Make the MuJoCo spec's robot differ from nominal as ``m`` says.

    Returns:
        The bodies whose inertial it changed (empty when no key of ``m`` changes one): what
        a Pinocchio model of the simulated robot needs.

    Raises:
        ModelError: The model lacks the payload's body or a friction geom.
    """
    edits = {} if _inertials_nominal(m) else _edit_inertials(spec, m)
    if (m.damping_scale, m.frictionloss_scale, m.armature_kgm2, m.torque_limit_scale) != (
        1.0,
        1.0,
        0.0,
        1.0,
    ):
        _edit_joints(spec, m)
    if m.friction_scale != 1.0:
        for name in FRICTION_GEOMS:
            geom = spec.geom(name)
            if geom is None:
                raise ModelError(f"the model has no geom '{name}'")
            geom.friction[0] *= m.friction_scale
    return edits
