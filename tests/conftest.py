import ctypes.util
import os
import signal

# Off-screen rendering (the snapshot strip, camctl render) where Mesa's EGL is installed; MuJoCo
# reads MUJOCO_GL when it is imported, just below.
if "MUJOCO_GL" not in os.environ and ctypes.util.find_library("EGL"):
    os.environ["MUJOCO_GL"] = "egl"

import mujoco
import numpy as np
import pytest

from camctl.robot.model import Robot, load_robot
from camctl.robot.params import RobotConfig


@pytest.fixture(scope="session")
def robot() -> Robot:
    return load_robot()


@pytest.fixture(scope="session", params=["paper_era", "latest"])
def robot_any_inertials(request: pytest.FixtureRequest, robot: Robot) -> Robot:
    """The default robot, and the robot with the newest public model's body inertials."""
    return (
        robot if request.param == "paper_era" else load_robot(RobotConfig(inertials=request.param))
    )


@pytest.fixture()
def rng() -> np.random.Generator:
    return np.random.default_rng(20221023)


def random_qpos(robot: Robot, rng: np.random.Generator) -> np.ndarray:
    """A random MuJoCo qpos: random base pose, joints uniform in +-1 rad within their range."""
    m = robot.mj_model
    qpos = robot.q_keyframe.copy()
    qpos[0:3] = rng.uniform(-1.0, 1.0, 3)
    quat = rng.normal(size=4)
    qpos[3:7] = quat / np.linalg.norm(quat)
    jm = robot.joints
    for i, adr in enumerate(jm.mj_qpos):
        lo, hi = m.jnt_range[m.actuator_trnid[i, 0]]
        qpos[adr] = rng.uniform(max(lo, -1.0), min(hi, 1.0))
    return qpos


def standing_data(robot: Robot) -> mujoco.MjData:
    """MuJoCo data of the robot standing in its keyframe, forwarded."""
    data = mujoco.MjData(robot.mj_model)
    data.qpos[:] = robot.q_keyframe
    mujoco.mj_forward(robot.mj_model, data)
    return data


def child_pids(pid: int) -> list[int]:
    """The child processes of pid (Linux /proc)."""
    found = []
    for task in os.listdir(f"/proc/{pid}/task"):
        with open(f"/proc/{pid}/task/{task}/children") as f:
            found += [int(c) for c in f.read().split()]
    return found


def is_alive(pid: int) -> bool:
    """Running (a zombie that only waits to be reaped counts as gone)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            state = next(line for line in f if line.startswith("State:"))
    except (FileNotFoundError, ProcessLookupError):
        return False
    return "Z" not in state.split()[1]


def ctrl_c_default() -> None:
    """``preexec_fn`` of a process whose Ctrl-C a test sends: SIGINT back to its default.

    A shell that starts a job in the background without job control (``cmd &`` in a script)
    starts it with SIGINT ignored, and every process inherits that: Python then keeps SIGINT
    ignored, and such a test would time its Ctrl-C on a process that cannot see it.
    """
    signal.signal(signal.SIGINT, signal.SIG_DFL)
