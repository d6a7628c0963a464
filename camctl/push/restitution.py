"""The restitution a bob's contact gives, measured, and the damping ratio that gives a wanted one.

MuJoCo's contact is a spring-damper on the penetration, set by solref = [time constant,
damping ratio] and shaped by solimp; it has no restitution coefficient of its own. The
restitution of a linear spring-damper, exp(-pi zeta / sqrt(1 - zeta^2)), is only a guide:
solimp's impedance grows with the penetration and MuJoCo's solver softens the contact, so the
restitution is measured instead (``measured_restitution``): the bob, free, strikes a fixed block
at a set speed with gravity off, and e = |v after| / |v before|. ``damping_ratio_for`` finds the
damping ratio that gives a wanted e by bisection on that measurement (e falls as the damping
ratio grows). ``push.pendulum.restitution`` sets the bob's damping ratio that way.
"""

from __future__ import annotations

import math

import mujoco

from camctl.errors import ConfigError
from camctl.push.pendulum_params import PendulumConfig
from camctl.push.pendulum_rig import add_bob_geom

STRIKE_SPEED_M_S = 2.54
"""The speed of the calibration strike: the paper's bob at its lowest point (m/s)."""
DAMPING_RATIO_RANGE = (0.05, 1.0)
"""The damping ratios searched: 1 (critical) is the deadest hit. Below 0.05 the stiff contact
stops being a damper (a bob leaves faster than it came at 0.02, time constant 0.005 s)."""


def ideal_restitution(damping_ratio: float) -> float:
    """The restitution of a linear spring-damper of this damping ratio (a guide only)."""
    if damping_ratio >= 1.0:
        return 0.0
    return math.exp(-math.pi * damping_ratio / math.sqrt(1.0 - damping_ratio**2))


def measured_restitution(
    p: PendulumConfig, solref: list[float], dt_s: float, speed_m_s: float = STRIKE_SPEED_M_S
) -> float:
    """The restitution of the bob's contact: the free bob struck onto a fixed block.

    Args:
        p: The rig (the bob's mass, radius, solimp and friction).
        solref: The bob's solref, [time constant (s), damping ratio].
        dt_s: The timestep (s).
        speed_m_s: The speed it strikes at (m/s).

    Returns:
        |normal velocity after| / |normal velocity before| (1).
    """
    spec = mujoco.MjSpec()
    spec.option.timestep = dt_s
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.5, 0.5, 0.1], pos=[0, 0, -0.1])
    bob = spec.worldbody.add_body(pos=[0.0, 0.0, p.radius_m + 1e-3])
    bob.add_freejoint()
    add_bob_geom(bob, p, solref)
    model = spec.compile()
    data = mujoco.MjData(model)
    data.qvel[2] = -speed_m_s
    touched = False
    for _ in range(round(1.0 / dt_s)):  # a second is far longer than any contact
        mujoco.mj_step(model, data)
        if touched and data.ncon == 0:  # separated
            break
        touched = touched or data.ncon > 0
    return max(0.0, float(data.qvel[2])) / speed_m_s


def damping_ratio_for(
    restitution: float, p: PendulumConfig, dt_s: float, tolerance: float = 1e-3
) -> float:
    """The damping ratio whose measured restitution is ``restitution``, by bisection.

    Args:
        restitution: The wanted restitution, in the range the time constant allows (a stiff
            contact restitutes 0.12 to 0.88 over damping ratios 1 to 0.05, not 0 to 1).
        p: The rig; its solref's time constant is kept.
        dt_s: The timestep (s).
        tolerance: Of the damping ratio.

    Raises:
        ValueError: A restitution outside what damping ratios 0 to 1 give.
    """
    time_constant_s = p.solref[0]

    def e_of(zeta: float) -> float:
        return measured_restitution(p, [time_constant_s, zeta], dt_s)

    lo, hi = DAMPING_RATIO_RANGE  # e falls from e_of(lo) to e_of(hi)
    e_lo, e_hi = e_of(lo), e_of(hi)
    if not e_hi <= restitution <= e_lo:
        raise ValueError(
            f"a restitution of {restitution:g} is outside what this contact gives "
            f"({e_hi:.3f} to {e_lo:.3f} for damping ratios {hi:g} to {lo:g})"
        )
    while hi - lo > tolerance:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if e_of(mid) > restitution else (lo, mid)
    return 0.5 * (lo + hi)


def bob_solref(p: PendulumConfig, dt_s: float) -> list[float]:
    """The bob's solref: ``solref``, or with the damping ratio that gives ``restitution``.

    Raises:
        ConfigError: A restitution this contact cannot give.
    """
    if p.restitution is None:
        return list(p.solref)
    try:
        return [p.solref[0], damping_ratio_for(p.restitution, p, dt_s)]
    except ValueError as e:
        raise ConfigError("push.pendulum.restitution", str(e)) from None
