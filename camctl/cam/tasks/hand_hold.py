"""Busy hands: both wrist centres held where they started, in the pelvis frame.

The task is on the commanded upper body: the CAM joints at q_cmd, every other joint at its
initial position, the pelvis at the origin (so world axes are pelvis axes). With p the wrist
centres' positions (left, right; 6,) and J their linear Jacobians at the CAM joints' columns
(6 x 8, m/s per rad/s):  J q_dot ~ K_init (p_init - p(q_cmd)), the pose return's rate (1/s).
Six rows on eight joints: as the waist turns, the arms keep the hands still, and two
directions remain for everything below.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from camctl.cam.tasks import CamSetup, CamTick
from camctl.errors import ModelError
from camctl.hqp import Task

WRIST_FRAMES = ("L_Wrist2_Link", "R_Wrist2_Link")
"""The Pinocchio frames whose origins are the held points (the wrist centres)."""
_PELVIS_AXES = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED  # the base is at the identity


class HandHold:
    """The wrists' positions in the pelvis frame, returned to their initial ones (m/s).

    Raises:
        ModelError: The model has no frame of ``WRIST_FRAMES``.
    """

    vanishes_at_rest = True  # b = K_init (p_init - p(q_cmd)), p(q_init) = p_init

    def __init__(self, setup: CamSetup) -> None:
        robot = setup.robot
        self.model = model = robot.pin_model
        self.data = model.createData()
        missing = [name for name in WRIST_FRAMES if not model.existFrame(name)]
        if missing:
            raise ModelError(f"the model has no frame '{missing[0]}' for the hand task")
        self.frames = [model.getFrameId(name) for name in WRIST_FRAMES]
        self.pin_v = setup.pin_v
        self.q = pin.neutral(model)
        self.q[robot.joints.pin_q] = setup.q_init_joints_rad
        self._cam_q = robot.joints.pin_q[robot.joints.groups.cam]
        self.k_per_s = setup.params.k_init_per_s
        self.p_init_m = self.wrists_in_pelvis_m(setup.q_init_rad).copy()
        self.task = Task(np.zeros((6, len(self.pin_v))), np.zeros(6), 1.0, 0.0)

    def wrists_in_pelvis_m(self, q_cam_rad: np.ndarray) -> np.ndarray:
        """The wrist centres (left x y z, right x y z; m) in the pelvis frame at these CAM joints.

        Also computes the joint Jacobians that ``compute`` reads.
        """
        self.q[self._cam_q] = q_cam_rad
        model, data = self.model, self.data
        pin.computeJointJacobians(model, data, self.q)  # and the joint placements
        return np.concatenate(
            [pin.updateFramePlacement(model, data, f).translation for f in self.frames]
        )

    def compute(self, tick: CamTick) -> Task:
        """A = the wrists' Jacobians at q_cmd, b = K_init (p_init - p(q_cmd))."""
        p = self.wrists_in_pelvis_m(tick.q_cmd_rad)
        A, model, data = self.task.A, self.model, self.data
        assert A is not None
        for i, frame in enumerate(self.frames):
            J = pin.getFrameJacobian(model, data, frame, _PELVIS_AXES)
            np.take(J[:3], self.pin_v, axis=1, out=A[3 * i : 3 * i + 3])
        b = self.task.b
        np.subtract(self.p_init_m, p, out=b)
        b *= self.k_per_s
        return self.task
