"""The TOCABI model: MuJoCo and Pinocchio loading, foot scaling, joint groups, state conversion."""

from camctl.robot.joints import JointGroups, JointMap
from camctl.robot.model import MODELS_DIR, Robot, load_robot
from camctl.robot.state import StateConverter

__all__ = ["MODELS_DIR", "JointGroups", "JointMap", "Robot", "StateConverter", "load_robot"]
