# Body inertials of the newest public TOCABI model (saga0619/dyros_tocabi_v2, commit 1ab8978,
# 2023) where they differ from the paper-era model (commit 023914d) that tocabi.xml describes;
# selected with robot.inertials=latest (or robot=tocabi_latest, which also takes that model's
# actuators). Per body: mass (kg), pos (CoM in the body frame, m), fullinertia about the CoM in
# the body frame [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2). Every other body is identical.
bodies:
  Head_Link:   # paper era: 0.006332 kg at (-0.0036, 0, 0.1289); total mass 94.21 -> 95.62 kg
    mass: 1.417
    pos: [0.037, 0.0, 0.071]
    fullinertia: [0.0079, 0.012, 0.01, 0.0, 0.0025, 0.0]
