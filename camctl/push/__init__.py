"""External pushes: force pulses of a profile, or a swung pendulum; onset by time or gait phase.

The pendulum's modules (``pendulum``, ``pendulum_rig``, ``resolve``) import MuJoCo: they are
imported by name, so that the configuration's modules load without it.
"""

from camctl.push.params import PushConfig, check_push, horizontal_unit_vector
from camctl.push.push import Push
from camctl.push.registry import PROFILES

__all__ = ["PROFILES", "Push", "PushConfig", "check_push", "horizontal_unit_vector"]
