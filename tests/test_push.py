"""Pushes: profiles scaled by peak or impulse, directions by vector or azimuth, onsets by phase."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from camctl.config import load_config
from camctl.errors import ConfigError
from camctl.push import PROFILES, Push, horizontal_unit_vector
from camctl.walking.pattern import DOUBLE_SUPPORT, build_pattern

DT_S = 0.0005
PAPER_STEP_PHASE = ["push.step=3", f"push.phase={(7.5 - 6.43) / 1.1!r}"]
"""The paper's onset, 7.5 s, as a phase of step 3: 1.07 s after its lift-off at 6.43 s."""


def _push(overrides: list[str]) -> Push:
    cfg = load_config(overrides)
    return Push.from_config(cfg.push, cfg.walking, cfg.sim.dt_s, body=1)


def test_azimuth_180_is_exactly_the_papers_push_vector():
    paper = _push([])
    by_azimuth = _push(["push.azimuth_deg=180"])
    assert np.array_equal(by_azimuth.force_per_tick_in_world_n, paper.force_per_tick_in_world_n)
    assert np.array_equal(paper.force_per_tick_in_world_n[0], [-350.0, 0.0, 0.0])


@pytest.mark.parametrize("azimuth_deg", [0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0])
def test_an_azimuth_is_a_horizontal_unit_vector_counterclockwise_from_forward(azimuth_deg):
    u = horizontal_unit_vector(azimuth_deg)
    assert u[2] == 0.0 and math.isclose(np.linalg.norm(u), 1.0, rel_tol=1e-15)
    near = horizontal_unit_vector(azimuth_deg + 1e-6)  # the exact quarters join the formula
    assert np.abs(near - u).max() < 1e-7
    assert np.allclose(horizontal_unit_vector(azimuth_deg - 360.0), u, atol=1e-15)
    # 90 is +y (left): the cross product of forward and the direction points up.
    assert np.cross([1.0, 0.0, 0.0], u)[2] == pytest.approx(math.sin(math.radians(azimuth_deg)))


def test_the_onset_by_phase_resolves_to_the_tick_of_the_same_onset_in_seconds():
    assert _push(PAPER_STEP_PHASE).start_tick == _push(["push.start_s=7.5"]).start_tick == 15000
    cfg = load_config(["push.step=4", "push.phase=0.25"])
    assert (
        _push(["push.step=4", "push.phase=0.25"]).start_tick
        == _push([f"push.start_s={7.53 + 0.25 * 1.1!r}"]).start_tick
    )
    assert cfg.walking.step_start_s(3) == pytest.approx(7.3)


@pytest.mark.parametrize("step", [1, 4, 9])
def test_phase_0_is_the_lift_off_and_the_single_support_ends_at_ssp_over_the_step(step):
    cfg = load_config(["sim.duration_s=16"])
    w = cfg.walking
    n_ticks = round(cfg.sim.duration_s / DT_S)
    feet = np.array([[0.0, 0.1, 0.1], [0.0, -0.1, 0.1]])
    pattern = build_pattern(w, n_ticks, DT_S, feet, np.array([0.0, 0.0, 0.8]), 3.7)
    lift_off = _push([f"push.step={step}", "push.phase=0"]).start_tick
    touch_down = _push([f"push.step={step}", f"push.phase={w.ssp_s / w.step_s!r}"]).start_tick
    # Within a tick: the pattern compares times in floating point, the push rounds to ticks.
    assert pattern.support[lift_off - 1] == DOUBLE_SUPPORT != pattern.support[lift_off + 1]
    assert pattern.support[touch_down - 1] != DOUBLE_SUPPORT == pattern.support[touch_down + 1]
    assert pattern.step_index[lift_off] == step - 1  # counted from 1


@pytest.mark.parametrize("profile", sorted(PROFILES))
def test_a_push_given_by_impulse_applies_exactly_that_impulse(profile):
    push = _push([f"push.profile={profile}", "push.impulse_ns=35", "push.azimuth_deg=90"])
    assert push.impulse_in_world_ns == pytest.approx([0.0, 35.0, 0.0], abs=1e-12)
    assert len(push.force_per_tick_in_world_n) == 200


@pytest.mark.parametrize(
    ("profile", "impulse_over_peak_s"),
    [("rect", 0.1), ("half_sine", 0.2 / math.pi), ("ramp", 0.05)],
)
def test_a_push_given_by_peak_has_its_profiles_impulse(profile, impulse_over_peak_s):
    push = _push([f"push.profile={profile}", "push.force_n=300"])
    assert 300.0 * (1 - 5e-3) < push.peak_n <= 300.0  # sampled at mid-tick
    assert -push.impulse_in_world_ns[0] == pytest.approx(300.0 * impulse_over_peak_s, rel=1e-4)


def test_apply_writes_the_force_inside_the_window_and_clears_it_after():
    push = _push(["push.profile=ramp", "push.start_s=0.01", "push.duration_s=0.002"])
    data = SimpleNamespace(xfrc_applied=np.full((3, 6), 7.0))
    xfrc = data.xfrc_applied
    applied = [push.apply(None, data, tick)[0] for tick in range(18, 26)]
    assert applied == pytest.approx([0, 0, -43.75, -131.25, -218.75, -306.25, 0, 0])
    assert np.array_equal(xfrc[1], [0.0, 0.0, 0.0, 7.0, 7.0, 7.0])  # the torque is left alone
    assert np.array_equal(xfrc[0], [7.0] * 6)


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        (["push.step=17"], "push.step: must be a step of the plan, 1 to 16, got 17"),
        (["push.step=0"], "push.step: must be a finite number in [1, 200], got 0"),
        (["push.step=3", "push.phase=1"], "push.phase: must be a finite number in [0, 1)"),
        (["push.profile=square"], "push.profile: unknown name 'square'; choose one of: rect"),
        (["push.azimuth_deg=nan"], "push.azimuth_deg: must be a finite number"),
        (["push.impulse_ns=-1"], "push.impulse_ns: must be a finite number in [0, 10000]"),
        (["push.step=16", "push.phase=0.9"], "push.phase: the push starts at 21.72 s, after"),
        (["push.impulse_ns=30", "push.duration_s=0"], "push.duration_s: is 0, so push.impulse_ns"),
    ],
)
def test_bad_push_values_name_their_key(overrides, message):
    with pytest.raises(ConfigError) as error:
        load_config([*overrides, "sim.duration_s=21"])
    assert str(error.value).startswith(message)
