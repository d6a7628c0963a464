"""Closed-form 6-DoF leg inverse kinematics for TOCABI.

Each leg: hip yaw (z), hip roll (x), hip pitch (y) with intersecting axes at the hip, a knee (y)
``thigh_m`` below, an ankle pitch (y) and roll (x) with intersecting axes ``shank_m`` below the
knee. At zero angles the leg is straight and every frame is aligned with the pelvis. This is the
classic analytic solution (Kajita et al., *Introduction to Humanoid Robotics*, 2.5).
"""

from __future__ import annotations

import math
from collections.abc import Sequence


def leg_ik(
    hip_in_world_m: Sequence[float],
    rot_pelvis_in_world: Sequence[Sequence[float]],
    ankle_in_world_m: Sequence[float],
    rot_foot_in_world: Sequence[Sequence[float]],
    thigh_m: float,
    shank_m: float,
) -> tuple[float, float, float, float, float, float]:
    """Joint angles (hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll) (rad).

    Args:
        hip_in_world_m: Hip joint centre.
        rot_pelvis_in_world: Pelvis orientation (3x3).
        ankle_in_world_m: Ankle joint centre.
        rot_foot_in_world: Foot orientation (3x3).
        thigh_m: Hip-to-knee length.
        shank_m: Knee-to-ankle length.

    The knee is clamped to the reachable range, so an unreachable ankle gives the nearest
    straight or folded leg rather than NaN. Computed on Python floats (about 100 operations):
    the controller calls it twice per tick, where NumPy's per-call cost on 3x3 matrices would
    dominate. Inputs may be NumPy arrays (slower) or nested tuples of floats.
    """
    f, p = rot_foot_in_world, rot_pelvis_in_world
    dx = hip_in_world_m[0] - ankle_in_world_m[0]
    dy = hip_in_world_m[1] - ankle_in_world_m[1]
    dz = hip_in_world_m[2] - ankle_in_world_m[2]
    # r = R_foot' (hip - ankle): the ankle-to-hip vector in the foot frame.
    r0 = f[0][0] * dx + f[1][0] * dy + f[2][0] * dz
    r1 = f[0][1] * dx + f[1][1] * dy + f[2][1] * dz
    r2 = f[0][2] * dx + f[1][2] * dy + f[2][2] * dz
    c = math.sqrt(r0 * r0 + r1 * r1 + r2 * r2)
    cos_knee = (thigh_m**2 + shank_m**2 - c**2) / (2.0 * thigh_m * shank_m)
    knee = math.pi - math.acos(min(1.0, max(-1.0, cos_knee)))
    sin_alpha = shank_m * math.sin(math.pi - knee) / max(c, 1e-12)
    alpha = math.asin(min(1.0, max(-1.0, sin_alpha)))
    ankle_roll = math.atan2(r1, r2)
    ankle_pitch = -math.atan2(r0, math.copysign(math.hypot(r1, r2), r2)) - alpha
    # R_hip = R_pelvis' R_foot Rx(-ankle_roll) Ry(-(knee + ankle_pitch)), column by column.
    m = [
        [p[0][i] * f[0][j] + p[1][i] * f[1][j] + p[2][i] * f[2][j] for j in range(3)]
        for i in range(3)
    ]
    ca, sa = math.cos(-ankle_roll), math.sin(-ankle_roll)
    cb, sb = math.cos(-(knee + ankle_pitch)), math.sin(-(knee + ankle_pitch))
    n1 = [row[1] * ca + row[2] * sa for row in m]  # (M Rx) column 1 = R_hip column 1
    n2 = [row[2] * ca - row[1] * sa for row in m]  # (M Rx) column 2
    h20 = m[2][0] * cb - n2[2] * sb
    h22 = m[2][0] * sb + n2[2] * cb
    hip_yaw = math.atan2(-n1[0], n1[1])
    hip_roll = math.atan2(n1[2], -n1[0] * math.sin(hip_yaw) + n1[1] * math.cos(hip_yaw))
    hip_pitch = math.atan2(-h20, h22)
    return (hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll)
