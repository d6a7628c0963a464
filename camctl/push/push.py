"""A push resolved to ticks: the force on a body at each tick of its window (``xfrc_applied``).

The window is counted in ticks, not compared in floating-point seconds, so a push of 0.1 s at
2 kHz acts for exactly 200 ticks. The profile is sampled at the middle of each tick; a push
given by impulse is scaled so that the applied impulse (the sum of force x dt) is exactly it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from camctl.push.params import PushConfig, direction_in_world, onset_s
from camctl.push.registry import PROFILES
from camctl.walking.plan import WalkingParams

if TYPE_CHECKING:
    import mujoco

_NO_FORCE_N = np.zeros(3)
_NO_FORCE_N.flags.writeable = False


@dataclass(frozen=True, slots=True)
class Push:
    """The force, in world axes, applied at a body's centre of mass at each tick of a window.

    Attributes:
        force_per_tick_in_world_n: Force (N) at each tick of the window, shape (ticks, 3).
        start_tick: First tick the push acts on.
        dt_s: Tick length (s).
        body: MuJoCo body id it acts on.
    """

    force_per_tick_in_world_n: np.ndarray
    start_tick: int
    dt_s: float
    body: int

    @classmethod
    def from_config(cls, push: PushConfig, walking: WalkingParams, dt_s: float, body: int) -> Push:
        """The push ``push.*`` configures, at ticks of ``dt_s``, its onset resolved on the plan."""
        ticks = round(push.duration_s / dt_s)
        shape = PROFILES[push.profile]((np.arange(ticks) + 0.5) / ticks)
        if push.impulse_ns is None:
            peak_n = push.force_n
        else:
            applied = float(shape.sum()) * dt_s  # impulse of a unit-peak push (N s per N)
            peak_n = push.impulse_ns / applied if applied > 0.0 else 0.0
        force = np.outer(peak_n * shape, direction_in_world(push))
        force.flags.writeable = False
        return cls(force, round(onset_s(push, walking) / dt_s), dt_s, body)

    @property
    def first_tick(self) -> int:
        """The first tick the push changes the simulation: its start."""
        return self.start_tick

    @property
    def end_tick(self) -> int:
        """First tick after the push."""
        return self.start_tick + len(self.force_per_tick_in_world_n)

    @property
    def start_s(self) -> float:
        """Onset (s of trial time), at its tick."""
        return self.start_tick * self.dt_s

    @property
    def impulse_in_world_ns(self) -> np.ndarray:
        """The applied impulse, the sum of force x dt over the window (N s)."""
        return self.force_per_tick_in_world_n.sum(axis=0) * self.dt_s

    @property
    def peak_n(self) -> float:
        """The largest force magnitude of any tick (N)."""
        if not len(self.force_per_tick_in_world_n):
            return 0.0
        return float(np.linalg.norm(self.force_per_tick_in_world_n, axis=1).max())

    def metrics(self) -> dict[str, float]:
        """The push as resolved: onset (s), peak force (N), impulse magnitude (N s)."""
        return {
            "push_start_s": self.start_s,
            "push_peak_n": self.peak_n,
            "push_impulse_ns": float(np.linalg.norm(self.impulse_in_world_ns)),
        }

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData, tick: int) -> np.ndarray:
        """Write the push into MuJoCo's ``xfrc_applied`` for this tick (``model`` is unused).

        Returns:
            The force applied at this tick in world axes (N), read-only, for logging.
        """
        k = tick - self.start_tick
        force = (
            self.force_per_tick_in_world_n[k]
            if 0 <= k < len(self.force_per_tick_in_world_n)
            else _NO_FORCE_N
        )
        data.xfrc_applied[self.body, 0:3] = force
        return force
