"""The pendulum rig in the MuJoCo scene, and its swing simulated alone.

The rig is a mocap pivot with a bob on a hinge below it, added to the scene's spec when the
model is built (``add_rig``); the controller's Pinocchio model never sees it. Its pivot is a
mocap body, so where it hangs (the robot's position, the push's direction) is set at run time
and one compiled scene serves every drop height and azimuth. Until its release the bob hangs
at rest below a pivot parked above the scene: an exact equilibrium, touching nothing.

The release time comes from the rig's own swing, simulated alone with the scene's timestep and
integrator, MuJoCo's default (``swing``): the ticks from release at rest to the lowest point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from camctl.push.pendulum_params import PendulumConfig

PIVOT_BODY = "pendulum_pivot"
BOB_BODY = "pendulum_bob"
BOB_GEOM = "pendulum_bob"
HINGE = "pendulum_hinge"
PARKED_PIVOT_IN_WORLD_M = (0.0, 0.0, 4.0)
"""Where the pivot waits before the release and after the catch (m): the bob hangs 3 m up,
above any reach of the 1.8 m robot and out of the report's views. Not farther: MuJoCo scales
the renderer's near clipping plane by the scene's extent, which the parked bob sets."""
MUJOCO_GRAVITY_MPS2 = (0.0, 0.0, -9.81)
"""MuJoCo's default gravity (m/s^2), the scene's and the rig's swing alone."""
BOB_RGBA = (0.85, 0.35, 0.1, 1.0)
ROD_RGBA = (0.6, 0.6, 0.6, 1.0)
ROD_DRAWN_RADIUS_M = 0.006


def add_rig(spec: mujoco.MjSpec, p: PendulumConfig, solref: list[float]) -> None:
    """Add the pivot, hinge and bob of ``push.pendulum`` to a scene's spec, parked.

    In the pivot's frame the bob hangs along -z at the rod's length and swings about +y: a
    positive hinge angle lifts it towards -x, and it swings back along +x, the push's
    direction once the pivot's frame is turned (``pivot_quat``). The bob's contact priority
    makes its solref, solimp and friction those of every contact it has.

    Args:
        spec: The scene's spec, before compiling.
        p: The rig.
        solref: The bob's contact solref ([time constant (s), damping ratio]).
    """
    pivot = spec.worldbody.add_body(name=PIVOT_BODY, mocap=True, pos=list(PARKED_PIVOT_IN_WORLD_M))
    bob = pivot.add_body(name=BOB_BODY, pos=[0.0, 0.0, -p.rod_length_m])
    bob.add_joint(
        name=HINGE,
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=[0.0, 1.0, 0.0],
        pos=[0.0, 0.0, p.rod_length_m],
    )
    bob.add_geom(  # the rod, drawn only: massless, touching nothing
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        fromto=[0.0, 0.0, 0.0, 0.0, 0.0, p.rod_length_m],
        size=[ROD_DRAWN_RADIUS_M, 0.0, 0.0],
        density=0.0,
        contype=0,
        conaffinity=0,
        rgba=list(ROD_RGBA),
    )
    add_bob_geom(bob, p, solref).name = BOB_GEOM


def add_bob_geom(body: mujoco.MjsBody, p: PendulumConfig, solref: list[float]) -> mujoco.MjsGeom:
    """The bob's sphere on a body: its mass, and the contact it imposes on every contact it has.

    Its contact priority makes its solref, solimp and friction those of each of its contacts.
    """
    return body.add_geom(
        type=mujoco.mjtGeom.mjGEOM_SPHERE,
        size=[p.radius_m, 0.0, 0.0],
        mass=p.mass_kg,
        priority=1,
        solref=list(solref),
        solimp=list(p.solimp),
        friction=list(p.friction),
        rgba=list(BOB_RGBA),
    )


def pivot_quat(direction_in_world: np.ndarray) -> np.ndarray:
    """The pivot's orientation (w, x, y, z) whose x axis is the push's horizontal direction.

    Raises:
        ValueError: A direction without a horizontal part.
    """
    x = np.array([direction_in_world[0], direction_in_world[1], 0.0])
    norm = np.linalg.norm(x)
    if norm == 0.0:
        raise ValueError("a pendulum swings horizontally: the push needs a horizontal direction")
    x /= norm
    z = np.array([0.0, 0.0, 1.0])
    rotation = np.column_stack([x, np.cross(z, x), z])
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, rotation.ravel())
    return quat


def release_angle_rad(p: PendulumConfig) -> float:
    """The hinge angle at release: the bob's centre ``drop_height_m`` above its lowest point."""
    return math.acos(1.0 - p.drop_height_m / p.rod_length_m)


@dataclass(frozen=True, slots=True)
class Swing:
    """The rig's swing from release at rest to its lowest point, simulated alone.

    Attributes:
        ticks: Steps from the release to the state nearest the lowest point.
        speed_m_s: The bob centre's speed at that state (m/s).
    """

    ticks: int
    speed_m_s: float


def rig_alone(p: PendulumConfig, dt_s: float) -> tuple[mujoco.MjModel, int]:
    """A scene of the rig alone, its pivot at the origin; and the hinge's qpos address."""
    spec = mujoco.MjSpec()
    spec.option.timestep = dt_s
    add_rig(spec, p, p.solref)
    spec.body(PIVOT_BODY).pos = [0.0, 0.0, 0.0]
    model = spec.compile()
    return model, int(model.joint(HINGE).qposadr[0])


_SWINGS: dict[tuple[float, ...], Swing] = {}  # swings simulated in this process


def swing(p: PendulumConfig, dt_s: float) -> Swing:
    """The rig's swing from release at rest to its lowest point, simulated once per process.

    Args:
        p: The rig (its drop height sets the release angle).
        dt_s: The scene's timestep (s).
    """
    key = (*p.rig, p.drop_height_m, dt_s)
    if key not in _SWINGS:
        _SWINGS[key] = simulate_swing(p, dt_s)
    return _SWINGS[key]


def simulate_swing(p: PendulumConfig, dt_s: float) -> Swing:
    """Simulate the rig alone from release at rest until it passes its lowest point."""
    model, adr = rig_alone(p, dt_s)
    data = mujoco.MjData(model)
    data.qpos[adr] = release_angle_rad(p)
    mujoco.mj_forward(model, data)
    bob = model.body(BOB_BODY).id
    best = (abs(float(data.qpos[adr])), 0, 0.0)
    ticks = 0
    while data.qpos[adr] > 0.0:
        mujoco.mj_step(model, data)
        mujoco.mj_forward(model, data)  # the kinematics of the state stepped to
        ticks += 1
        best = min(best, (abs(float(data.qpos[adr])), ticks, _speed_m_s(model, data, bob)))
    return Swing(ticks=best[1], speed_m_s=best[2])


def _speed_m_s(model: mujoco.MjModel, data: mujoco.MjData, body: int) -> float:
    """The speed of a body's centre of mass (m/s)."""
    velocity = np.zeros(6)
    mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, body, velocity, 0)
    return float(np.linalg.norm(velocity[3:]))
