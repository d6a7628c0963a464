"""The early verdicts of a trial, checked every ``sim.verdict.check_every_s``."""

from __future__ import annotations

from typing import Protocol

import numpy as np

from camctl.sim.sensors import ModelState
from camctl.verdict.outcome import Outcome, Verdict
from camctl.verdict.params import VerdictConfig
from camctl.verdict.reach import cam_reach_m, outside_feet_m
from camctl.verdict.unpushed import UnpushedWalk, WalkState


class Pushing(Protocol):
    """What the judge reads of a push: the first tick after it (it may move, a bob's catch)."""

    @property
    def end_tick(self) -> int:
        """First tick after the push."""
        ...


class Judge:
    """Watch a trial for an early verdict: past recovery (fell) or back on its unpushed walk.

    Args:
        cfg: The verdict settings.
        dt_s: The tick (s).
        push: The push; the unpushed walk is compared from its ``end_tick`` on.
        feet_reach_m: Farthest a sole's edge is from its origin (m).
        cam_cap_nms: The CAM budget (N m s).
        weight_n: The robot's weight (N).
        omega_rad_s: The LIPM's natural frequency (rad/s).

    Attributes:
        every_ticks: Ticks between two checks (``check`` is called on their multiples).
        unpushed: The walk without the push, when known: it enables early survival.
        recording: The walk this trial records, when it is itself an unpushed walk.
        early: The early verdict, once reached.
    """

    def __init__(
        self,
        cfg: VerdictConfig,
        dt_s: float,
        push: Pushing,
        feet_reach_m: float,
        cam_cap_nms: float,
        weight_n: float,
        omega_rad_s: float,
    ) -> None:
        self.cfg = cfg
        self.dt_s = dt_s
        self.every_ticks = max(1, round(cfg.check_every_s / dt_s))
        self.push = push
        self.feet_reach_m = feet_reach_m
        self.cam_cap_nms = cam_cap_nms
        self.weight_n = weight_n
        self.omega_rad_s = omega_rad_s
        self.unpushed: UnpushedWalk | None = None
        self.recording: UnpushedWalk | None = None
        self.early: Verdict | None = None
        self._on_walk_since: int | None = None  # first tick of the current run on the walk
        self._last_tick = -1

    def check(self, tick: int, state: ModelState) -> Verdict | None:
        """The early verdict at a check tick (a multiple of ``every_ticks``), once reached.

        A tick already checked (a trial resumed where it stopped) is not checked again.
        """
        if tick <= self._last_tick:
            return self.early
        self._last_tick = tick
        if self.recording is not None:
            self.recording.record(tick, state)
        if self.early is None:
            self.early = self._past_recovery(tick, state) or self._back_on_walk(tick, state)
        return self.early

    def _past_recovery(self, tick: int, state: ModelState) -> Verdict | None:
        """A fall, if the CP is past recovery on either axis.

        Past recovery: farther outside the feet than the CAM can bring it back
        (``cam_reach_m``) plus ``past_recovery_margin_m``.
        """
        soles = state.sole_pos_in_world_m[:, :2]
        outside = outside_feet_m(state.cp_in_world_m, soles, self.feet_reach_m)
        cam = cam_reach_m(state.cam_in_world_nms, self.cam_cap_nms, self.weight_n, self.omega_rad_s)
        if np.any(outside > cam + self.cfg.past_recovery_margin_m):
            return Verdict(Outcome.FELL, tick * self.dt_s, "past_recovery")
        return None

    def _back_on_walk(self, tick: int, state: ModelState) -> Verdict | None:
        """A survival, once the state has stayed on the unpushed walk for the window."""
        if self.unpushed is None or tick < self.push.end_tick:
            return None
        walk = self.unpushed.at(tick)
        cfg = self.cfg
        if walk is None or not WalkState.of(state).within(
            walk, cfg.unpushed_m, cfg.unpushed_m_s, cfg.unpushed_nms
        ):
            self._on_walk_since = None
            return None
        if self._on_walk_since is None:
            self._on_walk_since = tick
        if (tick - self._on_walk_since) * self.dt_s < cfg.unpushed_window_s:
            return None
        return Verdict(Outcome.SURVIVED, tick * self.dt_s, "unpushed_walk")
