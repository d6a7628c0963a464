"""Early survival: the state back on the unpushed walk, compared check by check."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from camctl.sim.sensors import ModelState


@dataclass(frozen=True, slots=True)
class WalkState:
    """What an early survival compares at one check: the balance state, relative to the feet.

    Positions are taken from the midpoint of the two sole origins (world axes), so a walk that
    slid on the floor as a whole still compares equal; the upper body's pose is not compared
    (it returns to its initial pose slowly, in the null space of the CAM task).

    Attributes:
        positions_m: CP (x, y), CoM (x, y, z) and pelvis origin (x, y, z) from the feet's
            midpoint (z from the floor), and the left sole from the right (x, y) (m).
        com_vel_m_s: CoM velocity (x, y), world frame (m/s).
        cam_nms: Centroidal angular momentum, world axes (N m s).
    """

    positions_m: np.ndarray
    com_vel_m_s: np.ndarray
    cam_nms: np.ndarray

    @classmethod
    def of(cls, state: ModelState) -> WalkState:
        """A copy of the compared quantities of this tick's state."""
        soles = state.sole_pos_in_world_m[:, :2]
        mid = 0.5 * (soles[0] + soles[1])
        com, pelvis = state.com_in_world_m, state.base_pos_in_world_m
        positions = np.concatenate(
            (
                state.cp_in_world_m - mid,
                com[:2] - mid,
                com[2:],
                pelvis[:2] - mid,
                pelvis[2:],
                soles[0] - soles[1],
            )
        )
        return cls(positions, state.com_vel_in_world_m_s[:2].copy(), state.cam_in_world_nms.copy())

    def within(self, other: WalkState, tol_m: float, tol_m_s: float, tol_nms: float) -> bool:
        """Whether every compared quantity is within its tolerance of ``other``'s."""
        return (
            float(np.max(np.abs(self.positions_m - other.positions_m))) < tol_m
            and float(np.max(np.abs(self.com_vel_m_s - other.com_vel_m_s))) < tol_m_s
            and float(np.max(np.abs(self.cam_nms - other.cam_nms))) < tol_nms
        )


@dataclass(slots=True)
class UnpushedWalk:
    """A trial's walk without its push, at every check tick: what its pushed trials return to.

    Attributes:
        every_ticks: Ticks between two checks; entry i is tick ``i * every_ticks``.
        states: The recorded states, from tick 0 on.
    """

    every_ticks: int
    states: list[WalkState] = field(default_factory=list)

    def record(self, tick: int, state: ModelState) -> None:
        """Add the state of a check tick (ticks must come in order, none skipped)."""
        if tick != len(self.states) * self.every_ticks:
            raise ValueError(f"tick {tick} is not check {len(self.states)} of the walk")
        self.states.append(WalkState.of(state))

    def at(self, tick: int) -> WalkState | None:
        """The walk's state at a check tick, or None past its end."""
        index, rest = divmod(tick, self.every_ticks)
        return self.states[index] if rest == 0 and index < len(self.states) else None
