"""camctl report on pendulum runs and drop-height sweeps."""

import math

import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from camctl.cli import app

runner = CliRunner()
STANDING = ["push=pendulum_paper", "push.step=null", "push.start_s=0.75", "sim.duration_s=1.2"]


def test_a_pendulum_run_is_reported_with_the_impulse_it_received(tmp_path):
    for controller in ("hqp_cam", "zmp_only"):
        result = runner.invoke(
            app,
            [
                "run",
                f"controller={controller}",
                *STANDING,
                "--out",
                str(tmp_path / controller),
                "-q",
            ],
        )
        assert result.exit_code == 0, result.output
    out = tmp_path / "report"
    result = runner.invoke(
        app, ["report", str(tmp_path / "hqp_cam"), str(tmp_path / "zmp_only"), "--out", str(out)]
    )
    assert result.exit_code == 0, result.output
    md = (out / "report.md").read_text()
    assert "## pendulum of 10.2 kg from 0.33 m, azimuth 180 deg, at 0.75 s" in md
    assert "Figs. 8-9" not in md  # not the paper's onset: no paper column
    metrics = pd.read_csv(tmp_path / "zmp_only" / "metrics.csv").iloc[0]
    row = next(line for line in md.splitlines() if line.startswith("| zmp_only |"))
    received = f"{metrics['push_impulse_ns']:.1f} ({metrics['pendulum_received_ratio']:.2f})"
    assert received in row
    assert 20.0 < metrics["push_impulse_ns"] < 30.0  # about m v = 25.9 N s
    assert (out / "cam_cp_pendulum_10.2kg_0.33m_0.75s_az180.png").is_file()


def test_a_drop_height_sweep_is_reported_as_drop_m_v_and_impulse_beside_table_1(tmp_path):
    sweep = tmp_path / "pendulum"
    sweep.mkdir()
    pd.DataFrame(
        [
            {
                "controller": "zmp_only",
                "max_drop_height_m": 0.55,
                "monotone": True,
                "push_impulse_ns": 32.0,
            }
        ]
    ).to_csv(sweep / "table.csv", index=False)
    (sweep / "config.yaml").write_text(yaml.safe_dump({"push": {"pendulum": {"mass_kg": 8.0}}}))
    table1 = tmp_path / "table1"
    table1.mkdir()
    pd.DataFrame(
        [
            {
                "controller": "zmp_only",
                "robot.foot_scale": f,
                "max_force_n": n,
                "push_impulse_ns": n / 10,
            }
            for f, n in ((1.0, 340.0), (0.7, 240.0))
        ]
    ).to_csv(table1 / "table.csv", index=False)
    (table1 / "table.md").write_text("| table |\n")
    out = tmp_path / "report"
    result = runner.invoke(app, ["report", str(sweep), str(table1), "--out", str(out), "-q"])
    assert result.exit_code == 0, result.output
    row = next(
        line
        for line in (out / "report.md").read_text().splitlines()
        if line.startswith("| zmp_only | 0.55")
    )
    nominal = 8.0 * math.sqrt(2 * 9.81 * 0.55)
    assert row.split(" | ")[2:7] == [
        f"{nominal:.1f}",
        "32.0",
        f"{32.0 / nominal:.2f}",
        "34.0",
        f"{32 / 34:.2f}",
    ]


def test_the_cp_excursion_is_taken_from_the_onsets_row_even_a_bit_after_it():
    from types import SimpleNamespace

    from camctl.report.pendulum import cp_excursion_cm

    t_s = [7.84, 7.845, 7.85, 7.855, 7.86, 7.865]
    cp_x_m = [0.072, 0.072, 0.072, 0.03, 0.004, 0.006]
    run = SimpleNamespace(
        timeseries=pd.DataFrame({"t_s": t_s, "cp_x_m": cp_x_m}), push_start_s=1570 * 0.005
    )
    assert run.push_start_s > 7.85  # 7.8500000000000005: the onset's row is 7.85's
    assert cp_excursion_cm(run) == pytest.approx(-6.8)
