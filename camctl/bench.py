"""Speed: trials against physics alone, cost per tick by stage, QP latency per backend.

Each controller's trial is timed against the same number of MuJoCo steps under a PD hold, its
loop split by stage, and the QPs recorded from the hqp_cam trial are replayed on every installed
backend: the first pass gives the latency a loop sees on this machine (its jitter included),
the best of three passes per problem the solver's own.

All numbers of one report come from one run on one machine, so their ratios are meaningful;
absolute times are not comparable across machines.
"""

from __future__ import annotations

import copy
import time
from collections.abc import Callable, Sequence

import mujoco
import numpy as np
import pandas as pd

from camctl.cam.controller import CamUpperBody
from camctl.config import CamctlConfig, load_config
from camctl.controllers import Controller
from camctl.hqp import Item, solve_stack
from camctl.hqp.daqp_level import DaqpLevel
from camctl.hqp.stack import INSTALLED
from camctl.metrics import WalkerTiming
from camctl.robot.model import load_robot
from camctl.sim.pd import JointCommand, JointPD
from camctl.sim.sensors import ModelState
from camctl.stage_clock import StageClock
from camctl.trial import Trial, TrialResult, _gains, frozen_heap, initial_data

BACKENDS = ("daqp", "daqp_qpsolvers", "quadprog", "piqp", "proxqp", "osqp")
REPLAY_PASSES = 3
"""Passes over the recorded QPs per backend; p50/p99 of the first, and of each problem's best."""
Problem = list[list[Item]]


def physics_only_s(cfg: CamctlConfig, n_ticks: int) -> float:
    """Wall time of n_ticks MuJoCo steps of the same model under a joint PD hold (s)."""
    robot = load_robot(cfg.robot)
    model = robot.mj_model
    data = initial_data(cfg, robot)  # the trial's own start
    kp, kd = _gains(cfg, robot)
    qa, va = robot.joints.mj_qpos, robot.joints.mj_dof
    q0 = data.qpos[qa].copy()
    limit = robot.torque_limit_nm
    start = time.perf_counter()
    for _ in range(n_ticks):
        data.ctrl[:] = np.clip(kp * (q0 - data.qpos[qa]) - kd * data.qvel[va], -limit, limit)
        mujoco.mj_step(model, data)
    return time.perf_counter() - start


class RecordingPD(JointPD):
    """A trial's joint PD that also keeps the torques it returns, one row per tick (N m).

    The recording is one row copy per tick, in the trial's PD stage.

    Args:
        joint_pd: The trial's PD (its gains and limits are taken over).
        n_ticks: The trial's ticks.
    """

    def __init__(self, joint_pd: JointPD, n_ticks: int) -> None:
        super().__init__(joint_pd.kp, joint_pd.kd, joint_pd.limit)
        self.torques_nm = np.empty((n_ticks, len(joint_pd.kp)))  # a trial steps at most n_ticks
        self.ticks = 0

    def torques(self, command: JointCommand, state: ModelState) -> np.ndarray:
        """The PD's torques (N m), recorded."""
        tau = super().torques(command, state)
        self.torques_nm[self.ticks] = tau
        self.ticks += 1
        return tau


def physics_replay_s(trial: Trial, torques_nm: np.ndarray) -> tuple[float, bool]:
    """Wall time of a trial's physics replayed open loop, and whether it is the same trajectory.

    From the trial's initial state, each tick's recorded joint torques and the trial's push are
    set and MuJoCo steps, with no controller in between. MuJoCo is deterministic, so these are
    the trial's own steps, contacts and solver iterations; against the steps in the loop this
    separates the physics a walk costs from what the controller running between the steps
    costs mj_step (its caches evicted).

    Args:
        trial: A finished trial.
        torques_nm: The joint torques of each of its ticks (ticks x joints, N m).

    Returns:
        (wall time in s, whether the replay ends at the trial's final qpos to the bit).
    """
    model, robot = trial.robot.mj_model, trial.robot
    data = initial_data(trial.cfg, robot)
    push = trial.push
    with frozen_heap():  # as in the trial loop
        start = time.perf_counter()
        for tick, tau in enumerate(torques_nm):
            data.ctrl[:] = tau
            push.apply(model, data, tick)
            mujoco.mj_step(model, data)
        elapsed = time.perf_counter() - start
    return elapsed, bool(np.array_equal(data.qpos, trial.data.qpos))


