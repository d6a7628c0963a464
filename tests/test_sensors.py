"""The sensors' state: the ZMP matches MuJoCo's contacts; CMM, Jacobians and omega are exact."""

import math

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from camctl.sim.pd import JointPD
from camctl.sim.sensors import GRAVITY_MPS2, Sensors


def contact_cop(model, data, floor):
    """CoP on the floor from MuJoCo's contact forces, world frame (x, y), and total normal force."""
    total, moment = 0.0, np.zeros(2)
    f6 = np.zeros(6)
    for i in range(data.ncon):
        c = data.contact[i]
        if floor not in (c.geom1, c.geom2):
            continue
        mujoco.mj_contactForce(model, data, i, f6)
        force_world = c.frame.reshape(3, 3).T @ f6[:3]
        fz = abs(force_world[2])
        total += fz
        moment += fz * c.pos[:2]
    return moment / total, total


def stand(robot, push_x_n, ticks=2000):
    """Stand under a stiff joint PD with a constant horizontal push; return sensors and data."""
    m = robot.mj_model
    d = mujoco.MjData(m)
    d.qpos[:] = robot.q_keyframe
    mujoco.mj_forward(m, d)
    n = robot.joints.n
    pd = JointPD(np.full(n, 2000.0), np.full(n, 50.0), robot.torque_limit_nm)
    q_des = robot.q_keyframe[robot.joints.mj_qpos]
    sensors = Sensors(robot, d)
    d.xfrc_applied[robot.pelvis_body, 0] = push_x_n
    for _ in range(ticks):
        s = sensors.read(d)
        d.ctrl[:] = pd.compute(q_des, np.zeros(n), s.q_rad, s.qd_rad_s, np.zeros(n))
        mujoco.mj_step(m, d)
    return sensors.read(d), d


def test_sensor_zmp_matches_contact_cop_while_standing(robot):
    m = robot.mj_model
    zmp_x = []
    for push_x_n in (-30.0, 0.0, 30.0):
        s, d = stand(robot, push_x_n)
        cop, _ = contact_cop(m, d, robot.floor_geom)
        # The sensors sit above the 2.3 kg foot plates, whose weight they see as ground reaction.
        foot_plates_kg = 2 * m.body("L_Foot_Link").mass[0]
        expected_fz = (robot.mass_kg - foot_plates_kg) * GRAVITY_MPS2
        assert s.fz_n.sum() == pytest.approx(expected_fz, rel=0.01)
        np.testing.assert_allclose(s.zmp_in_world_m[:2], cop, atol=3e-3)
        zmp_x.append(s.zmp_in_world_m[0])
    # A forward push moves the ZMP forward, a backward one backward: the sign convention holds.
    assert zmp_x[0] < zmp_x[1] - 0.02
    assert zmp_x[2] > zmp_x[1] + 0.02


def test_the_moment_at_the_sensor_is_the_raw_moment_and_differs_from_the_sole_by_the_lever(robot):
    """Under a push, the feet carry a horizontal force, so the moment about the F/T site (the
    authors' admittance input) and about the sole point differ by the site's height times it."""
    state, d = stand(robot, push_x_n=-60.0)
    m = robot.mj_model
    for foot, adr in enumerate(robot.ft_torque_adr):
        np.testing.assert_allclose(state.moment_at_ft_nm[foot], -d.sensordata[adr : adr + 2])
        f_x, f_y = -d.sensordata[robot.ft_force_adr[foot] : robot.ft_force_adr[foot] + 2]
        # The F/T site sits 6.85 cm above the sole point, along the foot's z axis.
        lever_m = m.site_pos[robot.ft_sites[foot]][2] - m.site_pos[robot.sole_sites[foot]][2]
        assert lever_m == pytest.approx(0.0685)
        np.testing.assert_allclose(
            state.moment_at_sole_nm[foot] - state.moment_at_ft_nm[foot],
            [-lever_m * f_y, lever_m * f_x],
            atol=1e-6,
        )
        assert abs(lever_m * f_x) > 0.5  # the two points do differ here


