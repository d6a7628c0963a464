"""The robustness study's report: F50 per axis level and controller, gains, the figure."""

import pandas as pd
import pytest

from camctl.report.build import build_report
from camctl.report.robustness import is_robustness, robustness_frame


def _sweep(folder, rows, survival=None):
    folder.mkdir(parents=True)
    pd.DataFrame(rows).to_csv(folder / "table.csv", index=False)
    if survival is not None:
        pd.DataFrame(survival).to_csv(folder / "survival.csv", index=False)


@pytest.fixture()
def study(tmp_path):
    push = tmp_path / "robustness" / "paper"
    cells = lambda zmp, hqp, **axis: [  # noqa: E731
        {"controller": c, **axis, "max_force_n": f, "min_fallen_force_n": f + 1.0}
        for c, f in (("zmp_only", zmp), ("hqp_cam", hqp))
    ]
    _sweep(push / "baseline", cells(343.0, 357.0))
    _sweep(
        push / "delay",
        cells(344.0, 358.0, **{"sensing.delay_ticks": 2})
        + cells(344.0, 330.0, **{"sensing.delay_ticks": 4}),
    )
    seeds = [
        {"controller": "zmp_only", "sim.seed": 0, "max_force_n": 300.0, "min_fallen_force_n": 301.0}
    ]
    _sweep(
        push / "noise_1x",
        seeds,
        survival=[
            {
                "controller": "zmp_only",
                "seeds": 5,
                "f50_force_n": 350.0,
                "f50_lo_force_n": 330.0,
                "f50_hi_force_n": 370.0,
            },
            {
                "controller": "hqp_cam",
                "seeds": 5,
                "f50_force_n": 364.0,
                "f50_lo_force_n": 344.0,
                "f50_hi_force_n": 384.0,
            },
        ],
    )
    return push


def test_each_level_gets_its_f50_interval_and_gain_over_zmp_only(study):
    assert is_robustness(study) and not is_robustness(study / "baseline")
    df = robustness_frame(study).set_index(["axis", "level", "controller"])
    assert df.loc[("delay", 0.0, "hqp_cam"), "f50_n"] == 357.5  # the baseline is level 0
    assert df.loc[("delay", 2.0, "hqp_cam"), "f50_n"] == 330.5  # 4 ticks are 2 ms
    assert df.loc[("delay", 1.0, "hqp_cam"), "gain_pct"] == pytest.approx(100 * (358.5 / 344.5 - 1))
    assert df.loc[("noise", 1.0, "hqp_cam"), ["f50_n", "f50_lo_n", "f50_hi_n"]].tolist() == [
        364.0,
        344.0,
        384.0,
    ]
    assert df.loc[("noise", 1.0, "hqp_cam"), "gain_pct"] == pytest.approx(4.0)
    assert df.loc[("delay", 1.0, "zmp_only"), ["f50_lo_n", "f50_hi_n"]].tolist() == [344.0, 345.0]


def test_the_report_draws_the_study_and_not_its_sweeps_one_by_one(study, tmp_path):
    out = tmp_path / "report"
    written = build_report([study.parent], out)
    assert out / "robustness.png" in written and out / "robustness.csv" in written
    text = (out / "report.md").read_text()
    assert "F50 against one imperfection" in text and "## Sweep" not in text
