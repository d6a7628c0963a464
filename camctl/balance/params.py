"""Parameters of the balance blocks: CP feedback, Algorithm 1, ZMP control, pelvis target.

The ``balance`` group of the configuration (``camctl/conf/balance/``), beside its blocks as the
other blocks' parameters are (``CmpParams``, ``ZmpParams``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from camctl.balance.cmp import CmpParams
from camctl.balance.zmp_control import ZmpParams
from camctl.validation import allowed


@dataclass(frozen=True, slots=True)
class BalanceConfig:
    """CP feedback, Algorithm 1 (``cmp``), ZMP control (``zmp``) and the pelvis target.

    Attributes:
        cp_gain_x: CP feedback gain (1 - k_p / omega) in x.
        cp_gain_y: The same in y.
        cp_velocity_cutoff_hz: Low-pass of the CoM velocity in the measured CP.
        com_feedback_gain: Pelvis target = measured pelvis + gain (c_ref - shift - c).
        pelvis_height_m: Pelvis height above the support ankle.
        pelvis_pitch_gain_per_s: IMU pitch feedback of the pelvis target.
        leg_blend_s: Blend of the leg targets from the initial joints to the IK.
        support_switch_blend_s: Blend of the support-frame offset at a stance change.
        thigh_m: Hip-to-knee length of the leg IK.
        shank_m: Knee-to-ankle length of the leg IK.
        cmp: Algorithm 1 parameters.
        zmp: ZMP-controller parameters.
    """

    cp_gain_x: float = field(default=1.4, metadata=allowed(ge=0.0, le=10.0))
    cp_gain_y: float = field(default=1.3, metadata=allowed(ge=0.0, le=10.0))
    cp_velocity_cutoff_hz: float = field(default=6.0, metadata=allowed(gt=0.0))
    com_feedback_gain: float = field(default=0.7, metadata=allowed(ge=0.0, le=2.0))
    pelvis_height_m: float = field(default=0.77172, metadata=allowed(gt=0.3, lt=1.2))
    pelvis_pitch_gain_per_s: float = field(default=1.5, metadata=allowed(ge=0.0))
    leg_blend_s: float = field(default=1.0, metadata=allowed(gt=0.0))
    support_switch_blend_s: float = field(default=0.05, metadata=allowed(ge=0.0))
    thigh_m: float = field(default=0.35, metadata=allowed(gt=0.1, lt=1.0))
    shank_m: float = field(default=0.35, metadata=allowed(gt=0.1, lt=1.0))
    cmp: CmpParams = field(default_factory=CmpParams)
    zmp: ZmpParams = field(default_factory=ZmpParams)
