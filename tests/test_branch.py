"""A trial branched from the pre-push state equals the same trial run from t = 0."""

import numpy as np
import pytest

from camctl.config import load_config
from camctl.errors import ConfigError
from camctl.trial import Trial, run_trial

SCENARIO = ["controller=hqp_cam", "push.start_s=1.0", "sim.duration_s=1.6", "walking.stand_s=0.5"]


@pytest.mark.slow
def test_a_branched_trial_gives_the_same_time_series_as_one_run_from_zero():
    base = Trial(load_config([*SCENARIO, "push.force_n=0"])).run(until_tick=2000)
    pushes = (
        ["push.force_n=150"],
        ["push.force_n=400"],
        [
            "push.impulse_ns=20",
            "push.profile=half_sine",
            "push.azimuth_deg=90",
            "push.start_s=1.05",
        ],
    )
    for push in pushes:
        cfg = load_config([*SCENARIO, *push])
        branched = base.branch(cfg).run().result()
        scratch = run_trial(cfg)
        pd_equal = np.array_equal(
            branched.timeseries.to_numpy(), scratch.timeseries.to_numpy(), equal_nan=True
        )
        assert pd_equal
        assert branched.metrics["peak_cp_error_m"] == scratch.metrics["peak_cp_error_m"]
        applied_ns = branched.timeseries[["push_fx_n", "push_fy_n"]].abs().sum().max() * 0.005
        assert applied_ns == pytest.approx(branched.metrics["push_impulse_ns"], rel=0.1)
    # The checkpoint itself is untouched by its branches.
    assert base.tick == 2000
    assert base.result().timeseries[["push_fx_n", "push_fy_n", "push_fz_n"]].eq(0).all().all()


def test_a_branch_may_change_the_push_only():
    base = Trial(load_config([*SCENARIO, "push.force_n=0"])).run(until_tick=100)
    with pytest.raises(ConfigError, match="a branch may change the push and nothing else"):
        base.branch(load_config([*SCENARIO, "push.force_n=10", "robot.foot_scale=0.7"]))
    later = base.branch(load_config([*SCENARIO, "push.azimuth_deg=45", "push.start_s=1.2"]))
    assert later.push.start_tick == 2400
    assert later.tick == base.tick == 100


def test_no_branch_after_the_push_started():
    base = Trial(load_config([*SCENARIO, "push.force_n=0"])).run(until_tick=2100)
    with pytest.raises(ConfigError, match="before the branch point"):
        base.branch(load_config([*SCENARIO, "push.force_n=10"]))


@pytest.mark.slow
def test_a_trial_from_a_shared_unpushed_walk_equals_the_cells_own_trial_from_zero():
    from camctl.sweep.trial_log import KEPT_METRICS
    from camctl.sweep.walks import walk_groups
    from camctl.sweep.work import run_value, unpushed_walk

    cells = [(*SCENARIO, "push.azimuth_deg=90"), (*SCENARIO, "push.start_s=1.1")]
    (group, m0), (other, m1) = walk_groups([(c, load_config(list(c))) for c in cells])
    assert group is other and m0 == m1 == 0  # they differ only in the push: one walk
    starts, _ = unpushed_walk(group.members, group.onset_ticks, group.end_tick)
    for overrides, onset in zip(cells, group.onset_ticks, strict=True):
        branched = run_value(overrides, "push.force_n", 300.0, starts[0][onset])
        cfg = load_config([*overrides, "push.force_n=300"])
        scratch = run_trial(cfg).metrics.pick(KEPT_METRICS)
        kept = [k for k in KEPT_METRICS if k != "wall_time_s"]
        assert [branched[k] for k in kept] == pytest.approx([scratch[k] for k in kept], nan_ok=True)


def test_a_worker_unpickles_each_checkpoint_once_and_never_advances_it(monkeypatch):
    import pickle

    from camctl.sweep import work

    base = Trial(load_config([*SCENARIO, "push.force_n=0"])).run(until_tick=40)
    start = pickle.dumps(base)
    loads, unpickle = [], pickle.loads
    monkeypatch.setattr(work.pickle, "loads", lambda b: loads.append(1) or unpickle(b))
    monkeypatch.setattr(work, "_checkpoints", work.OrderedDict())
    first = work.checkpoint_of(start)
    assert work.checkpoint_of(start) is first and len(loads) == 1
    first.branch(load_config([*SCENARIO, "push.force_n=100"])).run(until_tick=60)
    assert work.checkpoint_of(start).tick == 40  # the branch ran, not the checkpoint
    for i in range(work.CHECKPOINTS_KEPT):  # others push it out, oldest first
        work.checkpoint_of(pickle.dumps(base.branch(load_config([*SCENARIO, f"push.force_n={i}"]))))
    work.checkpoint_of(start)
    assert len(loads) == 2 + work.CHECKPOINTS_KEPT


def test_a_trial_run_a_few_ticks_at_a_time_equals_one_run_and_skips_the_collection(monkeypatch):
    import gc

    from camctl.trial import FREEZE_MIN_TICKS

    cfg = load_config(["controller=stand", "push=none", "sim.duration_s=1"])
    whole = Trial(cfg).run(until_tick=FREEZE_MIN_TICKS + 60)
    collections = []
    collect = gc.collect
    monkeypatch.setattr(gc, "collect", lambda *a: collections.append(a) or collect(*a))
    stepped = Trial(cfg)
    for _ in range(60):
        stepped.run(until_tick=stepped.tick + 1)
    assert collections == []  # short runs do not collect (nor freeze) the heap
    stepped.run(until_tick=stepped.tick + FREEZE_MIN_TICKS)
    assert len(collections) == 1  # a long one does
    assert stepped.tick == whole.tick
    np.testing.assert_array_equal(stepped.data.qpos, whole.data.qpos)
    np.testing.assert_array_equal(stepped.data.qvel, whole.data.qvel)
