"""The joint names of TOCABI's groups: plain names, importable without MuJoCo or Pinocchio.

The configuration's schema names the CAM joints; the index maps built from these names at load
time are in ``camctl.robot.joints``.
"""

from __future__ import annotations

LEG_JOINTS: tuple[str, ...] = tuple(
    f"{side}_{name}_Joint"
    for side in ("L", "R")
    for name in ("HipYaw", "HipRoll", "HipPitch", "Knee", "AnklePitch", "AnkleRoll")
)
WAIST_JOINTS: tuple[str, ...] = ("Waist1_Joint", "Waist2_Joint", "Upperbody_Joint")
ARM_JOINTS: tuple[str, ...] = tuple(
    f"{side}_{name}_Joint"
    for side in ("L", "R")
    for name in (
        "Shoulder1",
        "Shoulder2",
        "Shoulder3",
        "Armlink",
        "Elbow",
        "Forearm",
        "Wrist1",
        "Wrist2",
    )
)
NECK_JOINTS: tuple[str, ...] = ("Neck_Joint", "Head_Joint")
CAM_JOINTS: tuple[str, ...] = (
    "Waist2_Joint",  # waist pitch
    "Upperbody_Joint",  # waist roll
    "L_Shoulder2_Joint",  # left shoulder pitch
    "L_Shoulder3_Joint",  # left shoulder roll
    "L_Elbow_Joint",
    "R_Shoulder2_Joint",
    "R_Shoulder3_Joint",
    "R_Elbow_Joint",
)
"""The 8 upper-body joints the CAM controllers drive (authors' fact sheet 7.1)."""
