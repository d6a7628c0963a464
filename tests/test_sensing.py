"""sensing.*: the latency, and each sensor's noise and bias as the controller sees them."""

import mujoco
import numpy as np
import pytest

from camctl.config import load_config
from camctl.sensing.delay import TorqueDelay
from camctl.sensing.measured import Measurement
from camctl.sensing.params import ChannelNoise, SensingConfig
from camctl.trial import Trial, run_trial
from tests.conftest import standing_data

SCENARIO = ["controller=zmp_only", "sim.duration_s=0.3", "walking.stand_s=0.2", "push=none"]


def test_the_ring_returns_the_command_of_k_ticks_ago_and_the_first_before_that():
    delay = TorqueDelay(3, 2)
    acting = [delay.delayed(np.array([t, -t], dtype=float)).copy() for t in range(10)]
    for t, torque in enumerate(acting):
        assert torque.tolist() == [max(0, t - 3), -max(0, t - 3)]


def test_in_a_trial_the_torque_of_tick_t_acts_at_tick_t_plus_k(monkeypatch):
    k = 4
    trial = Trial(load_config([*SCENARIO, f"sensing.delay_ticks={k}"]))
    computed, acting = [], []
    pd_torques = trial.pd.torques
    monkeypatch.setattr(
        trial.pd, "torques", lambda *a: computed.append(pd_torques(*a).copy()) or computed[-1]
    )
    step = mujoco.mj_step
    monkeypatch.setattr(mujoco, "mj_step", lambda m, d: acting.append(d.ctrl.copy()) or step(m, d))
    trial.run(until_tick=40)
    assert len(computed) == len(acting) == 40
    for t in range(40):
        np.testing.assert_array_equal(acting[t], computed[max(0, t - k)])
    assert not np.array_equal(computed[10], computed[20])  # the commands change: a real check


def test_ideal_sensing_hands_the_controller_the_exact_state():
    trial = Trial(load_config(SCENARIO))
    assert trial.measurement is None and trial.measured is trial.sensors


def _measurement(robot, seed=0, **channels) -> tuple[Measurement, mujoco.MjData]:
    data = standing_data(robot)
    return Measurement(SensingConfig(**channels), seed, robot, 0.0005, data), data


def _errors(robot, ticks, seed=0, **channels) -> np.ndarray:
    """Per tick, the encoder readings minus the true positions (ticks x joints)."""
    m, data = _measurement(robot, seed, **channels)
    adr = np.asarray(robot.joints.mj_qpos)
    return np.array([m.read(data).qpos[adr] - data.qpos[adr] for _ in range(ticks)])


def test_encoder_noise_and_bias_have_their_standard_deviations(robot):
    errors = _errors(robot, 3000, encoder_position_rad=ChannelNoise(noise=1e-3, bias=0.0))
    assert errors.std(axis=0).mean() == pytest.approx(1e-3, rel=0.02)
    assert abs(errors.mean()) < 1e-5
    biases = np.array(
        [_errors(robot, 1, s, encoder_position_rad=ChannelNoise(bias=2e-3))[0] for s in range(60)]
    )
    assert biases.std() == pytest.approx(2e-3, rel=0.05)
    constant = _errors(robot, 50, 7, encoder_position_rad=ChannelNoise(bias=2e-3))
    assert np.ptp(constant, axis=0).max() == 0.0  # a bias is drawn once per trial


def test_a_trials_draws_are_a_function_of_its_seed(robot):
    noisy = {"encoder_position_rad": ChannelNoise(noise=1e-3, bias=1e-3)}
    np.testing.assert_array_equal(_errors(robot, 20, 3, **noisy), _errors(robot, 20, 3, **noisy))
    assert not np.array_equal(_errors(robot, 20, 3, **noisy), _errors(robot, 20, 4, **noisy))


def test_the_imu_orientation_error_is_a_rotation_in_the_pelvis_frame(robot):
    m, data = _measurement(robot, 5, imu_orientation_rad=ChannelNoise(bias=0.01))
    half = 0.5  # a pelvis yawed by 1 rad: an error applied in the world frame would show
    data.qpos[3:7] = [np.cos(half), 0.0, 0.0, np.sin(half)]
    mujoco.mj_forward(robot.mj_model, data)
    rotations = []
    for _ in range(5):
        measured = m.read(data).qpos[3:7]
        rotation = np.zeros(3)
        mujoco.mju_subQuat(rotation, measured, data.qpos[3:7])  # measured = true (x) exp(rotation)
        rotations.append(rotation)
    assert np.ptp(rotations, axis=0).max() < 1e-15
    bias_rad = m._bias[0:3]  # the drawn bias of the orientation channel
    assert 0.0 < np.linalg.norm(bias_rad) < 0.05
    np.testing.assert_allclose(rotations[0], bias_rad, atol=1e-12)
    assert np.linalg.norm(m.readings.qpos[3:7]) == pytest.approx(1.0, abs=1e-12)


