"""A MuJoCo spec body's inertial as a Pinocchio ``Inertia``, read and written."""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin


def about_com(body: mujoco.MjsBody) -> np.ndarray:
    """A spec body's inertia matrix about its CoM in the body frame (kg m^2), either MJCF form."""
    if not np.isnan(body.fullinertia[0]):
        xx, yy, zz, xy, xz, yz = body.fullinertia
        return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    principal = np.zeros(9)
    mujoco.mju_quat2Mat(principal, np.array(body.iquat))
    rot = principal.reshape(3, 3)
    return rot @ np.diag(body.inertia) @ rot.T


def spec_inertia(body: mujoco.MjsBody) -> pin.Inertia:
    """A spec body's mass (kg), CoM (m, body frame) and inertia about the CoM."""
    return pin.Inertia(body.mass, np.array(body.ipos), about_com(body))


def set_spec_inertia(body: mujoco.MjsBody, inertia: pin.Inertia) -> None:
    """Set a spec body's inertial, in MuJoCo's principal form (moments, right-handed axes)."""
    moments, axes = np.linalg.eigh(inertia.inertia)
    axes[:, 2] *= np.sign(np.linalg.det(axes))
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, axes.ravel())
    body.mass = inertia.mass
    body.ipos = inertia.lever.copy()
    body.inertia = moments
    body.iquat = quat
    body.fullinertia = np.full(6, np.nan)  # the principal form only
