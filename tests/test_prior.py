"""The expected threshold of a cell from its done neighbours, and what it saves a search."""

from pathlib import Path

import pandas as pd
import pytest

from camctl.sweep.prior import expected_threshold
from camctl.sweep.search import ThresholdSearch

REPORTS = Path(__file__).parents[1] / "reports"


def _cell(controller, foot):
    return (("controller", controller), ("robot.foot_scale", foot))


def test_a_grid_that_scales_by_axis_is_predicted_exactly_from_one_neighbour_and_a_pair():
    known = {_cell("a", 1.0): 300.0, _cell("b", 1.0): 330.0, _cell("a", 0.7): 210.0}
    # b at 0.7 from b at 1.0 (x 210/300) and from a at 0.7 (x 330/300): both 231.
    assert expected_threshold(_cell("b", 0.7), known) == pytest.approx(231.0)


def test_without_a_known_ratio_a_neighbour_predicts_its_own_threshold():
    assert expected_threshold(_cell("b", 1.0), {_cell("a", 1.0): 300.0}) == 300.0
    assert expected_threshold(_cell("b", 0.7), {_cell("a", 1.0): 300.0}) is None  # two axes off
    assert expected_threshold(_cell("a", 1.0), {}) is None


def _trials(
    table: pd.DataFrame, axes, lo, hi, resolution, guessing: bool, reuse: bool = False
) -> list[int]:
    """Each cell's trials in grid order against its committed threshold (monotone outcomes),
    each search guessing from the cells before it (all of them done)."""
    cells = [tuple((k, row[k]) for k in axes) for _, row in table.iterrows()]
    truth = dict(zip(cells, table["max_force_n"], strict=True))
    known: dict = {}
    counts = []
    for cell in cells:
        guess = expected_threshold(cell, known) if guessing else None
        step = 0.04 * guess if guess is not None else 0.0
        search = ThresholdSearch(
            lo, hi, resolution, 1, 0.7, True, (5.0, 10.0), guess, step, reuse_neighbourhood=reuse
        )
        n = 0
        while values := search.next_round():
            search.tell(values, [v <= truth[cell] for v in values])
            n += len(values)
        assert search.result.max_survived == truth[cell]
        assert search.result.min_fallen == truth[cell] + resolution
        known[cell] = truth[cell]
        counts.append(n)
    return counts


@pytest.mark.parametrize(
    "folder, axes, lo, hi, resolution",
    [
        ("atlas", ["controller", "push.step", "push.phase", "push.azimuth_deg"], 30, 800, 2.0),
        ("paper/table1", ["controller", "robot.foot_scale"], 150, 600, 1.0),
    ],
)
def test_guessing_finds_every_committed_threshold_in_fewer_trials(folder, axes, lo, hi, resolution):
    table = pd.read_csv(REPORTS / folder / "table.csv")
    blind = _trials(table, axes, lo, hi, resolution, guessing=False)
    assert blind == table["trials"].tolist()  # the committed search, trial for trial
    guessed = _trials(table, axes, lo, hi, resolution, guessing=True)
    assert sum(guessed) < 0.9 * sum(blind)
    reused = _trials(table, axes, lo, hi, resolution, guessing=True, reuse=True)
    assert sum(reused) <= 0.95 * sum(guessed)  # trials 5-10 N out stand for the 5 N checks
