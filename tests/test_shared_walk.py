"""Controllers that differ only in an upper body at rest share one unpushed walk, exactly.

A CAM upper body with h_des = 0 at its initial pose commands that pose without solving
(``CamUpperBody.holds_at_rest``): each part's rest claim is checked against the part, the
stack's own solution there is zero, and the walk is zmp_only's bit for bit. A sweep then
simulates one walk for the three controllers, and a cell's trial from it equals the cell's
own trial from t = 0, time series and metrics; where the CAM is asked for in the walk, each
controller walks on its own.
"""

import pickle

import numpy as np
import pytest

from camctl.cam.controller import CamParts, CamUpperBody
from camctl.cam.tasks import CamTick
from camctl.cam.tasks.registry import PARTS
from camctl.config import load_config
from camctl.hqp import Task, solve_stack
from camctl.sweep.shared_walk import as_controller
from camctl.sweep.walks import push_ticks, walk_groups
from camctl.sweep.work import unpushed, unpushed_walk
from camctl.trial import Trial, run_trial

SCENARIO = ["push.start_s=1.0", "sim.duration_s=1.4", "walking.stand_s=0.5"]
CAM = ("qp_cam", "hqp_cam", "busy_arms")


def _walk(controller: str, ticks: int, *extra: str) -> Trial:
    cfg = unpushed(load_config([f"controller={controller}", *SCENARIO, *extra]))
    return Trial(cfg).run(until_tick=ticks)


@pytest.mark.parametrize("controller", CAM)
def test_at_rest_each_part_vanishes_as_it_claims_and_the_stack_solves_to_zero(controller):
    trial = _walk(controller, 1)
    upper = trial.controller.upper_body
    assert isinstance(upper, CamUpperBody)
    state, q_init = trial.measured.state, upper._setup.q_init_rad
    tick = CamTick(state, np.zeros(2), q_init)
    for name, make in PARTS.items():
        item = make(upper._setup).compute(tick)
        if isinstance(item, Task):
            assert not item.b.any(), name
        else:
            assert np.all(item.lb <= 0.0) and np.all(item.ub >= 0.0), name
    levels = upper.levels(CamParts(upper.part, tick), upper.params)
    solution = solve_stack(levels, solver="daqp", initvals=np.zeros(len(q_init)), workspace=[])
    assert not solution.x.any()  # exactly zero: what the rest tick returns
    assert upper.holds_at_rest(state)


@pytest.mark.parametrize("controller", CAM)
def test_an_unpushed_cam_walk_is_zmp_onlys_bit_for_bit_and_solves_nothing(controller):
    plain, cam = _walk("zmp_only", 2400), _walk(controller, 2400)
    assert np.array_equal(plain.data.qpos, cam.data.qpos)
    assert np.array_equal(plain.data.qvel, cam.data.qvel)
    assert plain.controller.cam_demand_tick is None is cam.controller.cam_demand_tick
    assert cam.controller.upper_body.solve_times_s == []


def test_a_walk_with_a_cam_demand_is_shared_with_no_cam_controller():
    walk = _walk("zmp_only", 200, "balance.cmp.margin_ratio=0.1")  # the ZMP saturates at once
    assert walk.controller.cam_demand_tick == 1
    demand = ["controller=hqp_cam", *SCENARIO, "balance.cmp.margin_ratio=0.1"]
    assert as_controller(walk, unpushed(load_config(demand))) is None  # only the demand differs
    other_push = ["controller=hqp_cam", *SCENARIO, "push.azimuth_deg=90", "push.start_s=1.2"]
    assert as_controller(_walk("zmp_only", 200), unpushed(load_config(other_push))) is not None
    other_foot = ["controller=hqp_cam", *SCENARIO, "robot.foot_scale=0.7"]
    assert as_controller(_walk("zmp_only", 200), unpushed(load_config(other_foot))) is None


def _cells(*extra: str) -> list[tuple[str, ...]]:
    """The three controllers, each with its own push: direction, and for hqp_cam the onset."""
    pushes = (("push.azimuth_deg=0",), ("push.azimuth_deg=90",), ("push.start_s=1.05",))
    return [
        (f"controller={c}", *SCENARIO, *push, *extra)
        for c, push in zip(("zmp_only", "qp_cam", "hqp_cam"), pushes, strict=True)
    ]


@pytest.mark.slow
@pytest.mark.parametrize("extra", [(), ("balance.cmp.margin_ratio=0.1",)])
def test_a_cell_from_a_walk_shared_by_three_controllers_equals_its_trial_from_zero(extra):
    # Without a CAM demand one walk serves all three; with one (a 10 % margin) each
    # controller's walk is its own. Either way each cell's trial equals its own from t = 0.
    cells = _cells(*extra)
    groups = walk_groups([(c, load_config(list(c))) for c in cells])
    group = groups[0][0]
    assert [g is group for g, _ in groups] == [True] * 3 and [m for _, m in groups] == [0, 1, 2]
    starts, walks = unpushed_walk(group.members, group.onset_ticks, group.end_tick)
    assert (walks[0] is walks[1] is walks[2]) == (not extra)
    group.walks = walks
    assert group.simulated_s == (3 if extra else 1) * group.end_tick * group.dt_s  # the cost
    assert group.onset_ticks == (2000, 2100)
    for overrides, held in zip(cells, starts, strict=True):
        cfg = load_config([*overrides, "push.force_n=300"])
        onset = push_ticks(cfg)[0]
        branched = pickle.loads(held[onset]).branch(cfg).run().result()
        scratch = run_trial(cfg)
        ts, ts0 = branched.timeseries, scratch.timeseries
        assert list(ts.columns) == list(ts0.columns)
        assert np.array_equal(ts.to_numpy(), ts0.to_numpy(), equal_nan=True), overrides[0]
        assert branched.metrics.pick(["peak_cp_error_m", "survived"]) == scratch.metrics.pick(
            ["peak_cp_error_m", "survived"]
        )
