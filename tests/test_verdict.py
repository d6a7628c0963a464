"""The verdicts: past recovery against the LIPM with CAM, the unpushed walk, the trial's end."""

import math
from types import SimpleNamespace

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


def test_the_cp_is_outside_the_feet_by_its_distance_to_their_grown_box_per_axis():
    reach = 0.2
    inside = outside_feet_m(np.array([0.05, 0.25]), SOLES, reach)  # the box reaches y 0.3
    assert inside.tolist() == [0.0, 0.0]
    assert outside_feet_m(np.array([-0.5, 0.0]), SOLES, reach) == pytest.approx([0.3, 0.0])
    assert outside_feet_m(np.array([0.5, -0.7]), SOLES, reach) == pytest.approx([0.3, 0.4])
    assert sole_reach_m(0.18, 0.12, 0.065) == pytest.approx(math.hypot(0.18, 0.065))


OMEGA, WEIGHT, CAP = 3.7, 924.0, 15.0


def _lipm_cp(outside_m: float, cam_nms, dt: float) -> np.ndarray:
    """A LIPM's CP (from the edge of the ZMP's region, the ZMP on it: the best it can do) under
    a CAM trajectory sampled every dt: xi' = omega (xi - dL/dt / (m g)), the CAM's CMP share
    taken in the helping direction."""
    xi = [outside_m]
    for i in range(1, len(cam_nms)):
        l_dot = (cam_nms[i] - cam_nms[i - 1]) / dt
        xi.append(xi[-1] + dt * OMEGA * (xi[-1] - l_dot / WEIGHT))
    return np.array(xi)


@pytest.mark.parametrize("fraction, caught", [(0.95, True), (1.05, False)])
def test_the_cam_reach_is_caught_by_the_fullest_swing_of_the_budget_and_no_farther(
    fraction, caught
):
    reach_x, _ = cam_reach_m(np.zeros(3), CAP, WEIGHT, OMEGA)
    assert reach_x == pytest.approx(2 * OMEGA * CAP / WEIGHT)
    dt = 1e-6
    swing = np.linspace(-CAP, CAP, 1001)  # -L_max to +L_max in 1 ms
    xi = _lipm_cp(fraction * reach_x, swing, dt)
    assert bool(xi[-1] <= 0.0) is caught  # back on the ZMP's side of the edge, the ZMP catches it


def test_no_cam_within_the_budget_brings_back_a_cp_past_the_reach():
    reach_x, _ = cam_reach_m(np.zeros(3), CAP, WEIGHT, OMEGA)
    rng = np.random.default_rng(0)
    dt, n = 1e-4, 30000  # 3 s
    for _ in range(20):  # random CAM within the budget: piecewise linear through random knots
        knots = rng.uniform(-CAP, CAP, 31)
        cam = np.interp(np.arange(n) * dt, np.linspace(0.0, n * dt, 31), knots)
        xi = _lipm_cp(1.02 * reach_x, cam, dt)
        assert xi.min() > 0.0 and xi[-1] > 1.0  # it never comes back, and diverges


def test_the_cam_reach_is_per_axis_and_grows_with_a_cam_above_the_budget():
    reach = cam_reach_m(np.array([0.0, 30.0, 0.0]), CAP, WEIGHT, OMEGA)
    # The CP's x moves with the CAM about y (30 N m s now, above the budget), its y about x.
    assert reach == pytest.approx([2 * OMEGA * 30.0 / WEIGHT, 2 * OMEGA * CAP / WEIGHT])


def _state(cp=(0.0, 0.0), slid_m=0.0) -> ModelState:
    """A state with the CP at ``cp`` from the feet; the whole robot slid ``slid_m`` along x."""
    shift = np.array([slid_m, 0.0, 0.0])
    return ModelState(
        t_s=0.0,
        cam_in_world_nms=np.zeros(3),
        cp_in_world_m=np.array(cp, dtype=float) + shift[:2],
        com_in_world_m=np.array([0.0, 0.0, 0.7]) + shift,
        base_pos_in_world_m=np.array([0.0, 0.0, 0.9]) + shift,
        sole_pos_in_world_m=np.array([[0.0, 0.1, 0.0], [0.0, -0.1, 0.0]]) + shift,
    )


CFG = VerdictConfig(
    check_every_s=0.01, unpushed_window_s=0.1, unpushed_m=0.02, past_recovery_margin_m=0.3
)


def _judge() -> Judge:
    """Feet 0.2 m in reach, no CAM budget: the recovery limit is the 0.3 m margin."""
    return Judge(
        CFG,
        0.005,
        SimpleNamespace(end_tick=10),
        feet_reach_m=0.2,
        cam_cap_nms=0.0,
        weight_n=WEIGHT,
        omega_rad_s=OMEGA,
    )


def test_a_cp_past_the_recovery_limit_is_an_early_fall_and_stays_one():
    judge = _judge()
    assert judge.every_ticks == 2
    assert judge.check(0, _state(cp=(-0.49, -0.59))) is None  # 0.29 m outside on x and on y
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
