"""The profiles ``push.profile`` names: a new profile is a file beside this one and a line here.

A profile maps normalised time u in [0, 1) over the push's duration to force over peak force.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from camctl.push.half_sine import half_sine
from camctl.push.ramp import ramp
from camctl.push.rect import rect

Profile = Callable[[np.ndarray], np.ndarray]
"""Force over peak force (1) at normalised times u in [0, 1) of the push's duration."""

PROFILES: dict[str, Profile] = {
    "rect": rect,
    "half_sine": half_sine,
    "ramp": ramp,
}
