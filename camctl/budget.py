"""The upper body's CAM budget (``camctl budget``): how much CAM the CAM joints can deliver.

For a configuration (initial pose, soft ranges, model), each CAM joint's A_cam column at the
initial pose, its soft range, and the integral of the CAM it makes when driven alone from its
initial value to either end of its range: H = integral of h dt = integral of A_j(q) dq_j
(N m s^2), with A_j evaluated along the way (Pinocchio's CMM, world axes, base as at the start).

What that buys against a push, in the LIPM: a CAM history h(t) from the push onset t0 moves the
capture point as an impulse at the CoM of

    J_eq = (omega / c_z) * integral of h(t) exp(-omega (t - t0)) dt      (N s)

(x impulse from -h_y, y impulse from +h_x: the paper's p_c = p_z + tau_y / (m g) and
p_c,y = p_z,y - tau_x / (m g)). Each joint goes to whichever end of its range helps; joints are
taken one at a time and their H added (A's dependence on the other joints is neglected). Three
deliveries of that H, each an upper bound on J_eq under its own limit:

- ``j_eq_instant_ns``: all of H at the onset (the ranges alone);
- ``j_eq_velocity_ns``: every joint at its velocity limit from the onset;
- ``j_eq_torque_cap_ns``: h ramping at Algorithm 1's torque cap tau (|dh/dt| <= tau, from
  ``balance.cmp.torque_cap_nm``) from the onset until H is spent at T = sqrt(2 H / tau):
  J_eq = (omega / c_z) tau (1 - exp(-omega T) (1 + omega T)) / omega^2.

``force_equivalent_n`` is the tightest J_eq over the push duration: the extra push force the
upper body could at most absorb.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd
import pinocchio as pin

from camctl.config import CamctlConfig
from camctl.robot.joints import CAM_JOINTS
from camctl.robot.model import Robot, load_robot
from camctl.robot.state import StateConverter
from camctl.sim.sensors import GRAVITY_MPS2, Sensors
from camctl.trial import initial_data

QUADRATURE_POINTS = 41
"""Samples of A_j(q) along each joint's path to a range end (trapezoid rule)."""
DIRECTIONS = (
    ("-x", 1, -1.0),
    ("+x", 1, 1.0),
    ("-y", 0, 1.0),
    ("+y", 0, -1.0),
)
"""Pushes to counter: (push direction, CAM row that counters it, sign of that CAM)."""


@dataclasses.dataclass(frozen=True, slots=True)
class CamBudget:
    """The budget of one configuration.

    Attributes:
        joints: One row per CAM joint (see ``joint_table``).
        totals: One row per push direction countered (see ``totals_table``).
        omega_rad_s: LIPM natural frequency at the initial state.
        com_height_m: CoM height above the ankles c_z (m).
        push_duration_s: Push duration the equivalent force is taken over (s).
    """

    joints: pd.DataFrame
    totals: pd.DataFrame
    omega_rad_s: float
    com_height_m: float
    push_duration_s: float


def _cmm_along(
    robot: Robot, q_pin: np.ndarray, column_v: int, q_index: int, path_rad: np.ndarray
) -> np.ndarray:
    """The x, y angular CMM column of one joint at each of its positions along a path (n x 2)."""
    data = robot.pin_model.createData()
    q = q_pin.copy()
    rows = np.zeros((len(path_rad), 2))
    for k, value in enumerate(path_rad):
        q[q_index] = value
        pin.ccrba(robot.pin_model, data, q, np.zeros(robot.pin_model.nv))
        rows[k] = data.Ag[3:5, column_v]
    return rows


