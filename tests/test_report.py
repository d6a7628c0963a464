"""camctl report: figures and report.md from run and sweep folders."""

import subprocess
import sys

import pandas as pd
import pytest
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


def _can_render() -> bool:
    """Whether a process of this environment can make a MuJoCo renderer (an OpenGL context).

    Asked of a separate process: a failed context can abort the process that tried.
    """
    probe = (
        "import mujoco; m = mujoco.MjModel.from_xml_string('<mujoco><worldbody/></mujoco>'); "
        "mujoco.Renderer(m, 8, 8).close()"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, timeout=120)
    return done.returncode == 0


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
            "min_fallen_force_n": f + 1,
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
    can_render = _can_render()
    result = runner.invoke(app, ["report", str(tmp_path / "runs"), str(sweep), "--out", str(out)])
    assert result.exit_code == 0, result.output
    names = sorted(p.name for p in out.iterdir())
    report = (out / "report.md").read_text()
    # The snapshot strip needs an OpenGL context: where one can be made it must be rendered,
    # and only where none can is it skipped (with the reason).
    # A 0.05 s push at 0.1 s is not the paper's: titled by its own values, no paper numbers.
    slug = "rect_350n_0.10s"
    strip = [f"snapshots_{slug}.pdf", f"snapshots_{slug}.png"] if can_render else []
    assert bool(strip) != ("Snapshot strip skipped" in report)
    expected = sorted(
        [
            f"cam_cp_{slug}.pdf",
            f"cam_cp_{slug}.png",
            "report.md",
            "table1.pdf",
            "table1.png",
            *strip,
        ]
    )
    assert names == expected
    assert (
        "## rect push of 350 N peak (17.5 N s), direction [-1.0, 0.0, 0.0], from 0.10 s" in report
    )
    assert "Fig. 6" not in report and "-9.4" not in report  # the paper's peak is not beside it
    assert "| hqp_cam |" in report and "![](table1.png)" in report
    assert (out / f"cam_cp_{slug}.png").stat().st_size > 10_000


def test_only_the_papers_push_is_reported_beside_the_papers_numbers():
    """The paper's push is 0.1 s, rectangular, along -x at the pelvis from 7.5 s, by force."""
    from camctl.report.folders import Run

    paper = {
        "force_n": 350.0,
        "duration_s": 0.1,
        "start_s": 7.5,
        "profile": "rect",
        "direction": [-1.0, 0.0, 0.0],
        "azimuth_deg": None,
        "impulse_ns": None,
        "body": "base_link",
    }

    def scenario(metrics=None, **push):
        config = {"controller": {"name": "hqp_cam"}, "push": {**paper, **push}}
        m = pd.Series(
            {"push_start_s": 7.5, "push_peak_n": 350.0, "push_impulse_ns": 35.0, **(metrics or {})}
        )
        return Run(None, "hqp_cam", config["push"]["force_n"], config, pd.DataFrame(), m).scenario

    assert scenario().paper_force_n == 350.0 and scenario().slug == "350n"
    assert scenario(azimuth_deg=180.0).paper_force_n == 350.0
    for other in (
        scenario(profile="half_sine"),
        scenario(azimuth_deg=90.0),
        scenario(impulse_ns=35.0),
        scenario(duration_s=0.2),
        scenario({"push_start_s": 7.86}),
    ):
        assert other.paper_force_n is None and "N peak" in other.title
    assert scenario(azimuth_deg=90.0).title == (
        "rect push of 350 N peak (35.0 N s), azimuth 90 deg, from 7.50 s"
    )


def test_report_on_a_folder_without_runs_is_a_clear_error(tmp_path):
    result = runner.invoke(app, ["report", str(tmp_path), "--out", str(tmp_path / "r")])
    assert result.exit_code == 2
    assert "holds no run folder" in result.stderr


def _sweep_folder(path, overrides, cells):
    """A sweep folder as camctl sweep writes it: table.csv, meta.json and config.yaml."""
    import json

    path.mkdir(parents=True)
    rows = [
        {
            "controller": c,
            "robot.foot_scale": s,
            "max_force_n": f,
            "min_fallen_force_n": f + 1,
            "monotone": True,
            "trials": 12,
            "peak_cam_cmd_y_nms": -7.0 if c != "zmp_only" else float("nan"),
            "peak_cam_y_nms": -8.0 if c != "zmp_only" else float("nan"),
            "cam_cmd_y_integral_nms2": -2.0 if c != "zmp_only" else float("nan"),
            "j_eq_x_ns": 2.3 if c != "zmp_only" else float("nan"),
            "soft_limit_time_Waist2_s": 8.0 if c != "zmp_only" else float("nan"),
        }
        for c, s, f in cells
    ]
    pd.DataFrame(rows).to_csv(path / "table.csv", index=False)
    (path / "table.md").write_text("| table |\n")
    (path / "meta.json").write_text(json.dumps({"overrides": [*overrides, "sweep.jobs=1"]}))
    (path / "config.yaml").write_text("push:\n  start_s: 7.5\n\n# axes\naxes: {}\n")