def _recorder(problems: list[Problem], every: int) -> Callable[[Controller], None]:
    """An ``inspect`` hook that records every ``every``-th QP of a CAM controller."""

    def hook(controller: Controller) -> None:
        upper = getattr(controller, "upper_body", None)
        if not isinstance(upper, CamUpperBody):
            return
        seen = [0]

        def record(levels: list[list[Item]]) -> None:
            if seen[0] % every == 0:
                problems.append(copy.deepcopy(levels))  # the arrays are rewritten every tick
            seen[0] += 1

        upper.recorder = record

    return hook


def _replay(problems: Sequence[Problem], backend: str) -> list[float]:
    """Backend time of each recorded stack in order (s).

    The native backend keeps one workspace over the sequence, as the loop does tick to tick.
    """
    workspace: list[DaqpLevel] = []
    return [
        solve_stack(levels, solver=backend, workspace=workspace).solve_time_s for levels in problems
    ]


ALONE_REPEATS = 1000
"""Calls per stage when the stages are timed alone (``stages_alone_us``)."""


def stages_alone_us(cfg: CamctlConfig, repeats: int = ALONE_REPEATS) -> dict[str, float]:
    """Each stage's cost per call when run alone, back to back at one state (us).

    The trial runs to the end of its push, where the CAM acts (mid-trial without one: an
    upper body at rest solves nothing, ``CamUpperBody.holds_at_rest``); then the state stage
    (sensors, fall check) and the controller's update (its stage clock splits walking,
    balance and upper body) are each called ``repeats`` times with nothing in between. Against
    the loop's cost per stage this shows what running mj_step between the blocks costs them
    (caches that mj_step's working set evicts); the controller keeps updating at a frozen
    state, so its values drift, not its cost.
    """
    trial = Trial(cfg)
    end = trial.push.end_tick
    trial.run(until_tick=end if 0 < end < trial.n_ticks else trial.n_ticks // 2)
    sensors, data, controller = trial.sensors, trial.data, trial.controller
    clock = getattr(controller, "clock", StageClock())  # a walking controller's own
    before = dict(clock.seconds)
    with frozen_heap():  # as in the trial loop
        began = time.perf_counter()
        for _ in range(repeats):
            state = sensors.read(data)
            trial.fall.fallen(data)
        alone = {"state_alone_us": 1e6 * (time.perf_counter() - began) / repeats}
        for _ in range(repeats):
            controller.update(state)
    for stage, seconds in before.items():
        alone[f"{stage}_alone_us"] = 1e6 * (clock.seconds[stage] - seconds) / repeats
    return alone


def _controller_row(
    name: str, result: TrialResult, physics_s: float, replay: tuple[float, bool]
) -> dict[str, object]:
    """A controller's row: wall times (s), their ratios, and the cost of each stage per tick (us).

    Args:
        name: The controller.
        result: Its trial.
        physics_s: Wall time of as many MuJoCo steps under a PD hold (s).
        replay: ``physics_replay_s`` of the trial.
    """
    n = result.ticks
    wall = result.metrics.base.wall_time_s
    us = {k: 1e6 * v / n for k, v in result.stage_s.items()}
    timing = result.metrics.controller.walker or WalkerTiming(0.0, 0.0, 0.0)  # stand: none
    per_tick = {  # us per tick spent in each part of the controller
        "walking": 1e6 * timing.walking_s / n,
        "balance": 1e6 * timing.balance_s / n,
        "upper_body": 1e6 * timing.upper_body_s / n,
    }
    return {
        "controller": name,
        "ticks": n,
        "wall_s": wall,
        "real_time_factor": result.metrics.base.real_time_factor,
        "physics_only_s": physics_s,
        "wall_over_physics": wall / physics_s,
        "state_us": us["state"],
        "walking_us": per_tick["walking"],
        "balance_us": per_tick["balance"],
        "upper_body_us": per_tick["upper_body"],
        "pd_log_us": us["pd"],
        "physics_us": us["physics"],
        "total_us": 1e6 * wall / n,
        "physics_in_loop_over_physics_only": us["physics"] * n / (1e6 * physics_s),
        "physics_replay_us": 1e6 * replay[0] / n,
        "replay_identical": replay[1],
        "survived": result.metrics.base.survived,
    }


def _bench_controller(
    name: str,
    overrides: Sequence[str],
    problems: list[Problem],
    record_every: int,
    progress: Callable[[str], None] | None,
) -> dict[str, object]:
    """Time a controller's trial and as many physics-only steps; its row of the table.

    The hqp_cam trial appends one QP every ``record_every`` ticks to ``problems``.
    """
    cfg = load_config([*overrides, f"controller={name}"])
    if progress is not None:
        progress(f"trial {name}")
    hook = _recorder(problems, record_every) if name == "hqp_cam" else None
    trial = Trial(cfg, inspect=hook)
    recording = trial.pd = RecordingPD(trial.pd, trial.n_ticks)
    result = trial.run().result()
    if progress is not None:
        progress(f"physics only, {result.ticks} steps; the trial's physics replayed")
    physics = physics_only_s(cfg, result.ticks)
    replay = physics_replay_s(trial, recording.torques_nm[: recording.ticks])
    if progress is not None:
        progress(f"stages alone, {ALONE_REPEATS} calls each")
    return {**_controller_row(name, result, physics, replay), **stages_alone_us(cfg)}


def _bench_backend(problems: Sequence[Problem], backend: str) -> dict[str, object]:
    """A backend's row: mean, p50 and p99 of its first pass, p50 and p99 of the best (us).

    Several passes over the problems: the first as a loop would see it, machine jitter
    included; the per-problem minimum over the passes is the solver's own latency.
    """
    with frozen_heap():  # as in the trial loop
        passes = 1e6 * np.array([_replay(problems, backend) for _ in range(REPLAY_PASSES)])
    first, best = passes[0], passes.min(axis=0)
    return {
        "backend": backend,
        "problems": len(first),
        "mean_us": float(first.mean()),
        "p50_us": float(np.percentile(first, 50)),
        "p99_us": float(np.percentile(first, 99)),
        f"p50_best_of_{REPLAY_PASSES}_us": float(np.percentile(best, 50)),
        f"p99_best_of_{REPLAY_PASSES}_us": float(np.percentile(best, 99)),
    }


def bench(
    overrides: Sequence[str] = (),
    controllers: Sequence[str] = ("zmp_only", "qp_cam", "hqp_cam"),
    record_every: int = 20,
    progress: Callable[[str], None] | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Benchmark the controllers on one scenario and the QP backends on its recorded problems.

    Args:
        overrides: Hydra overrides of the scenario (default: the paper's Fig. 6).
        controllers: Controllers to run.
        record_every: Record one QP every this many ticks of the hqp_cam trial.
        progress: Called with a short description before each step.

    Returns:
        (per-controller table, per-backend table); times per tick in microseconds.
    """
    problems: list[Problem] = []
    rows = [
        _bench_controller(name, overrides, problems, record_every, progress) for name in controllers
    ]
    backends = []
    if not problems and progress is not None:
        progress("no QP latency table: it replays the QPs of hqp_cam, not among the controllers")
    for backend in [b for b in BACKENDS if b in INSTALLED]:
        if not problems:
            break
        if progress is not None:
            progress(f"QP latency, {backend}, {len(problems)} problems")
        backends.append(_bench_backend(problems, backend))
    return pd.DataFrame(rows), pd.DataFrame(backends)
