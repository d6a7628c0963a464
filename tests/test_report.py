"""camctl report: figures and report.md from run and sweep folders."""

import pandas as pd
from typer.testing import CliRunner

from camctl.cli import app

runner = CliRunner()
SHORT = [
    "push.start_s=0.1",
    "push.duration_s=0.05",
    "sim.duration_s=0.3",
    "walking.stand_s=0.2",
    "sim.snapshot_times_s=[0.1,0.25]",
]


def test_report_draws_the_cam_figure_and_table_from_folders(tmp_path):
    for controller in ("hqp_cam", "qp_cam", "zmp_only"):
        result = runner.invoke(
            app,
            [
                "run",
                f"controller={controller}",
                *SHORT,
                "--out",
                str(tmp_path / "runs" / controller),
                "-q",
            ],
        )
        assert result.exit_code == 0, result.output
    sweep = tmp_path / "sweep"
    sweep.mkdir()
    rows = [
        {
            "controller": c,
            "robot.foot_scale": s,
            "max_force_n": f,
            "min_fallen_n": f + 1,
            "monotone": True,
            "trials": 17,
            "paper_n": 0.0,
            "over_zmp_only_pct": 0.0,
        }
        for c, base in (("zmp_only", 340), ("qp_cam", 350), ("hqp_cam", 355))
        for s, f in ((1.0, base), (0.85, base - 50), (0.7, base - 100))
    ]
    pd.DataFrame(rows).to_csv(sweep / "table.csv", index=False)
    (sweep / "table.md").write_text("| table |\n")
    out = tmp_path / "report"
    result = runner.invoke(app, ["report", str(tmp_path / "runs"), str(sweep), "--out", str(out)])
    assert result.exit_code == 0, result.output
    names = sorted(p.name for p in out.iterdir())
    report = (out / "report.md").read_text()
    # The snapshot strip needs an offscreen OpenGL context (MUJOCO_GL); without one it is skipped.
    strip = ["snapshots_350n.pdf", "snapshots_350n.png"] if "snapshots_350n.png" in names else []
    assert strip or "Snapshot strip skipped" in report
    expected = sorted(
        ["cam_cp_350n.pdf", "cam_cp_350n.png", "report.md", "table1.pdf", "table1.png", *strip]
    )
    assert names == expected
    assert (
        "(the paper's Fig. 6)" in report and "| hqp_cam |" in report and "![](table1.png)" in report
    )
    assert (out / "cam_cp_350n.png").stat().st_size > 10_000


def test_report_on_a_folder_without_runs_is_a_clear_error(tmp_path):
    result = runner.invoke(app, ["report", str(tmp_path), "--out", str(tmp_path / "r")])
    assert result.exit_code == 2
    assert "holds no run folder" in result.stderr
