"""The unpushed walks of a sweep: cells that differ only in their push share one."""

from camctl.config import load_config
from camctl.sweep.walks import push_ticks, walk_groups


def _cell(*overrides):
    return tuple(overrides), load_config(list(overrides))


def test_cells_that_differ_only_in_push_and_upper_body_share_one_walk_to_their_latest_push():
    cells = [
        _cell("push.step=3", "push.phase=0.1", "push.azimuth_deg=0"),
        _cell("push.step=3", "push.phase=0.1", "push.azimuth_deg=90"),
        _cell("push.step=3", "push.phase=0.5", "push.azimuth_deg=0"),
        _cell("controller=zmp_only", "push.step=3", "push.phase=0.5"),
        _cell("controller=zmp_only", "push.step=3", "push.phase=0.1", "robot.foot_scale=0.7"),
    ]
    (a, m0), (b, m1), (c, m2), (d, m3), (e, m4) = walk_groups(cells)
    assert a is b is c is d and e is not a  # another foot walks otherwise
    assert (m0, m1, m2, m3, m4) == (0, 0, 0, 1, 0)  # hqp_cam's cells, then zmp_only's
    assert a.members == (cells[0][0], cells[3][0])
    first, _, late, _, _ = (push_ticks(cfg) for _, cfg in cells)
    assert a.onset_ticks == (first[0], late[0])  # each onset once, in order
    horizon = round(5.0 / 0.0005)  # sim.verdict.unpushed_horizon_s
    assert a.end_tick == late[1] + horizon
    assert a.simulated_s == a.end_tick * 0.0005
    assert e.onset_ticks == (first[0],)


def test_a_walk_never_runs_past_the_trial():
    ((group, _),) = walk_groups([_cell("sim.duration_s=9", "sim.verdict.unpushed_horizon_s=30")])
    assert group.end_tick == round(9 / 0.0005)


def test_the_push_ticks_are_those_of_the_trials_push():
    from camctl.trial import Trial

    cfg = load_config(["push.step=4", "push.phase=0.3", "push.duration_s=0.2"])
    push = Trial(cfg).push
    assert push_ticks(cfg) == (push.start_tick, push.end_tick)


def test_a_pendulum_cell_branches_before_the_release_of_its_highest_drop():
    from camctl.trial import Trial

    base = ["push=pendulum_paper", "walking=paper_timing", "sweep=pendulum"]
    cfg = load_config(base)
    releases = {
        h: Trial(load_config([*base, f"push.pendulum.drop_height_m={h}"])).push.first_tick
        for h in (cfg.sweep.lo, cfg.sweep.hi)
    }
    assert releases[cfg.sweep.hi] < releases[cfg.sweep.lo]  # a higher drop swings longer
    assert push_ticks(cfg, cfg.sweep)[0] == releases[cfg.sweep.hi]
    assert push_ticks(cfg)[0] == Trial(cfg).push.first_tick  # the cell's own drop, 0.33 m


def test_pendulums_of_different_rigs_walk_apart_and_of_different_drops_together():
    base = ("push=pendulum_paper", "walking=paper_timing")
    cells = [
        _cell(*base, "push.pendulum.drop_height_m=0.2"),
        _cell(*base, "push.pendulum.drop_height_m=0.5"),
        _cell(*base, "push.pendulum.mass_kg=20"),
        _cell("walking=paper_timing"),
    ]
    groups = [group for group, _ in walk_groups(cells)]
    assert groups[0] is groups[1]
    assert len({id(g) for g in groups}) == 3