def test_sweeps_that_share_a_folder_make_a_factor_table(tmp_path):
    study = tmp_path / "ablation"
    _sweep_folder(
        study / "01_defaults",
        [],
        [("zmp_only", 1.0, 340.0), ("hqp_cam", 1.0, 357.0), ("zmp_only", 0.7, 240.0)],
    )
    # A CAM-only factor: no zmp_only of its own, so its gain is over the defaults' zmp_only.
    _sweep_folder(
        study / "02_waist_40",
        ["controller.cam.soft_ranges_deg.Waist2_Joint=[-40,40]"],
        [("hqp_cam", 1.0, 374.0), ("hqp_cam", 0.7, 264.0)],
    )
    # A factor that changes zmp_only too: its gain is over its own zmp_only.
    _sweep_folder(
        study / "03_model",
        ["robot=tocabi_latest"],
        [("zmp_only", 1.0, 320.0), ("hqp_cam", 1.0, 336.0)],
    )
    out = tmp_path / "report"
    result = runner.invoke(app, ["report", str(study), "--out", str(out)])
    assert result.exit_code == 0, result.output
    table = pd.read_csv(out / "factors.csv").set_index(["row", "controller", "robot.foot_scale"])
    assert table.loc[("01_defaults", "hqp_cam", 1.0), "over_zmp_only_pct"] == pytest.approx(5.0)
    assert table.loc[("02_waist_40", "hqp_cam", 1.0), "over_zmp_only_pct"] == pytest.approx(10.0)
    assert table.loc[("02_waist_40", "hqp_cam", 0.7), "over_zmp_only_pct"] == pytest.approx(10.0)
    assert table.loc[("02_waist_40", "hqp_cam", 1.0), "zmp_only_from"] == "defaults"
    assert table.loc[("03_model", "hqp_cam", 1.0), "over_zmp_only_pct"] == pytest.approx(5.0)
    assert table.loc[("03_model", "hqp_cam", 1.0), "zmp_only_from"] == "row"
    assert table.loc[("02_waist_40", "hqp_cam", 1.0), "waist_limit_after_push_s"] == 0.5
    md = (out / "table.md").read_text()
    assert "| 02_waist_40 | `controller.cam.soft_ranges_deg.Waist2_Joint=[-40,40]` |" in md
    assert "sweep.jobs" not in md and "10.0 *" in md
    assert (out / "factors.png").stat().st_size > 10_000
    assert "## Sweep" not in (out / "report.md").read_text()  # one table, not one per row
    # The study's folder as the output folder: a rerun reads the same rows, not its own table.
    for _ in range(2):
        again = runner.invoke(app, ["report", str(study), "--out", str(study)])
        assert again.exit_code == 0, again.output
    pd.testing.assert_frame_equal(
        pd.read_csv(study / "factors.csv"), pd.read_csv(out / "factors.csv")
    )


def test_the_table_figure_claims_the_paper_only_where_it_draws_a_paper_value():
    import math

    from camctl.report.figures import table_figure

    def labels(table):
        ax = table_figure(table).axes[0]
        return ax.get_title(), [t.get_text() for t in ax.get_legend().get_texts()]

    ours = pd.DataFrame(
        {"controller": ["busy_arms"], "robot.foot_scale": [1.0], "max_force_n": [352.0]}
    )
    title, legend = labels(ours.assign(paper_n=math.nan))  # at the paper's push, not its cell
    assert "paper" not in title and legend == ["busy_arms (camctl)"]
    title, legend = labels(ours.assign(controller="hqp_cam", paper_n=373.0))
    assert "the paper" in title and "paper, Table I" in legend


def test_the_table_figure_hatches_a_non_monotone_cell():
    from camctl.report.figures import table_figure

    table = pd.DataFrame(
        {
            "controller": ["zmp_step", "zmp_step"],
            "robot.foot_scale": [1.0, 0.85],
            "max_force_n": [600.0, 558.0],
            "monotone": [False, True],
        }
    )
    ax = table_figure(table).axes[0]
    hatches = [bar.get_hatch() for bar in ax.patches]
    assert hatches == ["//", None]
    assert "non-monotone" in [t.get_text() for t in ax.get_legend().get_texts()]
    assert [p.get_hatch() for p in ax.get_legend().get_patches()] == [None, "//"]
    ax = table_figure(table.assign(monotone=True)).axes[0]
    assert "non-monotone" not in [t.get_text() for t in ax.get_legend().get_texts()]
