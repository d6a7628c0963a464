"""What ``push.pendulum.*`` configures: the rig of ``push.profile=pendulum`` and its checks.

The paper's walking experiment (Section V-C) strikes the robot's waist front to back with a
10.2 kg weight released 0.33 m above the collision point, meeting the robot at the lowest point
of its arc. The paper gives neither the weight's shape nor its rod, nor the material: the
defaults below are a steel sphere of that mass on a 1 m rod, and a stiff, dead contact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from camctl.errors import ConfigError
from camctl.validation import allowed

STEEL_DENSITY_KG_M3 = 7850.0
"""Density of the default bob (steel, kg/m^3): 10.2 kg is a sphere of radius 0.0677 m."""


def _steel_sphere_radius_m(mass_kg: float) -> float:
    """The radius (m) of a steel sphere of this mass, rounded to 0.1 mm."""
    return round((3.0 * mass_kg / (4.0 * math.pi * STEEL_DENSITY_KG_M3)) ** (1.0 / 3.0), 4)


@dataclass(frozen=True, slots=True)
class PendulumConfig:
    """A rigid bob on a massless rod, swung into the robot (``push.pendulum.*``).

    The pivot is placed, at the bob's release, so that the bob's lowest point is where it
    touches the robot: at ``push.body``'s origin (raised by ``strike_height_m``), on the
    robot's surface seen from the bob, along the push's direction (``push.azimuth_deg`` or
    ``push.direction``'s horizontal part). The bob is released at rest so that it would reach
    that point at the push's onset; before the release it is parked far from the robot.

    Attributes:
        mass_kg: The bob's mass (kg); the paper's weight: 10.2.
        radius_m: The bob's radius (m), a sphere.
        rod_length_m: From the pivot to the bob's centre (m).
        drop_height_m: Height of the bob's centre at release above its lowest point (m); the
            paper's: 0.33. 0 is no push (the bob stays parked).
        strike_height_m: Height of the collision point above ``push.body``'s origin (m);
            0: the paper's "centre of the robot's waist".
        solref: MuJoCo's contact solref of the bob, [time constant (s), damping ratio]. The
            damping ratio sets the restitution (``camctl.push.restitution``); 1 is a dead hit,
            the paper's "assuming that the weight stops". The time constant sets how long the
            impact lasts: 0.005 s gives a contact of about 12 ms on the robot (20 ms on a fixed
            block), where MuJoCo's default 0.02 s lets a 10 kg bob sink 2 cm into the robot
            over 80 ms. At least two ticks: MuJoCo clamps a shorter one.
        restitution: When set, the restitution wanted of the bob's contact: its damping ratio
            is then the one measured to give it (``camctl.push.restitution``), in place of
            ``solref``'s; 0.12 to 0.88 at the default time constant.
        solimp: MuJoCo's contact solimp of the bob (MuJoCo's default).
        friction: Sliding, torsional and rolling friction of the bob (MuJoCo's default).
        catch: Take the bob away once it has left the robot (``catch_after_s`` without
            contact after its first impact): one strike. False lets it swing on and strike
            again; a trial then has no early survival (its push never ends).
        catch_after_s: Time without contact after which the bob counts as gone (s).
    """

    mass_kg: float = field(default=10.2, metadata=allowed(gt=0.0, le=1000.0))
    radius_m: float = field(default=_steel_sphere_radius_m(10.2), metadata=allowed(gt=0.0, le=1.0))
    rod_length_m: float = field(default=1.0, metadata=allowed(gt=0.0, le=20.0))
    drop_height_m: float = field(default=0.33, metadata=allowed(ge=0.0, le=40.0))
    strike_height_m: float = field(default=0.0, metadata=allowed(ge=-1.0, le=1.0))
    solref: list[float] = field(
        default_factory=lambda: [0.005, 1.0], metadata=allowed(length=2, gt=0.0, le=10.0)
    )
    restitution: float | None = field(default=None, metadata=allowed(ge=0.0, le=1.0))
    solimp: list[float] = field(
        default_factory=lambda: [0.9, 0.95, 0.001, 0.5, 2.0], metadata=allowed(length=5, gt=0.0)
    )
    friction: list[float] = field(
        default_factory=lambda: [1.0, 0.005, 0.0001], metadata=allowed(length=3, ge=0.0)
    )
    catch: bool = True
    catch_after_s: float = field(default=0.02, metadata=allowed(gt=0.0, le=10.0))

    @property
    def rig(self) -> tuple[float, ...]:
        """What the MuJoCo scene is built from: the values a sweep branch may not change."""
        return (
            self.mass_kg,
            self.radius_m,
            self.rod_length_m,
            *self.solref,
            -1.0 if self.restitution is None else self.restitution,
            *self.solimp,
            *self.friction,
        )


def check_pendulum(p: PendulumConfig, dt_s: float) -> None:
    """The rig's relations: a release point the bob falls from, a contact MuJoCo keeps.

    Raises:
        ConfigError: A drop height the rod cannot reach (at most twice its length, where the
            bob would balance on top), a solref time constant under two ticks, or a solimp
            MuJoCo refuses or bends (widths below 1, a power below 1).
    """
    if p.drop_height_m >= 2.0 * p.rod_length_m:
        raise ConfigError(
            "push.pendulum.drop_height_m",
            f"must be below twice push.pendulum.rod_length_m ({2.0 * p.rod_length_m:g} m), "
            f"where the bob would rest on top; got {p.drop_height_m:g}",
        )
    d0, dwidth = p.solimp[0], p.solimp[1]
    if not (d0 < 1.0 and dwidth < 1.0 and p.solimp[4] >= 1.0):
        raise ConfigError(
            "push.pendulum.solimp",
            f"its first two values must be below 1 and its power at least 1, got {p.solimp}",
        )
    if p.solref[0] < 2.0 * dt_s:
        raise ConfigError(
            "push.pendulum.solref",
            f"its time constant must be at least two ticks ({2.0 * dt_s:g} s; MuJoCo clamps a "
            f"shorter one), got {p.solref[0]:g}",
        )
