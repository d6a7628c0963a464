"""The unpushed walks of a sweep: one per set of cells that differ only in their push.

A branched sweep simulates each such walk once, from t = 0, without any push: it yields every
cell's checkpoint at its push onset (the walk up to there does not depend on the push) and the
walk past the pushes that the early survival compares with (``camctl.verdict``).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from camctl.config import CamctlConfig, to_yaml
from camctl.push.params import PushConfig, onset_s
from camctl.verdict.unpushed import UnpushedWalk


@dataclass(slots=True)
class WalkGroup:
    """Cells whose configurations differ only in ``push``, and their shared unpushed walk.

    Attributes:
        overrides: Overrides of the first cell (its push is replaced by none in the walk).
        onset_ticks: Every cell's push onset (tick), sorted, each once.
        end_tick: The walk's last tick: the latest push end plus ``sim.verdict
            .unpushed_horizon_s``, at most the trial's end.
        dt_s: The tick (s).
        starts: Once simulated: onset tick -> the pickled trial at that tick.
        walk: Once simulated: the recorded walk.
        submitted: Whether its simulation was handed to the workers.
        waiting_runs: The cells' runs waiting for it.
    """

    overrides: tuple[str, ...]
    onset_ticks: tuple[int, ...]
    end_tick: int
    dt_s: float
    starts: dict[int, bytes] | None = None
    walk: UnpushedWalk | None = None
    submitted: bool = False
    waiting_runs: list[Any] = field(default_factory=list)

    @property
    def simulated_s(self) -> float:
        """The walk's simulated time (s)."""
        return self.end_tick * self.dt_s


def push_ticks(cfg: CamctlConfig) -> tuple[int, int]:
    """The push's first tick and the first tick after it, as ``Push.from_config`` places them."""
    dt_s = cfg.sim.dt_s
    start = round(onset_s(cfg.push, cfg.walking) / dt_s)
    return start, start + round(cfg.push.duration_s / dt_s)


def walk_groups(cells: list[tuple[tuple[str, ...], CamctlConfig]]) -> list[WalkGroup]:
    """The walk group of each cell, in cell order (cells of one group share the object).

    Args:
        cells: Each cell's overrides and configuration.
    """
    by_walk: dict[str, list[int]] = {}
    for index, (_, cfg) in enumerate(cells):
        by_walk.setdefault(to_yaml(dataclasses.replace(cfg, push=PushConfig())), []).append(index)
    groups: list[WalkGroup | None] = [None] * len(cells)
    for members in by_walk.values():
        cfgs = [cells[i][1] for i in members]
        ticks = [push_ticks(cfg) for cfg in cfgs]
        first = cfgs[0]
        horizon = round(first.sim.verdict.unpushed_horizon_s / first.sim.dt_s)
        last = round(first.sim.duration_s / first.sim.dt_s)
        group = WalkGroup(
            overrides=cells[members[0]][0],
            onset_ticks=tuple(sorted({start for start, _ in ticks})),
            end_tick=min(last, max(end for _, end in ticks) + horizon),
            dt_s=first.sim.dt_s,
        )
        for i in members:
            groups[i] = group
    return [g for g in groups if g is not None]
