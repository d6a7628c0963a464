"""The configuration schema: typed, frozen dataclasses; the values live in ``camctl/conf/``."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from omegaconf import MISSING

from camctl.balance.params import BalanceConfig
from camctl.cam.params import CamParams
from camctl.push.params import PushConfig
from camctl.robot.params import RobotConfig
from camctl.sensing.params import SensingConfig
from camctl.validation import allowed
from camctl.verdict.params import VerdictConfig
from camctl.walking.plan import WalkingParams


@dataclass(frozen=True, slots=True)
class FallConfig:
    """Fall-detection thresholds; a fall ends the trial."""

    min_pelvis_height_m: float = field(
        default=0.55, metadata=allowed(ge=0.0, lt=0.93, hint="the pelvis starts at 0.93 m")
    )
    max_trunk_tilt_deg: float = field(default=45.0, metadata=allowed(gt=0.0, le=180.0))
    non_sole_contact: bool = True


@dataclass(frozen=True, slots=True)
class SimConfig:
    """Simulation rate, length and logging.

    Attributes:
        dt_s: Physics and control tick (s).
        duration_s: Trial length (s).
        log_every: Ticks between time-series rows.
        snapshot_times_s: Times (s) at which the full MuJoCo qpos is saved (snapshots.csv),
            for the report's snapshot strip.
        pose_fps: Frames per second of the poses saved for ``camctl render`` (poses.csv: the
            qpos and the mocap positions, a pendulum's pivot); 0 saves none.
        seed: Seed of the trial's random draws (``sensing``'s noise and bias).
        fall: Fall-detection thresholds.
        verdict: When a trial's outcome is known early, and when its end is settled.
    """

    dt_s: float = field(
        default=0.0005, metadata=allowed(ge=1e-4, le=2e-3, hint="the paper: 0.0005")
    )
    duration_s: float = field(default=24.0, metadata=allowed(gt=0.0, le=600.0))
    log_every: int = field(default=10, metadata=allowed(ge=1))
    snapshot_times_s: list[float] = field(
        default_factory=lambda: [7.4, 7.7, 8.0, 8.4, 8.9, 9.6], metadata=allowed(ge=0.0)
    )
    pose_fps: float = field(default=30.0, metadata=allowed(ge=0.0, le=200.0))
    seed: int = field(default=0, metadata=allowed(ge=0, le=1e18))
    fall: FallConfig = field(default_factory=FallConfig)
    verdict: VerdictConfig = field(default_factory=VerdictConfig)


@dataclass(frozen=True, slots=True)
class ControllerConfig:
    """The controller under study.

    Attributes:
        name: A controller of ``camctl.controllers.registry.REGISTRY`` (named, not imported:
            the schema imports no controller).
        gravity_compensation: Add contact-consistent gravity torques to the joint PD.
        upper_body_init_deg: Initial upper-body pose (deg) by joint name; other joints keep
            the keyframe. The authors' CAM initial pose.
        cam: Parameters of the CAM controllers (qp_cam, hqp_cam).
    """

    name: str = field(
        default="hqp_cam", metadata=allowed(choices_of="camctl.controllers.registry.REGISTRY")
    )
    gravity_compensation: bool = True
    upper_body_init_deg: dict[str, float] = field(default=MISSING)  # from the preset
    cam: CamParams = field(default_factory=CamParams)


@dataclass(frozen=True, slots=True)
class SolverConfig:
    """QP backend of the CAM controllers.

    ``daqp``: DAQP's own API, its buffers kept per level; ``daqp_qpsolvers``: the same solver
    through qpsolvers; or another qpsolvers backend name.
    """

    name: str = "daqp"


@dataclass(frozen=True, slots=True)
class GainsConfig:
    """Joint PD gains: joint name -> [kp N m/rad, kd N m s/rad]."""

    joints: dict[str, list[float]] = field(
        default=MISSING, metadata=allowed(ge=0.0, length=2)
    )  # from the preset


EXECUTORS = ("local", "dask")
"""Where a sweep's trials run (``sweep.executor``)."""


