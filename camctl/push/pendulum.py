"""A pendulum push at run time: release the bob on time, measure what the robot receives, catch it.

The force on the robot is the bob's contact force, not a written one. The rig is placed as in a
lab, in front of the robot as it stands at the trial's start: a ray along the push's direction
at the struck height finds the robot's surface, and the bob's lowest point touches it there. A
robot walking in place meets the bob near there, off-centre by its sway. Each tick after
the release the contacts of the last step between the bob and the robot are summed
(``mj_contactForce``, in world axes, on the robot): their force times the tick is the impulse
received. With ``catch``, the bob is parked again once it has been clear of the robot for
``catch_after_s`` after its first contact, and the push ends there.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from camctl.errors import ModelError
from camctl.push.pendulum_params import PendulumConfig
from camctl.push.pendulum_rig import (
    BOB_BODY,
    BOB_GEOM,
    HINGE,
    MUJOCO_GRAVITY_MPS2,
    PARKED_PIVOT_IN_WORLD_M,
    PIVOT_BODY,
    pivot_quat,
    release_angle_rad,
    swing,
)

RAY_START_M = 5.0
"""How far before the robot, against the push, the ray that finds the collision point starts."""
NEVER = 2**62
"""The end tick of a push that has not ended (a bob not yet caught)."""


class PendulumPush:
    """The bob of ``push.pendulum``: released, swung into the robot, measured, caught.

    Args:
        p: The rig.
        direction_in_world: The push's unit direction; its horizontal part is the swing's.
        onset_tick: The tick the bob is to reach its lowest point.
        model: The scene's model (with the rig).
        collision_point_in_world_m: Where the bob's lowest point touches the robot (m).
        robot_root: The robot's root body: contacts with its bodies are the robot's.
        dt_s: The tick (s), the scene's timestep.

    Attributes:
        start_tick: The onset, where the bob reaches its lowest point.
        first_tick: The release: the first tick the push changes the simulation.
        end_tick: First tick after the push: the catch, or ``NEVER`` before it (or without).
    """

    def __init__(
        self,
        p: PendulumConfig,
        direction_in_world: np.ndarray,
        onset_tick: int,
        model: mujoco.MjModel,
        collision_point_in_world_m: np.ndarray,
        robot_root: int,
        dt_s: float,
    ) -> None:
        self.p = p
        self.dt_s = dt_s
        self.direction = np.array([direction_in_world[0], direction_in_world[1], 0.0])
        self.direction /= np.linalg.norm(self.direction)
        self.quat = pivot_quat(self.direction)
        self.start_tick = onset_tick
        if model.opt.integrator != mujoco.mjtIntegrator.mjINT_EULER or not np.array_equal(
            model.opt.gravity, MUJOCO_GRAVITY_MPS2
        ):
            raise ModelError(
                "the pendulum's release is timed for MuJoCo's default integrator and gravity"
            )
        self.first_tick = onset_tick - swing(p, dt_s).ticks
        self.end_tick = NEVER
        bob_at_bottom = collision_point_in_world_m - p.radius_m * self.direction
        self.pivot_in_world_m = bob_at_bottom + np.array([0.0, 0.0, p.rod_length_m])
        self._mocap = int(model.body_mocapid[model.body(PIVOT_BODY).id])
        self._bob_body = model.body(BOB_BODY).id
        self._bob_geom = model.geom(BOB_GEOM).id
        self._qpos = int(model.joint(HINGE).qposadr[0])
        self._dof = int(model.joint(HINGE).dofadr[0])
        self._robot_geom = model.body_rootid[model.geom_bodyid] == robot_root
        self._catch_ticks = round(p.catch_after_s / dt_s)
        self._out = False  # released and not caught
        self._omega_rad_s = 0.0  # the hinge's speed at the last tick
        self.impulse_in_world_ns = np.zeros(3)
        self.peak_n = 0.0
        self.first_contact_tick: int | None = None
        self.last_contact_tick: int | None = None
        self.strikes = 0
        self.impact_speed_m_s = math.nan
        self._force_n = np.zeros(3)

    @property
    def start_s(self) -> float:
        """Onset (s of trial time), at its tick."""
        return self.start_tick * self.dt_s

    @property
    def nominal_impulse_ns(self) -> float:
        """The paper's measure: the bob's momentum at the lowest point, m sqrt(2 g h) (N s)."""
        return self.p.mass_kg * math.sqrt(2.0 * -MUJOCO_GRAVITY_MPS2[2] * self.p.drop_height_m)

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData, tick: int) -> np.ndarray:
        """Release, measure or catch the bob at this tick, before its step.

        Returns:
            The force the robot received from the bob in the last step, in world axes (N).
        """
        if tick == self.first_tick and self.p.drop_height_m > 0.0:
            self._release(data)
        elif self._out:
            self._measure(model, data, tick)
        return self._force_n

    def _release(self, data: mujoco.MjData) -> None:
        """Hang the pivot in its place and raise the bob to its release angle, at rest."""
        data.mocap_pos[self._mocap] = self.pivot_in_world_m
        data.mocap_quat[self._mocap] = self.quat
        data.qpos[self._qpos] = release_angle_rad(self.p)
        data.qvel[self._dof] = 0.0
        self._out = True

    def _measure(self, model: mujoco.MjModel, data: mujoco.MjData, tick: int) -> None:
        """Add the last step's bob-robot contact force; catch a bob clear for long enough."""
        force = bob_force_on_robot_n(model, data, self._bob_geom, self._robot_geom)
        self._force_n = force
        step = tick - 1  # the step whose contacts these are
        if force.any():
            if self.last_contact_tick is None or step - self.last_contact_tick > 1:
                self.strikes += 1
            if self.first_contact_tick is None:
                self.first_contact_tick = step
                self.impact_speed_m_s = self.p.rod_length_m * abs(self._omega_rad_s)
            self.last_contact_tick = step
            self.impulse_in_world_ns += force * self.dt_s
            self.peak_n = max(self.peak_n, float(np.linalg.norm(force)))
        self._omega_rad_s = float(data.qvel[self._dof])
        if (
            self.p.catch
            and self.last_contact_tick is not None
            and step - self.last_contact_tick >= self._catch_ticks
        ):
            self._park(data)
            self.end_tick = tick

    def _park(self, data: mujoco.MjData) -> None:
        """Take the bob away: hanging at rest below the parked pivot."""
        data.mocap_pos[self._mocap] = PARKED_PIVOT_IN_WORLD_M
        data.mocap_quat[self._mocap] = (1.0, 0.0, 0.0, 0.0)
        data.qpos[self._qpos] = 0.0
        data.qvel[self._dof] = 0.0
        self._out = False
        self._force_n = _NO_CONTACT_N

    def metrics(self) -> dict[str, float]:
        """The push as received (``PushMetrics``) and the pendulum's own (``PendulumMetrics``)."""
        first, last = self.first_contact_tick, self.last_contact_tick
        received = float(np.linalg.norm(self.impulse_in_world_ns))
        nominal = self.nominal_impulse_ns
        return {
            "push_start_s": self.start_s,
            "push_peak_n": self.peak_n,
            "push_impulse_ns": received,
            "pendulum_release_s": self.first_tick * self.dt_s,
            "pendulum_nominal_ns": nominal,
            "pendulum_received_ratio": received / nominal if nominal > 0.0 else math.nan,
            "pendulum_impact_speed_m_s": self.impact_speed_m_s,
            "pendulum_contact_start_s": math.nan if first is None else first * self.dt_s,
            "pendulum_contact_s": (
                math.nan if first is None or last is None else (last - first + 1) * self.dt_s
            ),
            "pendulum_strikes": float(self.strikes),
        }


