"""The per-tick float rotations equal Pinocchio's rpy and NumPy's rigid transform."""

import numpy as np
import pinocchio as pin
import pytest

from camctl.robot.rotations import pitch_of, point_in_world, rot_y, rot_y_x


def test_rot_y_x_is_pinocchios_rpy_with_zero_yaw(rng):
    for pitch, roll in rng.uniform(-np.pi, np.pi, size=(20, 2)):
        expected = pin.rpy.rpyToMatrix(roll, pitch, 0.0)
        np.testing.assert_allclose(np.array(rot_y_x(pitch, roll)), expected, atol=1e-15)
        np.testing.assert_allclose(
            np.array(rot_y(pitch)), pin.rpy.rpyToMatrix(0.0, pitch, 0.0), atol=1e-15
        )


def test_pitch_of_recovers_the_pitch_of_any_yawed_pitch(rng):
    for yaw, pitch in zip(rng.uniform(-3, 3, 20), rng.uniform(-1.5, 1.5, 20), strict=True):
        rotation = pin.rpy.rpyToMatrix(0.0, pitch, yaw)
        assert pitch_of(rotation) == pytest.approx(pitch, abs=1e-12)
        assert pin.rpy.matrixToRpy(rotation)[1] == pytest.approx(pitch_of(rotation), abs=1e-12)


def test_point_in_world_is_the_rigid_transform(rng):
    for _ in range(20):
        rotation = pin.rpy.rpyToMatrix(*rng.uniform(-3, 3, 3))
        origin, local = rng.normal(size=3), rng.normal(size=3)
        got = point_in_world(rotation.ravel().tolist(), origin.tolist(), tuple(local))
        np.testing.assert_allclose(got, origin + rotation @ local, atol=1e-14)
