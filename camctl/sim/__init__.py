"""Headless MuJoCo stepping at 2 kHz: joint PD, pushes, sensors, fall detection."""

from camctl.sim.fall import FallDetector
from camctl.sim.pd import JointPD
from camctl.sim.push import Push
from camctl.sim.sensors import RobotState, Sensors

__all__ = ["FallDetector", "JointPD", "Push", "RobotState", "Sensors"]
