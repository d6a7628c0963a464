"""Headless MuJoCo stepping at 2 kHz: joint PD, sensors, fall detection, foot slip."""

from camctl.sim.fall import FallDetector
from camctl.sim.pd import JointPD
from camctl.sim.sensors import ModelState, Sensors

__all__ = ["FallDetector", "JointPD", "ModelState", "Sensors"]
