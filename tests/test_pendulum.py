"""The pendulum push: its release timing, its contact's restitution, the impulse it delivers."""

import copy
import itertools
import math

import mujoco
import numpy as np
import pytest
from scipy.special import ellipk

from camctl.config import load_config
from camctl.errors import ConfigError
from camctl.push.pendulum import NEVER, PendulumPush
from camctl.push.pendulum_params import PendulumConfig
from camctl.push.pendulum_rig import (
    BOB_BODY,
    MUJOCO_GRAVITY_MPS2,
    add_rig,
    rig_alone,
    simulate_swing,
)
from camctl.push.restitution import damping_ratio_for, ideal_restitution, measured_restitution
from camctl.trial import Trial

DT_S = 0.0005
GRAVITY_MPS2 = -MUJOCO_GRAVITY_MPS2[2]  # the scene's (m/s^2)
STANDING = ["controller=zmp_only", "sim.log_every=1", "push=pendulum_paper", "push.step=null"]
"""A pendulum struck while the robot stands, before its walk (the swing takes 0.52 s)."""


def _bob_velocity_in_world(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """The bob centre's linear velocity (m/s), from a copy: ``data`` is left as it is."""
    scratch = copy.copy(data)
    mujoco.mj_forward(model, scratch)
    v = np.zeros(6)
    bob = model.body(BOB_BODY).id
    mujoco.mj_objectVelocity(model, scratch, mujoco.mjtObj.mjOBJ_BODY, bob, v, 0)
    return v[3:]


@pytest.mark.parametrize("drop_height_m", [0.1, 0.33, 1.2])
def test_the_swing_alone_takes_a_physical_pendulums_quarter_period(drop_height_m):
    p = PendulumConfig(drop_height_m=drop_height_m)
    swing = simulate_swing(p, DT_S)
    about_pivot = p.mass_kg * p.rod_length_m**2 + 0.4 * p.mass_kg * p.radius_m**2  # kg m^2
    theta0 = math.acos(1.0 - drop_height_m / p.rod_length_m)
    quarter_s = math.sqrt(about_pivot / (p.mass_kg * GRAVITY_MPS2 * p.rod_length_m)) * ellipk(
        math.sin(theta0 / 2.0) ** 2
    )
    # To the nearest tick, plus the phase error of MuJoCo's semi-implicit Euler over 1000 ticks.
    assert abs(swing.ticks - quarter_s / DT_S) <= 1.5
    rigid = math.sqrt(
        2 * GRAVITY_MPS2 * drop_height_m * p.mass_kg * p.rod_length_m**2 / about_pivot
    )
    assert swing.speed_m_s == pytest.approx(rigid, rel=2e-3)
    assert swing.speed_m_s == pytest.approx(math.sqrt(2 * GRAVITY_MPS2 * drop_height_m), rel=1e-2)


@pytest.mark.parametrize("azimuth_deg", [180.0, 60.0])
def test_released_alone_the_bob_passes_the_collision_point_at_the_onset(azimuth_deg):
    p = PendulumConfig()
    model, _ = rig_alone(p, DT_S)
    data = mujoco.MjData(model)
    angle = math.radians(azimuth_deg)
    direction = np.array([math.cos(angle), math.sin(angle), 0.0])
    point = np.array([0.3, -0.2, 0.9])
    push = PendulumPush(p, direction, 2000, model, point, robot_root=-1, dt_s=DT_S)
    bob = model.body(BOB_BODY).id
    states = []  # (height, tick, speed, position) of each tick's state
    for tick in range(2100):
        push.apply(model, data, tick)
        mujoco.mj_step(model, data)
        speed = float(np.linalg.norm(_bob_velocity_in_world(model, data)))
        states.append((float(data.xpos[bob, 2]), tick + 1, speed, data.xpos[bob].copy()))
    swung = states[push.first_tick :]  # from the release on (the bob waits at the origin)
    _, tick, speed, position = min(swung, key=lambda s: s[0])
    assert abs(tick - push.start_tick) <= 1
    assert speed == pytest.approx(math.sqrt(2 * GRAVITY_MPS2 * p.drop_height_m), rel=1e-2)
    assert np.allclose(position, point - p.radius_m * direction, atol=1e-3)


def test_the_restitution_is_a_linear_spring_dampers_only_at_low_damping():
    p = PendulumConfig()
    for zeta, apart in ((0.1, False), (0.2, False), (0.7, True), (1.0, True)):
        gap = abs(measured_restitution(p, [0.005, zeta], DT_S) - ideal_restitution(zeta))
        assert (gap > 0.1) is apart, (zeta, gap)


def test_the_restitution_falls_with_the_damping_ratio_and_is_calibrated():
    p = PendulumConfig()
    e = [measured_restitution(p, [0.005, z], DT_S) for z in (0.05, 0.1, 0.2, 0.5, 1.0)]
    assert all(a > b for a, b in itertools.pairwise(e))
    assert e[-1] < 0.2  # critical damping: close to a dead hit
    for wanted in (0.3, 0.5, 0.7):
        zeta = damping_ratio_for(wanted, p, DT_S)
        assert measured_restitution(p, [0.005, zeta], DT_S) == pytest.approx(wanted, abs=0.01)
    with pytest.raises(ValueError, match="outside what this contact gives"):
        damping_ratio_for(0.99, p, DT_S)


def _standing_trial(extra: list[str]) -> Trial:
    return Trial(load_config([*STANDING, "push.start_s=0.75", "sim.duration_s=1.5", *extra]))


def test_the_impulse_received_is_the_bobs_momentum_change_and_is_logged():
    trial = _standing_trial([])
    push, model, data = trial.push, trial.robot.mj_model, trial.data
    trial.run(until_tick=push.start_tick - 40)
    velocity = {}  # the bob's, in the state of each tick
    while push.end_tick > trial.tick:
        velocity[trial.tick] = _bob_velocity_in_world(model, data)
        trial.run(until_tick=trial.tick + 1)
    # From the state before the first step in contact to the state after the last one:
    before, after = velocity[push.first_contact_tick], velocity[push.last_contact_tick + 1]
    along = push.direction
    received = float(push.impulse_in_world_ns @ along)
    assert received == pytest.approx(-p_change(before, after, along, push.p.mass_kg), rel=1e-2)
    contact_s = (push.last_contact_tick - push.first_contact_tick + 1) * DT_S
    assert 0.005 < contact_s < 0.03  # an impact
    assert push.peak_n * contact_s > np.linalg.norm(push.impulse_in_world_ns)  # peak > mean
    speed = math.sqrt(2 * GRAVITY_MPS2 * push.p.drop_height_m)
    assert push.impact_speed_m_s == pytest.approx(speed, rel=1e-2)
    assert np.linalg.norm(before) == pytest.approx(push.impact_speed_m_s, rel=1e-6)
    caught_after = push.end_tick - push.last_contact_tick  # the catch, clear of the robot
    assert caught_after == round(push.p.catch_after_s / DT_S) + 1
    assert 0.8 * push.nominal_impulse_ns < received < 1.2 * push.nominal_impulse_ns
    assert push.strikes == 1
    ts = trial.result().timeseries
    logged = ts[["push_fx_n", "push_fy_n", "push_fz_n"]].to_numpy().sum(axis=0) * DT_S
    assert np.allclose(logged, push.impulse_in_world_ns, atol=1e-9)


def p_change(before: np.ndarray, after: np.ndarray, along: np.ndarray, mass_kg: float) -> float:
    """The bob's momentum change along a direction (N s)."""
    return float(mass_kg * (after - before) @ along)


def test_a_branch_at_the_release_continues_as_the_trial_from_the_start():
    whole = _standing_trial(["push.pendulum.drop_height_m=0.4"]).run()
    parked = _standing_trial(["push.pendulum.drop_height_m=0.0"])
    branch_cfg = whole.cfg
    parked.run(until_tick=whole.push.first_tick)
    branch = parked.branch(branch_cfg)
    assert branch.judge.push is branch.push  # the judge waits for this bob's catch
    branch.run()
    assert np.array_equal(branch.data.qpos, whole.data.qpos)
    assert branch.push.impulse_in_world_ns.tolist() == whole.push.impulse_in_world_ns.tolist()


@pytest.mark.parametrize(
    ("overrides", "key"),
    [
        (["push.pendulum.drop_height_m=2.0"], "push.pendulum.drop_height_m"),
        (["push.azimuth_deg=null", "push.direction=[0,0,-1]"], "push.direction"),
        (["push.pendulum.solimp=[0.9,1.2,0.001,0.5,2]"], "push.pendulum.solimp"),
        (["push.pendulum.solimp=[0.9,0.95,0.001,0.5,0.5]"], "push.pendulum.solimp"),
        (["push.pendulum.solref=[0.0005,1]"], "push.pendulum.solref"),  # one tick: clamped
    ],
)
def test_a_rig_that_cannot_swing_is_refused_naming_its_key(overrides, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        load_config([*STANDING, *overrides])


@pytest.mark.parametrize(
    ("overrides", "key"),
    [
        (["push.start_s=0.3"], "push.pendulum.drop_height_m"),  # released before t = 0
        (["push.start_s=0.75", "push.pendulum.restitution=0.99"], "push.pendulum.restitution"),
        (["push.start_s=0.75", "push.pendulum.strike_height_m=-0.9"], "strike_height_m"),
        (["push.start_s=0.75", "push.pendulum.strike_height_m=0.99"], "strike_height_m"),
    ],
)
def test_a_rig_the_scene_cannot_give_is_refused_naming_its_key(overrides, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        Trial(load_config([*STANDING, "sim.duration_s=1", *overrides]))


def test_a_branch_may_not_change_the_rig():
    parked = _standing_trial(["push.pendulum.drop_height_m=0.0"])
    heavier = load_config(
        [*STANDING, "push.start_s=0.75", "sim.duration_s=1.5", "push.pendulum.mass_kg=20"]
    )
    with pytest.raises(ConfigError, match=r"push\.pendulum: a branch may not change the scene"):
        parked.branch(heavier)


@pytest.mark.parametrize("shape", ["sphere", "box"])  # the bob is geom 2, then geom 1, of the pair
def test_the_impulse_received_is_the_struck_bodys_momentum_change(shape):
    p = PendulumConfig()
    spec = mujoco.MjSpec()
    spec.option.timestep = DT_S
    target = spec.worldbody.add_body(pos=[0.0, 0.0, 1.0])
    target.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1.0, 0.0, 0.0])
    geom_type = mujoco.mjtGeom.mjGEOM_SPHERE if shape == "sphere" else mujoco.mjtGeom.mjGEOM_BOX
    target.add_geom(type=geom_type, size=[0.1, 0.1, 0.1], mass=50.0)
    add_rig(spec, p, p.solref)
    model = spec.compile()
    data = mujoco.MjData(model)
    body = 1  # the target, the first body after the world
    push = PendulumPush(p, np.array([-1.0, 0, 0]), 1200, model, np.array([0.1, 0, 1.0]), body, DT_S)
    for tick in range(1500):
        push.apply(model, data, tick)
        mujoco.mj_step(model, data)
    assert push.strikes == 1 and push.end_tick < 1500
    target_momentum_ns = 50.0 * data.qvel[0]
    assert push.impulse_in_world_ns[0] == pytest.approx(target_momentum_ns, rel=1e-2)
    assert target_momentum_ns < 0.0  # struck backwards


def test_a_recorded_pose_puts_the_swinging_bob_where_the_simulation_has_it():
    from camctl.timeseries import pose_of, set_pose

    trial = _standing_trial([])
    trial.run(until_tick=trial.push.start_tick - 100)  # the bob on its way, 50 ms before
    model, data = trial.robot.mj_model, trial.data
    mujoco.mj_forward(model, data)
    again = mujoco.MjData(model)
    set_pose(model, again, pose_of(data))
    assert np.allclose(again.xpos, data.xpos, atol=1e-12)
    bob = model.body(BOB_BODY).id
    ahead = (data.xpos[bob] - data.xpos[trial.robot.pelvis_body]) @ trial.push.direction
    assert ahead < 0.0  # in front of the pelvis, against the push's direction


def test_an_uncaught_bob_swings_on_and_its_push_never_ends():
    trial = _standing_trial(["push.pendulum.catch=false"]).run()
    push = trial.push
    assert push.strikes >= 1 and push.end_tick == NEVER
    assert trial.result().metrics.columns()["pendulum_strikes"] == push.strikes
    assert np.array_equal(trial.data.mocap_pos[0], push.pivot_in_world_m)  # never parked


def test_the_rigs_geoms_are_not_the_robots_for_the_fall_detector():
    trial = _standing_trial([])
    model = trial.robot.mj_model
    bob = model.geom("pendulum_bob").id
    forbidden = trial.fall._forbidden
    assert forbidden and not any(bob in pair for pair in forbidden)
    assert (trial.robot.floor_geom, model.geom("L_Sole_Box").id) not in forbidden


def test_a_sweep_of_a_pendulum_key_without_a_pendulum_is_refused(tmp_path):
    from typer.testing import CliRunner

    from camctl.cli import app

    result = CliRunner().invoke(app, ["sweep", "sweep=pendulum", "--out", str(tmp_path / "s")])
    assert result.exit_code == 2
    assert "sweep.key: push.pendulum.drop_height_m acts only on a pendulum push" in result.output
    assert not (tmp_path / "s").exists()
