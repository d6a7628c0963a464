"""The verdicts: past recovery against the LIPM with CAM, the unpushed walk, the trial's end."""

import math

import numpy as np
import pandas as pd
import pytest

from camctl.sim.sensors import ModelState
from camctl.verdict.judge import Judge
from camctl.verdict.outcome import Outcome, Verdict
from camctl.verdict.params import VerdictConfig
from camctl.verdict.reach import cam_reach_m, outside_feet_m, sole_reach_m
from camctl.verdict.settled import final_outcome, settled_at_end
from camctl.verdict.unpushed import UnpushedWalk

SOLES = np.array([[0.0, 0.1], [0.0, -0.1]])  # left, right sole origins (x, y)


def test_the_cp_is_outside_the_feet_by_its_distance_to_their_grown_box():
    reach = 0.2
    assert outside_feet_m(np.array([0.05, 0.25]), SOLES, reach) == 0.0  # inside, at y 0.3 max
    assert outside_feet_m(np.array([-0.5, 0.0]), SOLES, reach) == pytest.approx(0.3)
    assert outside_feet_m(np.array([0.5, -0.7]), SOLES, reach) == pytest.approx(
        math.hypot(0.3, 0.4)
    )
    assert sole_reach_m(0.18, 0.12, 0.065) == pytest.approx(math.hypot(0.18, 0.065))


def _lipm_cp_after_cam_swing(outside_m: float, l_max: float, omega: float, mg: float) -> float:
    """A LIPM's CP after the CAM swings from -L_max to +L_max in 1 ms, the ZMP at the edge (0).

    CMP p = z + dL/dt / (m g): the CP xi' = omega (xi - p), integrated in 1 us steps.
    """
    dt, swing_s = 1e-6, 1e-3
    xi = outside_m
    for _ in range(round(swing_s / dt)):
        p = 2.0 * l_max / swing_s / mg
        xi += dt * omega * (xi - p)
    return xi


@pytest.mark.parametrize("fraction, caught", [(0.95, True), (1.05, False)])
def test_the_cam_reach_is_as_far_outside_as_the_cam_budget_can_bring_the_cp_back(fraction, caught):
    omega, mass, g, cap = 3.7, 100.0, 9.81, 15.0
    reach = cam_reach_m(cap, mass, omega, g)
    assert reach == pytest.approx(2 * omega * cap / (mass * g))
    xi = _lipm_cp_after_cam_swing(fraction * reach, cap, omega, mass * g)
    # Back on the ZMP's side of the edge, the ZMP catches it; still outside, it diverges.
    assert (xi <= 0.0) is caught


def _state(cp=(0.0, 0.0), slid_m=0.0) -> ModelState:
    """A state with the CP at ``cp`` from the feet; the whole robot slid ``slid_m`` along x."""
    shift = np.array([slid_m, 0.0, 0.0])
    return ModelState(
        t_s=0.0,
        cp_in_world_m=np.array(cp, dtype=float) + shift[:2],
        com_in_world_m=np.array([0.0, 0.0, 0.7]) + shift,
        base_pos_in_world_m=np.array([0.0, 0.0, 0.9]) + shift,
        sole_pos_in_world_m=np.array([[0.0, 0.1, 0.0], [0.0, -0.1, 0.0]]) + shift,
    )


CFG = VerdictConfig(check_every_s=0.01, settled_window_s=0.1, unpushed_m=0.02)


def _judge(limit_m=0.3) -> Judge:
    return Judge(CFG, dt_s=0.005, push_end_tick=10, feet_reach_m=0.2, recovery_limit_m=limit_m)


def test_a_cp_past_the_recovery_limit_is_an_early_fall_and_stays_one():
    judge = _judge(limit_m=0.3)
    assert judge.every_ticks == 2
    assert judge.check(0, _state(cp=(-0.49, 0.0))) is None  # 0.29 m outside
    verdict = judge.check(2, _state(cp=(-0.51, 0.0)))
    assert verdict == Verdict(Outcome.FELL, 0.01, "past_recovery")
    assert judge.check(4, _state()) is verdict  # the first verdict stands


def _walk(n: int) -> UnpushedWalk:
    walk = UnpushedWalk(every_ticks=2)
    for i in range(n):
        walk.record(2 * i, _state())
    return walk


def test_the_state_back_on_the_unpushed_walk_for_the_window_is_an_early_survival():
    judge = _judge()
    judge.unpushed = _walk(40)
    verdicts = {
        tick: judge.check(tick, _state(cp=(0.05 if tick < 20 else 0.01, 0.0), slid_m=0.04))
        for tick in range(0, 80, 2)
    }
    # On the walk from tick 20 (the CP within 0.02 m of the walk's, from the feet, which slid
    # 4 cm); the window is 0.1 s = 20 ticks.
    assert all(verdicts[t] is None for t in range(0, 40, 2))
    assert verdicts[40] == Verdict(Outcome.SURVIVED, 0.2, "unpushed_walk")


def test_leaving_the_walk_restarts_the_window_and_no_verdict_comes_before_the_push_ends():
    judge = _judge()
    judge.unpushed = _walk(40)
    for tick in range(0, 30, 2):  # on the walk from the start, but the push ends at tick 10
        assert judge.check(tick, _state()) is None
    assert judge.check(30, _state(cp=(0.0, 0.03))) is None  # off the walk: the window restarts
    assert all(judge.check(t, _state()) is None for t in range(32, 52, 2))
    assert judge.check(52, _state()).outcome is Outcome.SURVIVED
    beyond = _judge()
    beyond.unpushed = _walk(5)  # the walk ends at tick 8: nothing to compare with after it
    assert all(beyond.check(t, _state()) is None for t in range(0, 80, 2))


def test_a_walk_records_only_its_check_ticks_in_order():
    walk = _walk(3)
    assert walk.at(4) is walk.states[2] and walk.at(5) is None and walk.at(6) is None
    with pytest.raises(ValueError, match="tick 8 is not check 3"):
        walk.record(8, _state())


def _series(errors_m: list[float]) -> pd.DataFrame:
    t = np.arange(len(errors_m)) * 0.1
    return pd.DataFrame(
        {"t_s": t, "cp_x_m": errors_m, "cp_y_m": 0.0, "cp_ref_x_m": 0.0, "cp_ref_y_m": 0.0}
    )


def test_a_trial_ends_settled_only_if_its_cp_error_stayed_small_over_the_last_window():
    assert settled_at_end(_series([0.5, 0.5, 0.01, 0.02, 0.01]), 0.2, 0.05)
    assert not settled_at_end(_series([0.5, 0.5, 0.06, 0.02, 0.01]), 0.2, 0.05)
    assert not settled_at_end(_series([]), 0.2, 0.05)


@pytest.mark.parametrize(
    "fell, stopped_by, reached_end, settled, expected",
    [
        (True, None, False, False, Outcome.FELL),
        (False, Verdict(Outcome.SURVIVED, 9.0, "unpushed_walk"), False, False, Outcome.SURVIVED),
        (False, Verdict(Outcome.FELL, 9.0, "past_recovery"), False, True, Outcome.FELL),
        (False, None, True, True, Outcome.SURVIVED),
        (False, None, True, False, Outcome.UNDECIDED),  # the end came before it settled
        (False, None, False, True, Outcome.UNDECIDED),  # stopped short of its end
    ],
)
def test_the_final_outcome(fell, stopped_by, reached_end, settled, expected):
    assert final_outcome(fell, stopped_by, reached_end, settled) is expected