def test_the_state_carries_the_cmm_and_sole_jacobians_of_its_configuration(robot, rng):
    """ModelState.cmm and sole_jacobian_in_world equal Pinocchio's own, computed from scratch."""
    from conftest import random_qpos, standing_data

    data = standing_data(robot)
    sensors = Sensors(robot, data)
    model = robot.pin_model
    for _ in range(5):
        data.qpos[:] = random_qpos(robot, rng)
        data.qvel[:] = rng.normal(size=robot.mj_model.nv)
        mujoco.mj_forward(robot.mj_model, data)
        state = sensors.read(data)
        q = sensors.converter.q_pin.copy()
        cmm = pin.computeCentroidalMap(model, model.createData(), q)
        np.testing.assert_allclose(state.cmm, cmm, atol=1e-10)
        for foot, frame in enumerate(robot.sole_frames):
            J = pin.computeFrameJacobian(
                model, model.createData(), q, frame, pin.LOCAL_WORLD_ALIGNED
            )
            np.testing.assert_allclose(state.sole_jacobian_in_world[foot], J, atol=1e-10)


def test_omega_is_the_lipm_frequency_of_the_initial_com_height_and_stays(robot, rng):
    """omega from MuJoCo's own CoM and ankle sites at the start, unchanged by later reads."""
    from conftest import random_qpos, standing_data

    data = standing_data(robot)
    sensors = Sensors(robot, data)
    com_z_m = data.subtree_com[robot.pelvis_body][2]  # MuJoCo's CoM, not Pinocchio's
    ankle_z_m = np.mean([data.site_xpos[s][2] for s in robot.sole_sites]) + robot.ankle_height_m
    omega = math.sqrt(GRAVITY_MPS2 / (com_z_m - ankle_z_m))
    assert sensors.state.lipm_omega_rad_s == pytest.approx(omega, rel=1e-9)
    assert 0.6 < com_z_m - ankle_z_m < 1.0
    data.qpos[:] = random_qpos(robot, rng)
    mujoco.mj_forward(robot.mj_model, data)
    state = sensors.read(data)
    assert state.lipm_omega_rad_s == pytest.approx(omega, rel=1e-9)
    np.testing.assert_allclose(
        state.cp_in_world_m,
        state.com_in_world_m[:2] + state.com_vel_in_world_m_s[:2] / omega,
        rtol=1e-9,
    )


def _arrays(state):
    """The state's arrays by field name."""
    from dataclasses import fields

    values = {f.name: getattr(state, f.name) for f in fields(state)}
    return {name: v for name, v in values.items() if isinstance(v, np.ndarray)}


@pytest.mark.parametrize("copy_of", ["itself", "deepcopy", "pickle"])
def test_a_block_cannot_write_into_the_state_and_a_copy_follows_its_own_reads(robot, rng, copy_of):
    """Every array of the state is read-only to its readers, and the sensors of a copied trial
    (a sweep's branch, a trial sent to a worker) still refresh the state they hand out."""
    import copy
    import pickle

    from conftest import random_qpos, standing_data

    data = standing_data(robot)
    original, reference = Sensors(robot, data), Sensors(robot, standing_data(robot))
    sensors = {
        "itself": lambda s: s,
        "deepcopy": copy.deepcopy,
        "pickle": lambda s: pickle.loads(pickle.dumps(s)),
    }[copy_of](original)
    state = sensors.read(data)
    arrays = _arrays(state)
    assert len(arrays) == 16
    for name, array in arrays.items():
        with pytest.raises(ValueError, match="read-only"):
            array[...] = 0.0
        with pytest.raises(ValueError, match="read-only"):
            np.add(array, 1.0, out=array)
        assert not array.flags.writeable, name
    assert state.lipm_omega_rad_s == original.state.lipm_omega_rad_s
    data.qpos[:] = random_qpos(robot, rng)
    mujoco.mj_forward(robot.mj_model, data)
    fresh = reference.read(data)  # the same data read by sensors never copied
    assert sensors.read(data) is state
    for name, array in arrays.items():
        np.testing.assert_array_equal(array, getattr(fresh, name), err_msg=name)
