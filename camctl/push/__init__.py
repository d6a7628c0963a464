"""External pushes: profiles, onset by time or gait phase, direction by vector or azimuth."""

from camctl.push.params import PushConfig, check_push, horizontal_unit_vector
from camctl.push.push import Push
from camctl.push.registry import PROFILES

__all__ = ["PROFILES", "Push", "PushConfig", "check_push", "horizontal_unit_vector"]
