"""robot.mismatch: the simulated robot differs from the controller's model, which stays nominal."""

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from camctl.robot.mismatch import PAYLOAD_BODY, body_group
from camctl.robot.model import load_robot
from camctl.robot.params import BodyGroupError, MismatchConfig, RobotConfig
from camctl.sim.sensors import Sensors
from tests.conftest import standing_data


def _mismatched(**keys):
    return load_robot(RobotConfig(mismatch=MismatchConfig(**keys)))


def _group_mass_kg(robot, group: str) -> float:
    spec = mujoco.MjSpec.from_file(str(robot_path()))
    m = robot.mj_model
    names = {b.name for b in spec.bodies if b.name != "world" and body_group(b) == group}
    return sum(m.body_mass[m.body(n).id] for n in names)


def robot_path():
    from camctl.robot.model import model_path

    return model_path("tocabi")


def test_the_groups_split_the_robot_into_torso_arms_and_legs(robot):
    masses = {g: _group_mass_kg(robot, g) for g in ("torso", "arms", "legs")}
    assert sum(masses.values()) == pytest.approx(robot.mass_kg, abs=1e-9)
    assert masses["legs"] == pytest.approx(
        2 * (2.679 + 2.67 + 5.366 + 3.883 + 2.51 + 1.264 + 2.326), rel=1e-3
    )
    assert masses["arms"] == pytest.approx(
        2 * (1.676 + 0.402 + 2.901 + 0.585 + 2.065 + 0.352 + 0.709 + 0.1), rel=1e-3
    )


def test_a_payload_changes_mujocos_mass_not_pinocchios_and_the_controller_misses_it(robot):
    pos = [0.1, 0.0, 0.2]
    heavy = _mismatched(payload_kg=5.79, payload_pos_m=pos)
    assert heavy.mj_model.body_subtreemass[0] == pytest.approx(robot.mass_kg + 5.79, abs=1e-9)
    assert pin.computeTotalMass(heavy.pin_model) == pytest.approx(robot.mass_kg, abs=1e-12)
    assert heavy.mass_kg == robot.mass_kg
    data = standing_data(heavy)
    estimated = Sensors(heavy, data).state.com_in_world_m  # the controller's nominal model
    true_com = data.subtree_com[heavy.pelvis_body]
    nominal = Sensors(robot, standing_data(robot)).state.com_in_world_m
    np.testing.assert_allclose(estimated, nominal, atol=1e-12)
    body = heavy.mj_model.body(PAYLOAD_BODY).id
    payload_in_world = data.xpos[body] + data.xmat[body].reshape(3, 3) @ pos
    expected = (robot.mass_kg * nominal + 5.79 * payload_in_world) / (robot.mass_kg + 5.79)
    np.testing.assert_allclose(true_com, expected, atol=1e-9)
    assert np.linalg.norm(true_com - estimated) > 0.005


def test_a_groups_mass_scale_scales_its_bodies_and_their_inertia(robot):
    heavier = _mismatched(legs=BodyGroupError(mass_scale=1.1))
    legs = _group_mass_kg(robot, "legs")
    assert heavier.mj_model.body_subtreemass[0] == pytest.approx(
        robot.mass_kg + 0.1 * legs, abs=1e-9
    )
    thigh = robot.mj_model.body("L_Thigh_Link").id
    np.testing.assert_allclose(
        np.sort(heavier.mj_model.body_inertia[thigh]),
        np.sort(robot.mj_model.body_inertia[thigh]) * 1.1,
        rtol=1e-6,
    )
    head = robot.mj_model.body("Head_Link").id
    assert heavier.mj_model.body_mass[head] == robot.mj_model.body_mass[head]


