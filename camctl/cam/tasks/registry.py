"""Every part a level builder can list: a part is a module beside this one and a line here."""

from __future__ import annotations

from collections.abc import Callable

from camctl.cam.tasks import CamPart, CamSetup
from camctl.cam.tasks.cam_tracking import CamTracking
from camctl.cam.tasks.hand_hold import HandHold
from camctl.cam.tasks.pose_return import PoseReturn
from camctl.cam.tasks.posture import Posture
from camctl.cam.tasks.velocity_limit import VelocityLimit

PARTS: dict[str, Callable[[CamSetup], CamPart]] = {
    "cam": CamTracking,
    "pose_return": PoseReturn,
    "posture": Posture,
    "velocity_limit": VelocityLimit,
    "hand_hold": HandHold,
}
