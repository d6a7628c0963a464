"""Early verdicts of real trials: they end a trial sooner with the outcome its full run has."""

import math

import pytest

from camctl.config import load_config
from camctl.sweep.walks import walk_groups
from camctl.sweep.work import run_value, unpushed_walk
from camctl.trial import run_trial

pytestmark = pytest.mark.slow

# The paper's push on hqp_cam (Table I: 357 N survived, 358 N fell), 6.5 s after it.
BASE = ("controller=hqp_cam", "sim.duration_s=14", "sim.verdict.unpushed_horizon_s=6")
SURVIVED_N, FELL_N = 340.0, 380.0


@pytest.fixture(scope="module", params=[True, False], ids=["early_stop", "to_the_end"])
def walk(request):
    """The cell's unpushed walk and checkpoint, for trials that stop early or run to the end."""
    overrides = (*BASE, f"sim.verdict.stop={request.param}")
    ((group, _),) = walk_groups([(overrides, load_config(list(overrides)))])
    starts, walks = unpushed_walk(group.members, group.onset_ticks, group.end_tick)
    return request.param, overrides, starts[0][group.onset_ticks[0]], walks[0]


@pytest.fixture(scope="module")
def outcomes(walk):
    stop, overrides, start, walked = walk
    return stop, {
        force: run_value(overrides, "push.force_n", force, start, walked)
        for force in (SURVIVED_N, FELL_N)
    }


def test_a_fall_is_known_past_recovery_before_the_robot_is_down(outcomes):
    stop, by_force = outcomes
    fell = by_force[FELL_N]
    assert fell["outcome"] == "fell" and fell["early_outcome"] == "fell"
    assert fell["push_start_s"] < fell["early_time_s"] < fell["push_start_s"] + 6.0
    if stop:  # the trial ended at the verdict
        assert fell["fall_reason"] == "past_recovery"
        assert fell["fall_time_s"] == fell["early_time_s"]
        assert fell["simulated_s"] == pytest.approx(fell["early_time_s"])
    else:  # the full trial fell later, as the fall detector saw it
        assert fell["fall_reason"] in {"pelvis_low", "trunk_tilt", "non_sole_contact"}
        assert fell["fall_time_s"] > fell["early_time_s"]


def test_a_survival_is_known_back_on_the_unpushed_walk_before_the_trial_ends(outcomes):
    stop, by_force = outcomes
    survived = by_force[SURVIVED_N]
    assert survived["outcome"] == "survived" and survived["early_outcome"] == "survived"
    assert survived["early_time_s"] < 13.0 and math.isnan(survived["fall_time_s"])
    assert survived["simulated_s"] == pytest.approx(survived["early_time_s"] if stop else 14.0)


def test_a_trial_that_ends_before_the_robot_falls_or_settles_is_undecided():
    # The example: zmp_only past its Table I threshold (343 N), cut at 9 s, used to
    # count as survived with its CP still 0.9 m off.
    m = run_trial(load_config(["controller=zmp_only", "push.force_n=350", "sim.duration_s=9"]))
    assert m.metrics.base.outcome == "undecided" and not m.metrics.base.survived