@dataclass(frozen=True, slots=True)
class SweepConfig:
    """A max-force sweep over a grid of config values (``camctl sweep``).

    Attributes:
        axes: Config key -> the values it takes; the grid is their product.
        key: The number of the configuration searched (``push.force_n``: the max force in N;
            ``push.impulse_ns``: the max impulse in N s; a key outside ``push`` needs
            ``branch: false``); the bounds, resolution and neighbourhood are in its unit.
        lo: A value every cell should survive; evaluated if the answer reaches it.
        hi: A value every cell should fall under; evaluated if the answer reaches it.
        resolution: Resolution of the answer.
        split: Where each probe sits in the bracket, in (0, 1): 0.5 is bisection; above it
            more probes fall, and a fall ends a trial early (same answer, less simulation).
        neighbourhood: Offsets re-checked below and above the threshold.
        neighbourhood_reuse: An offset but the outermost is not re-checked when a trial of
            the search already ran at least that far and less than the next offset beyond the
            threshold; false: every offset is.
        fall_rate_per_s: With one probe a round, a bracket probe goes where the fall times of
            the two nearest falls put the threshold (exp(-rate t) linear in the value, about
            the capture point's divergence rate; ``camctl.sweep.search``), a split probe after
            an estimate the outcome contradicts; 0: always at ``split``. Moves probes: in a
            monotone cell never the answer (1/s).
        branch: Simulate each cell's walk up to the push once and branch every force from it;
            that walk, simulated on without the push, is what an early survival returns to.
        guess: ``neighbours``: open the cells in grid order, as many at a time as there are
            workers, each search galloping from the threshold its done neighbours predict
            (``camctl.sweep.prior``); ``none``: every cell at once, from the bounds.
        guess_step: The search's first step away from its guess, as a fraction of it.
        early_stop: End every trial at its first early verdict (``sim.verdict.stop``); false
            runs every trial to its end and records both verdicts (an audit).
        jobs: Local worker processes (0: one per core).
        executor: ``local`` or ``dask``.
        scheduler: Dask scheduler address; empty starts a LocalCluster.
        retries: Dask retries of a trial whose worker died.
        seeds_until_width: Above 0: a group of cells that differ only in ``sim.seed`` stops
            adding seeds once the 90 % interval of its F50 is at most this wide (the key's
            unit); the axis's seeds are the budget (``camctl.sweep.seeds``). 0: every cell runs.
        seeds_min: The seeds every group runs before it may stop.
        scan: Run every value from ``lo`` to ``hi`` at ``resolution`` in every cell instead
            of searching (``camctl.sweep.scan``): the whole band where falls and survivals
            alternate, for a cell that is not monotone.
    """

    axes: dict[str, list[Any]] = field(default=MISSING)  # from the preset
    key: str = "push.force_n"
    lo: float = field(default=150.0, metadata=allowed(ge=0.0, le=1e5))
    hi: float = field(default=600.0, metadata=allowed(gt=0.0, le=1e5))
    resolution: float = field(default=1.0, metadata=allowed(gt=0.0))
    split: float = field(default=0.7, metadata=allowed(gt=0.0, lt=1.0))
    neighbourhood: list[float] = field(
        default_factory=lambda: [5.0, 10.0], metadata=allowed(gt=0.0)
    )
    neighbourhood_reuse: bool = True
    fall_rate_per_s: float = field(default=3.0, metadata=allowed(ge=0.0, le=100.0))
    branch: bool = True
    guess: str = field(default="neighbours", metadata=allowed(choices=("neighbours", "none")))
    guess_step: float = field(default=0.04, metadata=allowed(gt=0.0, le=1.0))
    early_stop: bool = True
    jobs: int = field(default=0, metadata=allowed(ge=0, le=256))
    executor: str = field(default="local", metadata=allowed(choices=EXECUTORS))
    scheduler: str = ""
    retries: int = field(default=1, metadata=allowed(ge=0, le=10))
    seeds_until_width: float = field(default=0.0, metadata=allowed(ge=0.0, le=1e5))
    seeds_min: int = field(default=3, metadata=allowed(ge=2, le=1000))
    scan: bool = False


@dataclass(frozen=True, slots=True)
class CamctlConfig:
    """The whole configuration of one trial."""

    robot: RobotConfig = field(default_factory=RobotConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    sensing: SensingConfig = field(default_factory=SensingConfig)
    push: PushConfig = field(default_factory=PushConfig)
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    gains: GainsConfig = field(default_factory=GainsConfig)
    walking: WalkingParams = field(default_factory=WalkingParams)
    balance: BalanceConfig = field(default_factory=BalanceConfig)
    solver: SolverConfig = field(default_factory=SolverConfig)
    sweep: SweepConfig = field(default_factory=SweepConfig)