def test_a_com_offset_and_an_inertia_scale_edit_only_the_simulation(robot):
    moved = _mismatched(torso=BodyGroupError(com_offset_m=[0.01, 0.0, -0.02]), inertia_scale=2.0)
    pelvis = robot.pelvis_body
    np.testing.assert_allclose(
        moved.mj_model.body_ipos[pelvis] - robot.mj_model.body_ipos[pelvis],
        [0.01, 0.0, -0.02],
        atol=1e-12,
    )
    np.testing.assert_allclose(
        np.sort(moved.mj_model.body_inertia[pelvis]),
        2.0 * np.sort(robot.mj_model.body_inertia[pelvis]),
        rtol=1e-6,
    )
    for a, b in zip(moved.pin_model.inertias, robot.pin_model.inertias, strict=True):
        np.testing.assert_array_equal(a.toDynamicParameters(), b.toDynamicParameters())


def test_joint_and_motor_errors_reach_mujoco_and_the_pd_keeps_the_nominal_limits(robot):
    worn = _mismatched(
        damping_scale=3.0, frictionloss_scale=0.5, armature_kgm2=0.2, torque_limit_scale=0.5
    )
    m, n = worn.mj_model, robot.mj_model
    joints = slice(6, None)  # after the free joint's six dofs
    np.testing.assert_allclose(m.dof_damping[joints], 3.0 * n.dof_damping[joints])
    np.testing.assert_allclose(m.dof_frictionloss[joints], 0.5 * n.dof_frictionloss[joints])
    np.testing.assert_allclose(m.dof_armature[joints], n.dof_armature[joints] + 0.2)
    assert np.all(m.dof_armature[:6] == n.dof_armature[:6])
    np.testing.assert_allclose(m.actuator_ctrlrange, 0.5 * n.actuator_ctrlrange)
    np.testing.assert_array_equal(worn.torque_limit_nm, robot.torque_limit_nm)
    np.testing.assert_array_equal(robot.torque_limit_nm, n.actuator_ctrlrange[:, 1])


def test_the_friction_scale_scales_the_floor_and_the_soles(robot):
    slippery = _mismatched(friction_scale=0.4)
    for g in (robot.floor_geom, *robot.sole_geoms):
        assert slippery.mj_model.geom_friction[g][0] == pytest.approx(
            0.4 * robot.mj_model.geom_friction[g][0]
        )
        assert slippery.mj_model.geom_friction[g][1] == robot.mj_model.geom_friction[g][1]


def test_a_nominal_mismatch_leaves_the_spec_untouched():
    import mujoco

    from camctl.robot.mismatch import apply_mismatch

    spec = mujoco.MjSpec.from_file(str(robot_path()))
    before = spec.to_xml()
    assert apply_mismatch(spec, MismatchConfig()) == {}
    assert spec.to_xml() == before
    heavier = MismatchConfig(legs=BodyGroupError(mass_scale=1.1))
    assert set(apply_mismatch(spec, heavier)) and spec.to_xml() != before  # the check can fail


def test_the_exact_state_is_the_simulated_robots_and_the_controller_keeps_the_nominal():
    from camctl.config import load_config
    from camctl.trial import Trial

    base = ["controller=zmp_only", "push=none", "sim.duration_s=0.1", "walking.stand_s=0.05"]
    trial = Trial(load_config([*base, "robot.mismatch.payload_kg=5.79"])).run(until_tick=20)
    mujoco.mj_forward(trial.robot.mj_model, trial.data)  # subtree_com of this qpos (the run ends)
    truth = trial.data.subtree_com[trial.robot.pelvis_body]
    trial.sensors.read(trial.data)
    np.testing.assert_allclose(trial.sensors.state.com_in_world_m, truth, atol=1e-9)
    trial.measured.read(trial.data)
    assert np.linalg.norm(trial.measured.state.com_in_world_m - truth) > 0.005
    assert trial.robot.simulated().mass_kg == pytest.approx(trial.robot.mass_kg + 5.79)
    plain = Trial(load_config(base))
    assert plain.measured is plain.sensors and plain.robot.simulated() is plain.robot


def test_a_mismatch_mujoco_cannot_simulate_is_one_config_error():
    from camctl.errors import ConfigError

    with pytest.raises(ConfigError, match=r"robot.mismatch: MuJoCo cannot compile"):
        _mismatched(inertia_scale=1e-15)
