"""The velocity limit: clamp(K_q (q_lim - q_cmd), -v, v) on q_dot, from the soft ranges."""

from __future__ import annotations

import numpy as np

from camctl.cam.params import soft_limits_rad
from camctl.cam.tasks import CamSetup, CamTick
from camctl.hqp import Bounds


class VelocityLimit:
    """Bounds that slow each CAM joint down towards its soft range and cap its speed at v.

    Raises:
        ConfigError: A soft range missing or reversed.
    """

    def __init__(self, setup: CamSetup) -> None:
        p = setup.params
        self.q_min_rad, self.q_max_rad = soft_limits_rad(p)
        self.k_q_per_s = p.k_q_per_s
        self.v_max_rad_s = p.velocity_limit_rad_s
        n = len(setup.q_init_rad)
        self.bounds = Bounds(np.zeros(n), np.zeros(n))
        q = setup.q_init_rad
        self.vanishes_at_rest = bool(np.all(self.q_min_rad <= q) and np.all(q <= self.q_max_rad))
        """The bounds at q_cmd = q_init admit zero: the initial pose is inside the soft ranges."""

    def compute(self, tick: CamTick) -> Bounds:
        """lb, ub = clamp(K_q (q_min - q_cmd), -v, v), clamp(K_q (q_max - q_cmd), -v, v)."""
        v = self.v_max_rad_s
        for bound, q_lim in ((self.bounds.lb, self.q_min_rad), (self.bounds.ub, self.q_max_rad)):
            np.subtract(q_lim, tick.q_cmd_rad, out=bound)
            bound *= self.k_q_per_s
            # minimum/maximum: np.clip's result at a fraction of its cost on 8 values
            np.minimum(np.maximum(bound, -v, out=bound), v, out=bound)
        return self.bounds
