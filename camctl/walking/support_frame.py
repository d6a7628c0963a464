"""The support-foot frame: where the plan's stance foot really is.

The authors express every walking quantity in the current support-foot frame, anchored at the
measured support ankle. When a swing foot lands a little off its plan, that frame moves with it,
so the references follow the real foot. camctl keeps its references in plan coordinates and
carries the same information as an offset: measured stance ankle minus planned stance ankle,
sampled when the stance foot changes and blended in over a short cubic (the authors smooth the
resulting CoM jump over 0.05 s).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from camctl.walking.swing import smoothstep

if TYPE_CHECKING:
    from camctl.sim.sensors import ModelState
    from camctl.walking.pattern import WalkingPattern


class SupportFrame:
    """Offset (x, y) from plan coordinates to the world, following the real stance foot.

    Args:
        blend_ticks: Ticks over which a new offset replaces the old one.
    """

    def __init__(self, blend_ticks: int) -> None:
        self.blend_ticks = max(1, blend_ticks)
        self.offset_m = np.zeros(2)
        self._from = np.zeros(2)
        self._to = np.zeros(2)
        self._stance = -1
        self._since = 0

    def reset(self) -> None:
        """No offset, no stance foot yet."""
        self.offset_m[:] = 0.0
        self._from[:] = 0.0
        self._to[:] = 0.0
        self._stance = -1
        self._since = 0

    def update(
        self, stance: int, measured_ankle_xy: np.ndarray, planned_ankle_xy: np.ndarray
    ) -> np.ndarray:
        """The offset for this tick; the returned array is reused.

        Args:
            stance: Stance foot of the current step (0 left, 1 right).
            measured_ankle_xy: Measured position of that foot's ankle (world).
            planned_ankle_xy: Its planned position (plan coordinates).
        """
        if stance != self._stance:
            self._stance = stance
            self._from[:] = self.offset_m
            np.subtract(measured_ankle_xy, planned_ankle_xy, out=self._to)
            self._since = 0
        self._since += 1
        blend = smoothstep(self._since / self.blend_ticks)
        np.add(self._from, blend * (self._to - self._from), out=self.offset_m)
        return self.offset_m

    def plan_frame(
        self, pattern: WalkingPattern, k: int, state: ModelState, com_out: np.ndarray
    ) -> PlanFrame:
        """Step 3: this tick's plan references and the measured CoM in plan coordinates.

        Plan coordinates are the world translated by this frame's offset (the measured stance
        ankle against the planned one), updated here.

        Args:
            pattern: The walking plan.
            k: The tick's index into it.
            state: This tick's model state.
            com_out: Where the CoM in plan coordinates is written (x, y; m).
        """
        stance = int(pattern.step_support[k])
        feet = pattern.feet_m[k]
        offset = self.update(stance, state.sole_pos_in_world_m[stance, :2], feet[stance, :2])
        np.subtract(state.com_in_world_m[:2], offset, out=com_out)
        return PlanFrame(k, int(pattern.support[k]), stance, feet, offset, com_out)


@dataclass(frozen=True, slots=True)
class PlanFrame:
    """This tick's place in the walking plan.

    Attributes:
        k: Tick index into the pattern.
        support: Support foot (0 left, 1 right) or DOUBLE_SUPPORT.
        stance: Support foot of the current step.
        feet: Planned ankle targets (2 feet x 3), plan coordinates (m).
        offset_m: Plan coordinates -> world: world = plan + offset (m, x and y).
        com: The measured CoM in plan coordinates (m, x and y).
    """

    k: int
    support: int
    stance: int
    feet: np.ndarray
    offset_m: np.ndarray
    com: np.ndarray