def test_ft_forces_and_moments_get_their_own_errors(robot):
    m, data = _measurement(
        robot, 2, ft_force_n=ChannelNoise(noise=1.0), ft_moment_nm=ChannelNoise(noise=1e-3)
    )
    deltas = np.array([m.read(data).sensordata - data.sensordata for _ in range(400)])
    for force, torque in zip(robot.ft_force_adr, robot.ft_torque_adr, strict=True):
        assert deltas[:, force : force + 3].std() == pytest.approx(1.0, rel=0.1)
        assert deltas[:, torque : torque + 3].std() == pytest.approx(1e-3, rel=0.1)


def test_the_gyro_error_is_on_the_pelvis_angular_velocity_alone(robot):
    m, data = _measurement(robot, 3, imu_angular_velocity_rad_s=ChannelNoise(bias=0.01))
    delta = m.read(data).qvel - data.qvel
    np.testing.assert_array_equal(delta[3:6], m._bias[3:6])  # the drawn bias of the channel
    assert np.all(delta[3:6] != 0.0) and np.all(np.delete(delta, [3, 4, 5]) == 0.0)


def test_ft_errors_reach_the_ft_channels_and_nothing_else(robot):
    m, data = _measurement(
        robot, 1, ft_force_n=ChannelNoise(noise=1.0), ft_moment_nm=ChannelNoise(noise=0.1)
    )
    delta = m.read(data).sensordata - data.sensordata
    ft = [
        a + i
        for pair in zip(robot.ft_force_adr, robot.ft_torque_adr, strict=True)
        for a in pair
        for i in range(3)
    ]
    assert np.all(delta[ft] != 0.0)
    assert np.all(np.delete(delta, ft) == 0.0)
    np.testing.assert_array_equal(m.readings.qpos, data.qpos)


def test_a_differentiated_velocity_follows_a_ramp_through_its_low_pass(robot):
    m, data = _measurement(robot, joint_velocity="difference", joint_velocity_cutoff_hz=50.0)
    adr, dof = np.asarray(robot.joints.mj_qpos), np.asarray(robot.joints.mj_dof)
    rate = np.linspace(-1.0, 1.0, len(adr))
    q0 = data.qpos[adr].copy()
    a = 2 * np.pi * 50.0 * 0.0005
    expected = np.zeros_like(rate)
    for t in range(400):
        data.qpos[adr] = q0 + rate * t * 0.0005
        measured = m.read(data).qvel[dof]
        expected = (expected + a * (rate if t else 0.0)) / (
            1 + a
        )  # the first sample: no difference
        np.testing.assert_allclose(measured, expected, atol=1e-9)
    np.testing.assert_allclose(measured, rate, atol=1e-6)


def test_with_noise_the_controller_reads_the_measurement_and_the_log_the_truth():
    cfg = load_config([*SCENARIO, "sensing.encoder_position_rad.bias=0.002"])
    trial = Trial(cfg).run(until_tick=50)
    adr = trial.robot.joints.mj_qpos
    exact = trial.sensors.read(trial.data).q_rad.copy()
    seen = trial.measured.read(trial.measurement.read(trial.data)).q_rad
    np.testing.assert_array_equal(exact, trial.data.qpos[adr])
    bias = trial.measurement._bias[6 : 6 + len(adr)]  # the encoders' drawn bias
    np.testing.assert_allclose(seen - exact, bias, atol=1e-15)
    assert np.abs(bias).min() > 0.0


def test_the_controller_holds_the_start_pose_it_measures(monkeypatch):
    import camctl.trial

    captured = []
    build = camctl.trial.make_controller
    monkeypatch.setattr(
        camctl.trial,
        "make_controller",
        lambda cfg, robot, q, n: captured.append(q) or build(cfg, robot, q, n),
    )
    trial = Trial(load_config([*SCENARIO, "sensing.encoder_position_rad.bias=0.002"]))
    truth = trial.data.qpos[trial.robot.joints.mj_qpos]
    bias = trial.measurement._bias[6 : 6 + len(truth)]
    np.testing.assert_allclose(captured[0], truth + bias, atol=1e-15)


@pytest.mark.slow
def test_a_noisy_trial_is_its_seeds_alone_and_a_branch_continues_its_stream():
    noisy = [
        *SCENARIO,
        "sensing=typical",
        "sim.duration_s=0.5",
        "push.start_s=0.3",
        "push.duration_s=0.05",
    ]
    a = run_trial(load_config([*noisy, "push.force_n=100"])).timeseries
    b = run_trial(load_config([*noisy, "push.force_n=100"])).timeseries
    c = run_trial(load_config([*noisy, "push.force_n=100", "sim.seed=1"])).timeseries
    assert a.equals(b) and not a.equals(c)
    base = Trial(load_config([*noisy, "push.force_n=0"])).run(until_tick=500)
    branched = base.branch(load_config([*noisy, "push.force_n=100"])).run().result().timeseries
    assert branched.equals(a)
