"""Small rotations on Python floats: the per-tick 3x3 algebra of the blocks.

On 3-vectors and 3x3 matrices a NumPy call costs more than the arithmetic, so the blocks that
run every tick (leg targets, foot sensors) use these. Each equals its NumPy or Pinocchio
formulation (tests/test_rotations.py). Matrices are tuples of rows.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

Matrix3 = tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]
Vector3 = tuple[float, float, float]


def rot_y(pitch_rad: float) -> Matrix3:
    """R_y(pitch): a rotation about y."""
    c, s = math.cos(pitch_rad), math.sin(pitch_rad)
    return ((c, 0.0, s), (0.0, 1.0, 0.0), (-s, 0.0, c))


def rot_y_x(pitch_rad: float, roll_rad: float) -> Matrix3:
    """R_y(pitch) R_x(roll): Pinocchio's ``rpyToMatrix(roll, pitch, 0)``."""
    c_y, s_y = math.cos(pitch_rad), math.sin(pitch_rad)
    c_x, s_x = math.cos(roll_rad), math.sin(roll_rad)
    return ((c_y, s_y * s_x, s_y * c_x), (0.0, c_x, -s_x), (-s_y, c_y * s_x, c_y * c_x))


def pitch_of(rotation: np.ndarray) -> float:
    """The pitch of a rotation as an IMU reports it, atan2(-R_20, R_22) (rad).

    For R = R_z(yaw) R_y(pitch) this is the pitch, whatever the yaw.
    """
    return math.atan2(-rotation[2, 0], rotation[2, 2])


def point_in_world(
    rotation_row_major: Sequence[float], origin: Sequence[float], local: Vector3
) -> Vector3:
    """Origin + R local, with R given as its 9 elements row by row (MuJoCo's ``xmat``)."""
    r, (x, y, z) = rotation_row_major, local
    return (
        origin[0] + (r[0] * x + r[1] * y + r[2] * z),
        origin[1] + (r[3] * x + r[4] * y + r[5] * z),
        origin[2] + (r[6] * x + r[7] * y + r[8] * z),
    )
