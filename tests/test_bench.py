"""camctl bench: the table it computes is consistent (no timing thresholds)."""

from typer.testing import CliRunner

from camctl.bench import RecordingPD, bench, physics_replay_s
from camctl.cli import app
from camctl.config import load_config
from camctl.hqp.stack import INSTALLED
from camctl.push import Push
from camctl.trial import Trial


def test_bench_splits_the_loop_by_stage_and_replays_recorded_qps_on_every_backend():
    # 800 N from 40 ms: the CAM is asked for from 97 ms on (at rest the upper body solves no QP).
    table, backends = bench(
        ["push.start_s=0.04", "push.force_n=800", "sim.duration_s=0.15"],
        ["zmp_only", "hqp_cam"],
        record_every=10,
    )
    assert list(table["controller"]) == ["zmp_only", "hqp_cam"]
    for _, row in table.iterrows():
        assert row["ticks"] == 300
        stages = (
            row["state_us"]
            + row["walking_us"]
            + row["balance_us"]
            + row["upper_body_us"]
            + row["pd_log_us"]
            + row["physics_us"]
        )
        assert stages <= row["total_us"] * 1.001  # the stages are inside the loop's wall time
        assert row["wall_over_physics"] > 0
        assert row["walking_us"] > 0 and row["balance_us"] > 0
        for stage in ("state", "walking", "balance", "upper_body"):
            assert row[f"{stage}_alone_us"] > 0  # each stage timed alone as well
        # The trial's torques and push replayed open loop retrace it to the bit.
        assert row["replay_identical"] and row["physics_replay_us"] > 0
    # zmp_only's upper body holds its pose: a call per tick, against hqp_cam's QP solves.
    assert table.loc[0, "upper_body_us"] < 0.1 * table.loc[1, "upper_body_us"]
    expected = [
        b
        for b in ("daqp", "daqp_qpsolvers", "quadprog", "piqp", "proxqp", "osqp")
        if b in INSTALLED
    ]
    assert list(backends["backend"]) == expected
    assert (backends["problems"] == 11).all()  # every 10th of the 107 QPs (ticks 193-299)


def test_bench_cli_writes_both_csvs(tmp_path):
    out = tmp_path / "bench.csv"
    result = CliRunner().invoke(
        app,
        [
            "bench",
            "push=none",
            "sim.duration_s=0.05",
            "--controllers",
            "hqp_cam",
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    assert out.is_file() and (tmp_path / "bench-backends.csv").is_file()


def test_bench_rejects_an_unknown_controller_with_exit_2(tmp_path):
    result = CliRunner().invoke(
        app, ["bench", "--controllers", "hqp", "--out", str(tmp_path / "b.csv")]
    )
    assert result.exit_code == 2
    assert "controller: unknown option 'hqp'" in result.stderr


def test_the_physics_replay_retraces_a_pushed_trial_and_needs_its_push():
    cfg = load_config(
        ["controller=hqp_cam", "push.start_s=0.05", "push.duration_s=0.05", "sim.duration_s=0.15"]
    )
    trial = Trial(cfg)
    pd = trial.pd = RecordingPD(trial.pd, trial.n_ticks)
    trial.run()
    assert pd.ticks == trial.tick == 300
    seconds, identical = physics_replay_s(trial, pd.torques_nm[: pd.ticks])
    assert identical and seconds > 0
    trial.push = Push.from_config(
        load_config(["push=none"]).push, cfg.walking, cfg.sim.dt_s, trial.push.body
    )
    _, identical_without_push = physics_replay_s(trial, pd.torques_nm[: pd.ticks])
    assert not identical_without_push
