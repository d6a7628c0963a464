"""The settings of a trial's verdicts (``sim.verdict``)."""

from __future__ import annotations

from dataclasses import dataclass, field

from camctl.validation import allowed


@dataclass(frozen=True, slots=True)
class VerdictConfig:
    """When a trial's outcome is known before its end, and when its end is settled.

    A trial that neither fell nor settled by its end is ``undecided``. The early verdicts are
    always computed and recorded; ``stop`` makes them end the trial (sweeps set it).

    Attributes:
        stop: End a trial at its first early verdict instead of running it to its end.
        check_every_s: Time between two checks of the early verdicts (s).
        past_recovery_margin_m: Early fall: the capture point is farther than this outside
            the feet's reach, on top of the farthest the CAM budget
            (``balance.cmp.cam_cap_nms``) can move the CMP out, for good (m).
        settled_window_s: At the end of a trial, how long its CP error must have stayed
            settled (s).
        settled_cp_error_m: At a trial's end, a |xi - xi_ref| (the walking plan's CP) below
            this over the last window is settled; above it the trial is ``undecided`` (m).
        unpushed_window_s: Early survival: how long every ``unpushed_*`` tolerance must hold
            after the push (s).
        unpushed_m: Early survival: CP, CoM, pelvis (from the feet's midpoint) and the feet's
            separation each within this of the unpushed walk at the same time (m, largest
            coordinate error; ``WalkState``).
        unpushed_m_s: ...and the CoM velocity within this (m/s).
        unpushed_nms: ...and the centroidal angular momentum within this (N m s).
        unpushed_horizon_s: How long after the push ends the unpushed walk is simulated to
            compare with (s); a trial not settled by then runs on to its end.
    """

    stop: bool = False
    check_every_s: float = field(default=0.01, metadata=allowed(gt=0.0, le=1.0))
    past_recovery_margin_m: float = field(default=0.1, metadata=allowed(ge=0.0, le=10.0))
    settled_window_s: float = field(default=1.1, metadata=allowed(gt=0.0, le=60.0))
    settled_cp_error_m: float = field(default=0.05, metadata=allowed(gt=0.0, le=1.0))
    unpushed_window_s: float = field(default=1.1, metadata=allowed(gt=0.0, le=60.0))
    unpushed_m: float = field(default=0.02, metadata=allowed(gt=0.0, le=1.0))
    unpushed_m_s: float = field(default=0.05, metadata=allowed(gt=0.0, le=10.0))
    unpushed_nms: float = field(default=2.0, metadata=allowed(gt=0.0, le=100.0))
    unpushed_horizon_s: float = field(default=5.0, metadata=allowed(gt=0.0, le=600.0))
