"""The unpushed walks of a sweep: one per set of cells that differ only in push and upper body.

A branched sweep simulates each such walk once, from t = 0, without any push: it yields every
cell's checkpoint at its push onset (the walk up to there does not depend on the push) and the
walk past the pushes that the early survival compares with (``camctl.verdict``). Cells whose
controllers differ only in the upper body share it where it is exactly theirs
(``shared_walk``): each distinct controller is a member of the group.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from camctl.cam.params import CamParams
from camctl.config import CamctlConfig, with_value
from camctl.push import resolve
from camctl.push.params import PushConfig
from camctl.schema import SweepConfig
from camctl.verdict.unpushed import UnpushedWalk


@dataclass(slots=True)
class WalkGroup:
    """Cells whose configurations differ only in ``push`` and the upper body, and their walk.

    Attributes:
        members: Overrides of the first cell of each distinct controller, in cell order (their
            push is replaced by none in the walk).
        onset_ticks: Every cell's push onset (tick), sorted, each once.
        end_tick: The walk's last tick: the latest push end plus ``sim.verdict
            .unpushed_horizon_s``, at most the trial's end.
        dt_s: The tick (s).
        starts: Once simulated, per member: onset tick -> the pickled trial at that tick.
        walks: Once simulated, per member: the recorded walk.
        submitted: Whether its simulation was handed to the workers.
        waiting_runs: The cells' runs waiting for it.
    """

    members: tuple[tuple[str, ...], ...]
    onset_ticks: tuple[int, ...]
    end_tick: int
    dt_s: float
    starts: list[dict[int, bytes]] | None = None
    walks: list[UnpushedWalk] | None = None
    submitted: bool = False
    waiting_runs: list[Any] = field(default_factory=list)

    @property
    def simulated_s(self) -> float:
        """The simulated time of its walks (s).

        One, and one more per member that walked on its own (its CAM was asked for; ``walks``
        then holds another object for it).
        """
        walks = len({id(w) for w in self.walks}) if self.walks else 1
        return walks * self.end_tick * self.dt_s


def push_ticks(cfg: CamctlConfig, search: SweepConfig | None = None) -> tuple[int, int]:
    """The first tick the push changes the walk (its checkpoint), and its nominal end.

    With a search, over the values it may give its key: the earliest first tick and the
    latest end of its bounds (a pendulum is released earlier the higher it is dropped).
    """
    if search is None:
        return resolve.push_ticks(cfg.push, cfg.walking, cfg.sim.dt_s)
    ticks = [push_ticks(with_value(cfg, search.key, v)) for v in (search.lo, search.hi)]
    return min(t[0] for t in ticks), max(t[1] for t in ticks)


def _walk_key(cfg: CamctlConfig) -> str:
    """What a cell's unpushed walk depends on, an upper body at rest aside.

    Everything but the push, the controller's name and its CAM parameters; and the push's
    scene. The configuration's repr (its dataclasses print every field, in order), without those.
    """
    controller = dataclasses.replace(cfg.controller, name="", cam=CamParams())
    bare = dataclasses.replace(cfg, push=PushConfig(), controller=controller)
    return repr(bare) + repr(cfg.push.scene)


def walk_groups(
    cells: list[tuple[tuple[str, ...], CamctlConfig]], search: SweepConfig | None = None
) -> list[tuple[WalkGroup, int]]:
    """Each cell's walk group and its member in it, in cell order (one group, one object).

    Args:
        cells: Each cell's overrides and configuration.
        search: The sweep's search, whose bounds may move the push (``push_ticks``).
    """
    by_walk: dict[str, list[int]] = {}
    for index, (_, cfg) in enumerate(cells):
        by_walk.setdefault(_walk_key(cfg), []).append(index)
    out: list[tuple[WalkGroup, int] | None] = [None] * len(cells)
    for indices in by_walk.values():
        cfgs = [cells[i][1] for i in indices]
        member_of: dict[str, int] = {}  # a controller's repr -> its member
        firsts = [i for i, cfg in zip(indices, cfgs, strict=True) if _new(member_of, cfg)]
        ticks = [push_ticks(cfg, search) for cfg in cfgs]
        first = cfgs[0]
        horizon = round(first.sim.verdict.unpushed_horizon_s / first.sim.dt_s)
        last = round(first.sim.duration_s / first.sim.dt_s)
        group = WalkGroup(
            members=tuple(cells[i][0] for i in firsts),
            onset_ticks=tuple(sorted({start for start, _ in ticks})),
            end_tick=min(last, max(end for _, end in ticks) + horizon),
            dt_s=first.sim.dt_s,
        )
        for i, cfg in zip(indices, cfgs, strict=True):
            out[i] = (group, member_of[repr(cfg.controller)])
    return [g for g in out if g is not None]


def _new(member_of: dict[str, int], cfg: CamctlConfig) -> bool:
    """Whether the cell's controller is new to the group (then numbered in ``member_of``)."""
    key = repr(cfg.controller)
    if key in member_of:
        return False
    member_of[key] = len(member_of)
    return True
