"""Which factors of the gap study can change zmp_only: the ablation runs zmp_only only for those.

zmp_only computes h_des (Algorithm 1) but does not realise it, and has no CAM controller: the
damping limit, the torque cap (it pre-clips dp_c only beyond the margin, where dp_z is already
saturated), A_cam and every CAM parameter leave its trial bit for bit unchanged. The CAM
parameters cannot reach zmp_only in today's code at all; their cases guard that invariant,
on which the ablation's choice of rows rests, against a future change.
"""

import numpy as np
import pytest

from camctl.config import load_config
from camctl.trial import run_trial

pytestmark = pytest.mark.slow  # 12 short walking trials

BASE = [
    "controller=zmp_only",
    "walking.stand_s=0.3",
    "sim.duration_s=2.0",
    "push.start_s=0.6",
    "push.force_n=400",
]
CAM_ONLY = [
    "balance.cmp.damping_limit=physical",
    "balance.cmp.damping_limit=mirrored",
    "balance.cmp.damping_limit=off",
    "balance.cmp.torque_cap_nm=40",
    "controller.cam.a_cam=authors",
    "controller.cam.soft_ranges_deg.Waist2_Joint=[-40,40]",
    "controller.cam.velocity_limit_rad_s=6.283185307179586",
    "controller.cam.k_q_per_s=30",
]
# Columns that depend on h_des itself (logged, not realised) are left out of the comparison.
H_DES_COLUMNS = ["h_des_x_nms", "h_des_y_nms"]


@pytest.fixture(scope="module")
def reference():
    ts = run_trial(load_config(BASE)).timeseries
    # The push saturates Algorithm 1 and the damping limit binds afterwards: the factors act.
    physical = run_trial(load_config([*BASE, "balance.cmp.damping_limit=physical"])).timeseries
    capped = run_trial(load_config([*BASE, "balance.cmp.torque_cap_nm=40"])).timeseries
    assert ts["h_des_y_nms"].min() < -1.0
    assert np.abs(physical["h_des_y_nms"] - ts["h_des_y_nms"]).max() > 0.1
    assert np.abs(capped["h_des_y_nms"] - ts["h_des_y_nms"]).max() > 0.1
    return ts.drop(columns=H_DES_COLUMNS)


@pytest.mark.parametrize("override", CAM_ONLY)
def test_a_cam_only_factor_leaves_zmp_only_unchanged(reference, override):
    ts = run_trial(load_config([*BASE, override])).timeseries.drop(columns=H_DES_COLUMNS)
    np.testing.assert_array_equal(ts.to_numpy(), reference.to_numpy())


@pytest.mark.parametrize(
    "override", ["balance.zmp.admittance_moment_point=sensor", "gains=stiff_elbows"]
)
def test_a_factor_of_the_lower_body_or_the_arms_changes_zmp_only(reference, override):
    ts = run_trial(load_config([*BASE, override])).timeseries.drop(columns=H_DES_COLUMNS)
    assert np.nanmax(np.abs(ts["zmp_x_m"] - reference["zmp_x_m"])) > 1e-6
