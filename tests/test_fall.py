"""Fall detection: standing on the soles is not a fall; low, tilted or lying on the floor is."""

import math

import mujoco
import numpy as np
import pytest

from camctl.sim.fall import FallDetector


def _detector(robot, min_height_m=0.5, max_tilt_deg=45.0, non_sole_contact=True):
    return FallDetector(
        robot.mj_model,
        robot.floor_geom,
        robot.sole_geoms,
        robot.pelvis_body,
        min_height_m,
        max_tilt_deg,
        non_sole_contact=non_sole_contact,
    )


def _placed(robot, z_m, pitch_rad, axis=(0.0, 1.0, 0.0)):
    """MuJoCo data with the keyframe pose, the base at height z and rotated about a horizontal
    axis (pitch by default), after forward."""
    m = robot.mj_model
    d = mujoco.MjData(m)
    d.qpos[:] = robot.q_keyframe
    d.qpos[2] = z_m
    d.qpos[3:7] = [math.cos(pitch_rad / 2), *(math.sin(pitch_rad / 2) * np.array(axis))]
    mujoco.mj_forward(m, d)
    return d


AIR_M = 1.5
"""A base height at which the feet are well above the floor (the keyframe's is 0.93 m)."""


@pytest.mark.parametrize(("z_m", "fallen"), [(1.19, True), (1.21, False)])
def test_the_pelvis_height_is_compared_in_metres(robot, z_m, fallen):
    d = _placed(robot, z_m, 0.0)
    assert d.ncon == 0  # in the air: only the height can decide
    detector = _detector(robot, min_height_m=1.2)
    assert detector.fallen(d) is fallen
    assert detector.reason == ("pelvis_low" if fallen else "")


@pytest.mark.parametrize("axis", [(0.0, 1.0, 0.0), (1.0, 0.0, 0.0), (0.6, 0.8, 0.0)])
@pytest.mark.parametrize(("tilt_deg", "fallen"), [(29.0, False), (31.0, True), (-31.0, True)])
def test_the_trunk_tilt_is_compared_in_degrees_about_any_horizontal_axis(
    robot, axis, tilt_deg, fallen
):
    """Were 30 taken as radians (cos 30 rad = 0.15: up to 81 deg) or the tilt in radians
    compared to 30, a 31 deg tilt would pass."""
    d = _placed(robot, AIR_M, math.radians(tilt_deg), axis)
    detector = _detector(robot, min_height_m=-np.inf, max_tilt_deg=30.0)
    assert detector.fallen(d) is fallen
    assert detector.reason == ("trunk_tilt" if fallen else "")


def test_standing_on_the_soles_is_not_a_fall(robot):
    d = _placed(robot, robot.q_keyframe[2] - 0.002, 0.0)  # soles 2 mm into the floor
    assert d.ncon > 0  # the soles touch the floor
    assert not _detector(robot).fallen(d)


def test_a_low_pelvis_a_tilted_trunk_and_a_body_on_the_floor_are_falls(robot):
    low = _detector(robot)
    assert low.fallen(_placed(robot, 0.3, 0.0)) and low.reason == "pelvis_low"
    tilted = _detector(robot, min_height_m=-np.inf)
    assert tilted.fallen(_placed(robot, 1.5, math.radians(60))) and tilted.reason == "trunk_tilt"
    # Lying face down on the floor, with the height and tilt checks off: the contacts decide.
    lying = _detector(robot, min_height_m=-np.inf, max_tilt_deg=180.0)
    assert lying.fallen(_placed(robot, 0.12, math.radians(90)))
    assert lying.reason == "non_sole_contact"


def test_a_body_on_the_floor_is_no_fall_with_the_contact_check_off(robot):
    d = _placed(robot, 0.12, math.radians(90))
    off = _detector(robot, min_height_m=-np.inf, max_tilt_deg=180.0, non_sole_contact=False)
    assert d.ncon > 0 and not off.fallen(d) and off.reason == ""


def test_an_unstable_simulation_is_its_own_outcome_and_ends_the_trial(tmp_path, monkeypatch):
    """MuJoCo resets its data (time included) when the state blows up: the trial must stop at
    that tick, say ``unstable`` at the right time, and write no MUJOCO_LOG.TXT anywhere."""
    import numpy as np

    from camctl.config import load_config
    from camctl.trial import Trial

    monkeypatch.chdir(tmp_path)
    trial = Trial(load_config(["controller=zmp_only", "push=none", "sim.duration_s=0.5"]))
    trial.run(until_tick=200)
    trial.data.qvel[0] = np.nan  # the state blows up during tick 200's step
    result = trial.run().result()
    assert result.fall_reason == "unstable"
    assert result.metrics["survived"] is False
    assert result.metrics["fall_time_s"] == pytest.approx(201 * 0.0005)
    assert result.timeseries["t_s"].max() <= 0.1005
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("controller", ["stand", "zmp_only", "hqp_cam"])
def test_a_fall_on_the_first_tick_gives_metrics_not_an_error(controller):
    from camctl.config import load_config
    from camctl.trial import run_trial

    cfg = load_config([f"controller={controller}", "sim.fall.min_pelvis_height_m=0.9299"])
    result = run_trial(cfg)  # the pelvis starts at 0.92983 m
    assert result.fall_reason == "pelvis_low" and result.metrics["fall_time_s"] == 0.0
    assert len(result.timeseries) == 0
