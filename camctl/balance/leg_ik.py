"""Closed-form 6-DoF leg inverse kinematics for TOCABI.

Each leg: hip yaw (z), hip roll (x), hip pitch (y) with intersecting axes at the hip, a knee (y)
``thigh_m`` below, an ankle pitch (y) and roll (x) with intersecting axes ``shank_m`` below the
knee. At zero angles the leg is straight and every frame is aligned with the pelvis. This is the
classic analytic solution (Kajita et al., *Introduction to Humanoid Robotics*, 2.5).
"""

from __future__ import annotations

import math

import numpy as np


def rot_x(a: float) -> np.ndarray:
    """Rotation about x by a (rad)."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> np.ndarray:
    """Rotation about y by a (rad)."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> np.ndarray:
    """Rotation about z by a (rad)."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def leg_ik(
    hip_in_world_m: np.ndarray,
    rot_pelvis_in_world: np.ndarray,
    ankle_in_world_m: np.ndarray,
    rot_foot_in_world: np.ndarray,
    thigh_m: float,
    shank_m: float,
) -> np.ndarray:
    """Joint angles [hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll] (rad).

    Args:
        hip_in_world_m: Hip joint centre.
        rot_pelvis_in_world: Pelvis orientation.
        ankle_in_world_m: Ankle joint centre.
        rot_foot_in_world: Foot orientation.
        thigh_m: Hip-to-knee length.
        shank_m: Knee-to-ankle length.

    The knee is clamped to the reachable range, so an unreachable ankle gives the nearest
    straight or folded leg rather than NaN.
    """
    r = rot_foot_in_world.T @ (hip_in_world_m - ankle_in_world_m)  # ankle -> hip, foot frame
    c = float(np.linalg.norm(r))
    cos_knee = (thigh_m**2 + shank_m**2 - c**2) / (2.0 * thigh_m * shank_m)
    knee = math.pi - math.acos(min(1.0, max(-1.0, cos_knee)))
    sin_alpha = shank_m * math.sin(math.pi - knee) / max(c, 1e-12)
    alpha = math.asin(min(1.0, max(-1.0, sin_alpha)))
    ankle_roll = math.atan2(r[1], r[2])
    ankle_pitch = -math.atan2(r[0], math.copysign(math.hypot(r[1], r[2]), r[2])) - alpha
    rot_hip = (
        rot_pelvis_in_world.T
        @ rot_foot_in_world
        @ rot_x(-ankle_roll)
        @ rot_y(-(knee + ankle_pitch))
    )
    hip_yaw = math.atan2(-rot_hip[0, 1], rot_hip[1, 1])
    hip_roll = math.atan2(
        rot_hip[2, 1], -rot_hip[0, 1] * math.sin(hip_yaw) + rot_hip[1, 1] * math.cos(hip_yaw)
    )
    hip_pitch = math.atan2(-rot_hip[2, 0], rot_hip[2, 2])
    return np.array([hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll])
