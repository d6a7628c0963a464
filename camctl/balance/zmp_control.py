"""ZMP controller: realise p_z_des with the feet (fact sheet section 5).

Four mechanisms, all from the foot force/torque sensors (ground reaction, positive up):
(a) a small CoM-reference shift, (b) foot force-difference control of the feet heights,
(c) ankle-torque admittance of the feet orientations (Kajita et al. 2010), and (d) the
authors' direct ankle feed-forward torque F * dp_z.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from operator import attrgetter
from typing import TYPE_CHECKING

import numpy as np

from camctl.balance.filters import LowPass
from camctl.validation import allowed

if TYPE_CHECKING:
    from camctl.sim.sensors import ModelState

MEASURED_MOMENTS: dict[str, Callable[[ModelState], np.ndarray]] = {
    "sole": attrgetter("moment_at_sole_nm"),
    "sensor": attrgetter("moment_at_ft_nm"),
}
"""Each point's measured ground-reaction moments (N m, 2x2) in the tick's ``ModelState``."""
MOMENT_POINTS = tuple(MEASURED_MOMENTS)
"""Points about which the admittance may take the measured foot moment."""


@dataclass(frozen=True, slots=True)
class ZmpParams:
    """Gains and limits of the ZMP controller (authors' simulation values).

    Attributes:
        force_gain_m_per_ns: Force-difference gain (m / (N s)).
        force_leak_per_s: Leak of the force-difference height offset.
        force_limit_m: Clip of the height offset.
        admittance_gain: Ankle-moment admittance gain (rad / (N m s)).
        admittance_leak_per_s: Leak of the foot angles for support feet.
        admittance_leak_swing_per_s: Leak for the swing foot in single support.
        admittance_limit_rad: Clip of each foot angle.
        moment_limit_nm: Clip of the desired total ankle moments.
        moment_cutoff_hz: Low-pass of the measured ankle moments.
        admittance_moment_point: Where the measured moment of the admittance is taken, one of
            ``MOMENT_POINTS``: "sole" (each ankle's sole point, consistent with the desired
            moments about the ZMP on the floor) or "sensor" (the raw F/T moment 6.85 cm above
            the sole, as the authors' code).
        ankle_feedforward: Add the direct ankle torque F * dp_z.
        com_shift: Apply the small CoM-reference shift.
        com_shift_gain_x: State gain [position, velocity] of the x CoM servo.
        com_shift_gain_y: The same in y.
        com_shift_ff: DC feed-forward of dp_z (x, y).
        com_shift_cutoff_hz: Low-pass of the shift command (x, y).
        com_shift_limit_m: Clip of the shift command (x, y).
        com_shift_scale: Fraction of the shift applied to the pelvis target (x, y).
    """

    force_gain_m_per_ns: float = field(default=0.0005, metadata=allowed(ge=0.0))
    force_leak_per_s: float = field(default=3.0, metadata=allowed(ge=0.0))
    force_limit_m: float = field(default=0.02, metadata=allowed(ge=0.0))
    admittance_gain: float = field(default=0.2, metadata=allowed(ge=0.0))
    admittance_leak_per_s: float = field(default=10.0, metadata=allowed(ge=0.0))
    admittance_leak_swing_per_s: float = field(default=50.0, metadata=allowed(ge=0.0))
    admittance_limit_rad: float = field(default=0.15, metadata=allowed(ge=0.0))
    moment_limit_nm: float = field(default=100.0, metadata=allowed(ge=0.0))
    moment_cutoff_hz: float = field(default=6.0, metadata=allowed(gt=0.0))
    admittance_moment_point: str = field(default="sole", metadata=allowed(choices=MOMENT_POINTS))
    ankle_feedforward: bool = True
    com_shift: bool = True
    com_shift_gain_x: list[float] = field(
        default_factory=lambda: [0.0083, 0.19], metadata=allowed(length=2)
    )
    com_shift_gain_y: list[float] = field(
        default_factory=lambda: [-0.375, 0.125], metadata=allowed(length=2)
    )
    com_shift_ff: list[float] = field(
        default_factory=lambda: [1.008, 0.625], metadata=allowed(length=2)
    )
    com_shift_cutoff_hz: list[float] = field(
        default_factory=lambda: [3.0, 6.0], metadata=allowed(gt=0.0, length=2)
    )
    com_shift_limit_m: list[float] = field(
        default_factory=lambda: [0.02, 0.03], metadata=allowed(ge=0.0, length=2)
    )
    com_shift_scale: list[float] = field(
        default_factory=lambda: [0.15, 0.6], metadata=allowed(length=2)
    )


@dataclass(frozen=True, slots=True)
class ZmpInput:
    """What the ZMP controller reads each tick; positions in plan coordinates.

    Attributes:
        zmp_des_in_plan_m: Desired ZMP p_z_des (x, y).
        dp_z_m: ZMP correction from Algorithm 1 (x, y).
        alpha: Share of the weight on the left foot, in [0, 1].
        support: 0 or 1 in single support, -1 in double support.
        feet_in_plan_m: Planned ankle positions (2 feet x [x, y]).
        fz_n: Measured vertical ground reaction per foot (N, world z, up).
        moment_nm: Measured ground-reaction moment per foot, [m_x, m_y] in the F/T-sensor
            axes, about the point ``admittance_moment_point`` names (2x2).
        com_rel_m: CoM x relative to the stance ankle, CoM y relative to the feet midpoint.
        com_vel_ref_m_s: Preview CoM velocity (x, y).
        com_y_in_plan_m: Measured CoM y (for the feed-forward split).
    """

    zmp_des_in_plan_m: np.ndarray
    dp_z_m: np.ndarray
    alpha: float
    support: int
    feet_in_plan_m: np.ndarray
    fz_n: np.ndarray
    moment_nm: np.ndarray
    com_rel_m: np.ndarray
    com_vel_ref_m_s: np.ndarray
    com_y_in_plan_m: float


@dataclass(frozen=True, slots=True)
class ZmpOutput:
    """What the ZMP controller gives each tick; its arrays are rewritten in place.

    Attributes:
        ankle_lift_m: Height offset of each ankle target (left, right; m): (-h / 2, h / 2), h the
            force-difference control's offset.
        foot_roll_rad: Each foot's roll target from the admittance (left, right; rad).
        foot_pitch_rad: Each foot's pitch target from the admittance (left, right; rad).
        com_shift_m: The CoM-reference shift (x, y; m), plan axes.
        ankle_torque_nm: The ankle feed-forward torque of each foot, [pitch, roll] (2x2; N m).
    """

    ankle_lift_m: np.ndarray
    foot_roll_rad: np.ndarray
    foot_pitch_rad: np.ndarray
    com_shift_m: np.ndarray
    ankle_torque_nm: np.ndarray


class ZmpController:
    """State and per-tick update of the four ZMP mechanisms.

    Args:
        params: Gains and limits.
        mass_kg: Total mass.
        gravity_mps2: Gravity.
        dt_s: Tick.
    """

    def __init__(self, params: ZmpParams, mass_kg: float, gravity_mps2: float, dt_s: float) -> None:
        self.p = params
        self.mg = mass_kg * gravity_mps2
        self.dt = dt_s
        self._moment = LowPass(params.moment_cutoff_hz, dt_s, np.zeros(4))
        self._shift_x = LowPass(params.com_shift_cutoff_hz[0], dt_s)
        self._shift_y = LowPass(params.com_shift_cutoff_hz[1], dt_s)
        self.height_offset_m = 0.0
        """The force-difference control's state h (m)."""
        self.out = ZmpOutput(np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(2), np.zeros((2, 2)))
        """This tick's output (the same object every tick); the foot angles are also the
        admittance's state."""

    def reset(self) -> None:
        """Zero every state."""
        self._moment.reset(np.zeros(4))
        self._shift_x.reset(0.0)
        self._shift_y.reset(0.0)
        self.height_offset_m = 0.0
        out = self.out
        out.ankle_lift_m[:] = 0.0
        out.foot_roll_rad[:] = 0.0
        out.foot_pitch_rad[:] = 0.0
        out.com_shift_m[:] = 0.0

    def update(self, tick: ZmpInput) -> ZmpOutput:
        """One tick of all four mechanisms."""
        p, mg, alpha = self.p, self.mg, tick.alpha
        f_des = (alpha * mg, (1.0 - alpha) * mg)
        feet = tick.feet_in_plan_m.tolist()
        self._force_difference(tick.fz_n.tolist(), f_des)
        self._admittance(tick, feet, f_des)
        dp_x, dp_y = tick.dp_z_m.tolist()
        if p.ankle_feedforward:
            self._ankle_feedforward(tick.com_y_in_plan_m, feet[0][1], feet[1][1], dp_x, dp_y)
        else:
            self.out.ankle_torque_nm[:] = 0.0
        if p.com_shift:
            self._com_shift(tick.com_rel_m, tick.com_vel_ref_m_s, dp_x, dp_y)
        return self.out

    def _force_difference(self, fz_n: list[float], f_des_n: tuple[float, float]) -> None:
        """(b) Foot force-difference control: lower the leg that carries too little (m)."""
        p = self.p
        err = (fz_n[0] - fz_n[1]) - (f_des_n[0] - f_des_n[1])
        z = self.height_offset_m
        z += self.dt * (-p.force_gain_m_per_ns * err - p.force_leak_per_s * z)
        self.height_offset_m = z = min(max(z, -p.force_limit_m), p.force_limit_m)
        lift = 0.5 * z
        self.out.ankle_lift_m[:] = (-lift, lift)

    def _admittance(
        self, tick: ZmpInput, feet: list[list[float]], f_des_n: tuple[float, float]
    ) -> None:
        """(c) Ankle-torque admittance of the feet angles around the desired ZMP (rad)."""
        p, dt = self.p, self.dt
        (x_l, y_l), (x_r, y_r) = feet
        p_x, p_y = tick.zmp_des_in_plan_m.tolist()
        share = (tick.alpha, 1.0 - tick.alpha)
        m_x_all = -((y_l - p_y) * f_des_n[0] + (y_r - p_y) * f_des_n[1])
        m_y_all = (x_l - p_x) * f_des_n[0] + (x_r - p_x) * f_des_n[1]
        m_x_all = min(max(m_x_all, -p.moment_limit_nm), p.moment_limit_nm)
        m_y_all = min(max(m_y_all, -p.moment_limit_nm), p.moment_limit_nm)
        measured = self._moment.update(tick.moment_nm.ravel()).tolist()
        lim, gain = p.admittance_limit_rad, p.admittance_gain
        rolls, pitches = self.out.foot_roll_rad.tolist(), self.out.foot_pitch_rad.tolist()
        for foot in range(2):
            swing = tick.support == 1 - foot
            leak = p.admittance_leak_swing_per_s if swing else p.admittance_leak_per_s
            roll, pitch = rolls[foot], pitches[foot]
            roll += dt * (-gain * (share[foot] * m_x_all - measured[2 * foot]) - leak * roll)
            pitch += dt * (-gain * (share[foot] * m_y_all - measured[2 * foot + 1]) - leak * pitch)
            rolls[foot] = min(max(roll, -lim), lim)
            pitches[foot] = min(max(pitch, -lim), lim)
        self.out.foot_roll_rad[:] = rolls
        self.out.foot_pitch_rad[:] = pitches

    def _ankle_feedforward(
        self, com_y_m: float, y_left_m: float, y_right_m: float, dp_x_m: float, dp_y_m: float
    ) -> None:
        """(d) The direct ankle torque F dp_z (N m), F split by the CoM's lateral position."""
        alpha_c = min(max((com_y_m - y_right_m) / (y_left_m - y_right_m), 0.0), 1.0)
        force_l, force_r = alpha_c * self.mg, (1.0 - alpha_c) * self.mg
        self.out.ankle_torque_nm[:] = (
            (force_l * dp_x_m, -force_l * dp_y_m),
            (force_r * dp_x_m, -force_r * dp_y_m),
        )

    def _com_shift(
        self, com_rel_m: np.ndarray, com_vel_ref_m_s: np.ndarray, dp_x_m: float, dp_y_m: float
    ) -> None:
        """(a) The small CoM-reference shift (m) from a CoM-servo model."""
        p = self.p
        gx, gy = p.com_shift_gain_x, p.com_shift_gain_y
        rel_x, rel_y = com_rel_m.tolist()
        vel_x, vel_y = com_vel_ref_m_s.tolist()
        u_x = -(gx[0] * rel_x + gx[1] * vel_x) + p.com_shift_ff[0] * dp_x_m
        u_y = -(gy[0] * rel_y + gy[1] * vel_y) + p.com_shift_ff[1] * dp_y_m
        sx = self._shift_x.update(u_x)
        sy = self._shift_y.update(u_y)
        lx, ly = p.com_shift_limit_m
        self.out.com_shift_m[:] = (
            p.com_shift_scale[0] * min(max(sx, -lx), lx),
            p.com_shift_scale[1] * min(max(sy, -ly), ly),
        )
