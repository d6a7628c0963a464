"""The atlas report: onsets resolved from the trials, gains, impulse per kg, the figures."""

import math

import pandas as pd
import pytest
import yaml

from camctl.config import load_config, to_yaml
from camctl.report.atlas import atlas_frame, polar_figure
from camctl.report.build import build_report
from camctl.robot.model import load_robot
from camctl.sweep.runner import grid
from camctl.sweep.trial_log import KEPT_METRICS

AXES = {
    "controller": ["zmp_only", "qp_cam", "hqp_cam"],
    "push.step": [3],
    "push.phase": [0.1, 0.97273],
    "push.azimuth_deg": [0, 90, 180, 270],
}
GAIN = {"zmp_only": 1.0, "qp_cam": 1.05, "hqp_cam": 1.1}


def _zmp_force_n(phase: float, azimuth: float) -> float:
    return 200.0 + azimuth / 2 + 100.0 * phase


@pytest.fixture(scope="module")
def atlas(tmp_path_factory):
    """A sweep folder as camctl sweep writes it for a small atlas, with made-up thresholds."""
    folder = tmp_path_factory.mktemp("atlas")
    base = to_yaml(load_config([]))
    (folder / "config.yaml").write_text(
        base + "\n# axes\n" + yaml.safe_dump({"axes": AXES}, sort_keys=False)
    )
    rows, trials = [], []
    for cell in grid(AXES):
        v = dict(cell.values)
        force = 2.0 * round(
            GAIN[v["controller"]] * _zmp_force_n(v["push.phase"], v["push.azimuth_deg"]) / 2.0
        )
        rows.append(
            {
                **v,
                "max_force_n": force,
                "min_fallen_force_n": force + 2,
                "monotone": True,
                "trials": 12,
                "push_impulse_ns": 0.1 * force,
            }
        )
        onset_s = 6.43 + 1.1 * v["push.phase"]
        trials.append(
            {"cell": cell.name, "force_n": force, "survived": True, "push_start_s": onset_s}
        )
    pd.DataFrame(rows).to_csv(folder / "table.csv", index=False)
    pd.DataFrame(trials).reindex(columns=["cell", "force_n", *KEPT_METRICS]).to_csv(
        folder / "trials.csv", index=False
    )
    return folder


def test_the_atlas_frame_gives_onsets_gains_and_impulse_per_kg(atlas):
    df = atlas_frame(atlas)
    assert len(df) == 3 * 2 * 4
    assert sorted(df["onset_s"].unique()) == pytest.approx([6.54, 7.5], abs=1e-4)
    # Step 3 stands on the left foot (the right foot swings first); 7.5 s is before step 4.
    support = dict(zip(df["push.phase"], df["onset_support"], strict=True))
    assert support == {0.1: "single support, left foot", 0.97273: "double support"}
    mass_kg = load_robot().mass_kg
    assert df["max_impulse_nskg"].to_numpy() == pytest.approx(0.1 * df["max_force_n"] / mass_kg)
    zmp = df[df["controller"] == "zmp_only"].set_index(["push.phase", "push.azimuth_deg"])
    for _, r in df[df["controller"] == "hqp_cam"].iterrows():
        base = zmp.loc[(r["push.phase"], r["push.azimuth_deg"]), "max_force_n"]
        assert r["over_zmp_only_pct"] == pytest.approx(100 * (r["max_force_n"] / base - 1))
    assert df.loc[df["controller"] == "zmp_only", "over_zmp_only_pct"].eq(0).all()


def test_the_polar_plot_has_a_panel_per_onset_and_a_closed_curve_per_controller(atlas):
    fig = polar_figure(atlas_frame(atlas))
    assert len(fig.axes) == 2
    for ax in fig.axes:
        curves = [line for line in ax.get_lines() if len(line.get_xdata()) == 5]
        assert len(curves) == 3
        for line in curves:
            assert line.get_xdata()[0] == line.get_xdata()[-1]  # closed around the azimuths
            assert line.get_ydata()[0] == line.get_ydata()[-1]
    paper = [line for line in fig.axes[1].get_lines() if line.get_marker() == "*"]
    assert [line.get_xdata()[0] for line in paper[:3]] == [math.pi] * 3  # the paper's -x push


def test_the_report_of_an_atlas_writes_its_figures_and_table(atlas, tmp_path):
    written = build_report([atlas], tmp_path)
    names = {p.name for p in written}
    assert {"atlas.csv", "atlas_polar.png", "atlas_gain.png", "report.md"} <= names
    text = (tmp_path / "report.md").read_text()
    assert "## Push atlas" in text and "hqp_cam N (N s/kg)" in text
    df = pd.read_csv(tmp_path / "atlas.csv")
    for _, r in df[df["controller"] != "zmp_only"].iterrows():
        assert (
            f"{r['max_force_n']:.0f} ({r['max_impulse_nskg']:.3f}) "
            f"({r['over_zmp_only_pct']:+.1f} %)" in text
        )