_NO_CONTACT_N = np.zeros(3)
_NO_CONTACT_N.flags.writeable = False


def bob_force_on_robot_n(
    model: mujoco.MjModel, data: mujoco.MjData, bob_geom: int, robot_geom: np.ndarray
) -> np.ndarray:
    """The sum of the last step's contact forces of the bob on the robot, world axes (N).

    MuJoCo's contact frame has its normal from geom1 to geom2 and ``mj_contactForce`` gives
    the force geom1 exerts on geom2 in it.

    Args:
        model: The scene's model.
        data: Its data after a step.
        bob_geom: The bob's geom id.
        robot_geom: Per geom of the model, whether it is the robot's.

    Returns:
        The force (zero for a contact that pushes no more: a bob still inside the robot's
        geometry while they separate), or a shared read-only zero vector when there is none.
    """
    contact = data.contact
    geom1, geom2 = contact.geom1, contact.geom2
    rows = np.flatnonzero(
        ((geom1 == bob_geom) & robot_geom[geom2]) | ((geom2 == bob_geom) & robot_geom[geom1])
    )
    if not len(rows):
        return _NO_CONTACT_N
    total = np.zeros(3)
    wrench = np.zeros(6)
    for i in rows.tolist():
        mujoco.mj_contactForce(model, data, i, wrench)
        on_geom2 = contact.frame[i].reshape(3, 3).T @ wrench[:3]
        total += on_geom2 if geom1[i] == bob_geom else -on_geom2
    return total


def collision_point_in_world(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    body: int,
    p: PendulumConfig,
    direction: np.ndarray,
) -> np.ndarray | None:
    """Where a bob swung along ``direction`` meets the robot: the first surface a ray meets.

    The ray runs along the direction at the height of ``body``'s origin plus
    ``strike_height_m``, through that origin, over every geom but the rig's and the static
    ones (the floor).

    Returns:
        The point (m), or None if the ray meets nothing.
    """
    target = data.xpos[body] + np.array([0.0, 0.0, p.strike_height_m])
    start = target - RAY_START_M * direction
    geom = np.array([-1], dtype=np.int32)
    bob = model.body(BOB_BODY).id
    distance = mujoco.mj_ray(model, data, start, direction, None, False, bob, geom)
    return None if distance < 0.0 else start + distance * direction
