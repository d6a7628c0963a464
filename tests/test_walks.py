"""The unpushed walks of a sweep: cells that differ only in their push share one."""

from camctl.config import load_config
from camctl.sweep.walks import push_ticks, walk_groups


def _cell(*overrides):
    return tuple(overrides), load_config(list(overrides))


def test_cells_that_differ_only_in_their_push_share_one_walk_to_their_latest_push():
    cells = [
        _cell("push.step=3", "push.phase=0.1", "push.azimuth_deg=0"),
        _cell("push.step=3", "push.phase=0.1", "push.azimuth_deg=90"),
        _cell("push.step=3", "push.phase=0.5", "push.azimuth_deg=0"),
        _cell("controller=zmp_only", "push.step=3", "push.phase=0.5"),
    ]
    groups = walk_groups(cells)
    assert groups[0] is groups[1] is groups[2] and groups[3] is not groups[0]
    first, _, late, _ = (push_ticks(cfg) for _, cfg in cells)
    assert groups[0].onset_ticks == (first[0], late[0])  # each onset once, in order
    horizon = round(5.0 / 0.0005)  # sim.verdict.unpushed_horizon_s
    assert groups[0].end_tick == late[1] + horizon
    assert groups[0].simulated_s == groups[0].end_tick * 0.0005
    assert groups[3].onset_ticks == (late[0],)


def test_a_walk_never_runs_past_the_trial():
    (group,) = walk_groups([_cell("sim.duration_s=9", "sim.verdict.unpushed_horizon_s=30")])
    assert group.end_tick == round(9 / 0.0005)


def test_the_push_ticks_are_those_of_the_trials_push():
    from camctl.trial import Trial

    cfg = load_config(["push.step=4", "push.phase=0.3", "push.duration_s=0.2"])
    push = Trial(cfg).push
    assert push_ticks(cfg) == (push.start_tick, push.end_tick)
