"""A_cam, the map from the CAM joints' velocities to the CAM (x, y), in two forms.

``cmm`` (the paper, the default): the x, y angular rows of Pinocchio's centroidal momentum
matrix at the measured state, world axes, at the CAM joints' columns (N m s per rad/s).

``authors``: the authors' formula (fact sheet section 7.1). The joint-space mass matrix M is
computed at the measured joints with the floating base at the origin and identity orientation
(base frame = pelvis). With M_t, M_tr, M_rt, M_r its base blocks and M_tm, M_rm its base-joint
blocks (t = translation, r = rotation, m = joints) and m the total mass:

    I_loc = M_r - M_rt M_tr / m      (composite inertia about the CoM, pelvis axes)
    A_G   = M_rm - M_rt M_tm / m     (the exact joint part of the CMM about the CoM)
    CMM   = M_r I_loc^-1 A_G         (the authors' matrix, 1-5 % larger in the waist columns)

pre-multiplied by the pelvis rotation (the support-foot yaw frame is the world here: yaw 0).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

import numpy as np
import pinocchio as pin

if TYPE_CHECKING:
    from camctl.sim.sensors import ModelState


class ACamForm(Protocol):
    """A form of A_cam, chosen when the CAM task is built."""

    def write(self, state: ModelState, out: np.ndarray) -> None:
        """A_cam (2 x columns, N m s per rad/s) of this tick's state, written into ``out``."""


class CmmColumns:
    """``cmm``: A_cam is the state's CMM, its x, y angular rows at the columns.

    Args:
        columns_v: Pinocchio ``v`` index of each column of A_cam (the CAM joints).
    """

    def __init__(self, columns_v: np.ndarray) -> None:
        self.columns_v = columns_v

    def write(self, state: ModelState, out: np.ndarray) -> None:
        """A_cam of this tick's state (N m s per rad/s), written into ``out``."""
        np.take(state.cmm[3:5], self.columns_v, axis=1, out=out)


class AuthorsCmm:
    """``authors``: the authors' mass-matrix A_cam (the module docstring), for a set of columns.

    Args:
        model: Pinocchio model with a free-flyer base.
        pin_q: Index of each actuated joint in Pinocchio ``q`` (actuator order).
        columns_v: Pinocchio ``v`` index of each column of A_cam (the CAM joints).
    """

    def __init__(self, model: pin.Model, pin_q: np.ndarray, columns_v: np.ndarray) -> None:
        self.model = model
        self.data = model.createData()
        self.pin_q = pin_q
        self.columns_v = columns_v
        self.q = pin.neutral(model)  # base at the origin, identity orientation

    def rows_xy(self, q_rad: np.ndarray, base_rot_in_world: np.ndarray) -> np.ndarray:
        """A_cam (2 x columns, N m s per rad/s) at the measured joints.

        Args:
            q_rad: Actuated joint positions (actuator order, rad).
            base_rot_in_world: Pelvis orientation (3x3), the support-foot yaw frame's.
        """
        self.q[self.pin_q] = q_rad
        mass_matrix = pin.crba(self.model, self.data, self.q)  # upper triangle filled
        m = mass_matrix[0, 0]
        m_tr = mass_matrix[0:3, 3:6]
        m_rt = m_tr.T
        m_r = np.triu(mass_matrix[3:6, 3:6]) + np.triu(mass_matrix[3:6, 3:6], 1).T
        m_tm = mass_matrix[0:3, self.columns_v]
        m_rm = mass_matrix[3:6, self.columns_v]
        inertia_at_com = m_r - m_rt @ m_tr / m
        a_g = m_rm - m_rt @ m_tm / m
        cmm = m_r @ np.linalg.solve(inertia_at_com, a_g)
        return (base_rot_in_world @ cmm)[0:2]

    def write(self, state: ModelState, out: np.ndarray) -> None:
        """A_cam at this tick's measured joints (N m s per rad/s), written into ``out``."""
        out[:] = self.rows_xy(state.q_rad, state.base_rot_in_world)
