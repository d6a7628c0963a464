"""Fall detection: pelvis too low, a non-sole geom on the floor, or the trunk tilted too far."""

from __future__ import annotations

import logging
import math

import mujoco

UNSTABLE_WARNINGS = [
    int(w)
    for w in (
        mujoco.mjtWarning.mjWARN_BADQPOS,
        mujoco.mjtWarning.mjWARN_BADQVEL,
        mujoco.mjtWarning.mjWARN_BADQACC,
    )
]
"""MuJoCo's warnings for a NaN, Inf or huge state, after which it resets the simulation."""
LOGGER = logging.getLogger("camctl.mujoco")


def route_mujoco_warnings() -> None:
    """Send MuJoCo's warnings to the ``camctl.mujoco`` logger instead of MUJOCO_LOG.TXT.

    MuJoCo's default handler prints and appends to MUJOCO_LOG.TXT in the current folder; a run
    writes nothing outside its run folder, and an unstable simulation is reported as the
    trial's outcome (``unstable``) instead.
    """
    mujoco.set_mju_user_warning(LOGGER.warning)


class FallDetector:
    """Decide, every tick, whether the robot has fallen.

    Args:
        model: The MuJoCo model.
        floor_geom: Geom id of the floor.
        sole_geoms: Geom ids allowed to touch the floor.
        pelvis_body: Body id of the pelvis.
        min_pelvis_height_m: A pelvis origin lower than this (world z) is a fall.
        max_trunk_tilt_deg: A pelvis z axis tilted more than this from vertical is a fall.
        non_sole_contact: Whether any non-sole geom of the robot touching the floor is a fall.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        floor_geom: int,
        sole_geoms: tuple[int, ...],
        pelvis_body: int,
        min_pelvis_height_m: float,
        max_trunk_tilt_deg: float,
        non_sole_contact: bool,
    ) -> None:
        allowed = {floor_geom, *sole_geoms}
        # Geom pairs whose contact is a non-sole geom on the floor (a few contacts per tick: a
        # set lookup per contact is cheaper than any array operation).
        robot = model.body_rootid[pelvis_body]  # a push rig's geoms are not the robot's
        others = [
            g
            for g in range(model.ngeom)
            if g not in allowed and model.body_rootid[model.geom_bodyid[g]] == robot
        ]
        self._forbidden = frozenset(
            pair for g in others for pair in ((floor_geom, g), (g, floor_geom))
        )
        self._pelvis = pelvis_body
        self._min_height = min_pelvis_height_m
        self._min_cos_tilt = math.cos(math.radians(max_trunk_tilt_deg))
        self._check_contacts = non_sole_contact
        self.reason = ""
        self._last_time_s = -math.inf

    def fallen(self, data: mujoco.MjData) -> bool:
        """Whether the current state is a fall; sets ``reason`` when it is.

        A simulation that went unstable (MuJoCo found a NaN, Inf or huge state and reset its
        data, time included) ends the trial too, with reason ``unstable``. MuJoCo's warning
        counters cost about 2 us to read, so they are read only when time did not advance (a
        reset) or after the first step; every other tick costs one comparison.
        """
        t_s, last_s = data.time, self._last_time_s
        self._last_time_s = t_s
        if (t_s <= last_s or last_s <= 0.0) and data.warning.number[UNSTABLE_WARNINGS].any():
            self.reason = "unstable"
            return True
        if data.xpos[self._pelvis, 2] < self._min_height:
            self.reason = "pelvis_low"
            return True
        if data.xmat[self._pelvis, 8] < self._min_cos_tilt:
            self.reason = "trunk_tilt"
            return True
        if self._check_contacts and data.ncon:
            forbidden = self._forbidden
            if any(tuple(pair) in forbidden for pair in data.contact.geom.tolist()):
                self.reason = "non_sole_contact"
                return True
        return False