def _joint_row(
    robot: Robot, cfg: CamctlConfig, q_pin: np.ndarray, name: str, omega: float
) -> dict[str, float | str]:
    """One CAM joint's column, range, integrals and velocity-limited J_eq to each range end."""
    params = cfg.controller.cam
    jm = robot.joints
    index = jm.index([name])[0]
    q_index, column_v = int(jm.pin_q[index]), int(jm.pin_v[index])
    q0 = float(q_pin[q_index])
    lo_deg, hi_deg = params.soft_ranges_deg[name]
    a_x, a_y = _cmm_along(robot, q_pin, column_v, q_index, np.array([q0]))[0]
    row: dict[str, float | str] = {
        "joint": name,
        "a_x_nms_per_rad_s": a_x,
        "a_y_nms_per_rad_s": a_y,
        "q_init_deg": math.degrees(q0),
        "soft_min_deg": lo_deg,
        "soft_max_deg": hi_deg,
    }
    v = params.velocity_limit_rad_s
    for end, limit_deg in (("min", lo_deg), ("max", hi_deg)):
        path = np.linspace(q0, math.radians(limit_deg), QUADRATURE_POINTS)
        cmm = _cmm_along(robot, q_pin, column_v, q_index, path)
        # Moving at the velocity limit, the joint is at path[k] at t = |path[k] - q0| / v.
        decay = np.exp(-omega * np.abs(path - q0) / v)
        for axis, col in (("x", 0), ("y", 1)):
            row[f"h{axis}_to_{end}_nms2"] = float(np.trapezoid(cmm[:, col], path))
            row[f"h{axis}_to_{end}_decayed_nms2"] = float(np.trapezoid(cmm[:, col] * decay, path))
    return row


def joint_table(robot: Robot, cfg: CamctlConfig, q_pin: np.ndarray, omega: float) -> pd.DataFrame:
    """One row per CAM joint, in ``CAM_JOINTS`` order.

    Columns: the A_cam column at the initial pose (N m s per rad/s), the initial value and
    soft range (deg), and H = integral of h dt to each range end (N m s^2), plain and weighted
    by exp(-omega t) for a move at the velocity limit (``_decayed``).
    """
    return pd.DataFrame([_joint_row(robot, cfg, q_pin, n, omega) for n in CAM_JOINTS])


def torque_capped_j_eq_ns(h_nms2: float, torque_cap_nm: float, omega: float, c_z: float) -> float:
    """J_eq (N s) of h(t) = tau t from the onset until its integral reaches H (module docstring)."""
    if h_nms2 <= 0.0 or torque_cap_nm <= 0.0:
        return 0.0
    end = omega * math.sqrt(2.0 * h_nms2 / torque_cap_nm)
    return omega / c_z * torque_cap_nm * (1.0 - math.exp(-end) * (1.0 + end)) / omega**2


def totals_table(
    joints: pd.DataFrame, omega: float, c_z: float, push_s: float, torque_cap_nm: float
) -> pd.DataFrame:
    """One row per push direction countered.

    Columns: the upper body's largest countering H (N m s^2), its J_eq (N s) for the three
    deliveries of the module docstring, and the equivalent extra force (N).
    """
    rows = []
    for push, row_axis, sign in DIRECTIONS:
        axis = "x" if row_axis == 0 else "y"
        best_h = best_decayed = 0.0
        for _, joint in joints.iterrows():
            options = [
                (
                    sign * joint[f"h{axis}_to_{end}_nms2"],
                    sign * joint[f"h{axis}_to_{end}_decayed_nms2"],
                )
                for end in ("min", "max")
            ]
            h, decayed = max([*options, (0.0, 0.0)])
            best_h += h
            best_decayed += decayed
        j_eq = {
            "j_eq_instant_ns": omega / c_z * best_h,
            "j_eq_velocity_ns": omega / c_z * best_decayed,
            "j_eq_torque_cap_ns": torque_capped_j_eq_ns(best_h, torque_cap_nm, omega, c_z),
        }
        tightest = min(j_eq.values())
        rows.append(
            {
                "push": push,
                "cam": f"h_{axis} {'<' if sign < 0 else '>'} 0",
                "h_integral_nms2": sign * best_h,
                **j_eq,
                "force_equivalent_n": tightest / push_s if push_s > 0 else math.nan,
            }
        )
    return pd.DataFrame(rows)


def cam_budget(cfg: CamctlConfig) -> CamBudget:
    """The CAM budget of a configuration (validated by ``load_config``) at its initial state."""
    robot = load_robot(cfg.robot)
    data = initial_data(cfg, robot)
    omega = Sensors(robot, data).state.lipm_omega_rad_s
    c_z = GRAVITY_MPS2 / omega**2
    converter = StateConverter(robot.joints, robot.mj_model.nq, robot.mj_model.nv)
    q_pin = converter.to_pinocchio(data.qpos, data.qvel)[0].copy()
    joints = joint_table(robot, cfg, q_pin, omega)
    totals = totals_table(joints, omega, c_z, cfg.push.duration_s, cfg.balance.cmp.torque_cap_nm)
    return CamBudget(joints, totals, omega, c_z, cfg.push.duration_s)
