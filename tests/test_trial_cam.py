"""The paper's Fig. 6 and Fig. 7 scenarios with the CAM controllers (slow)."""

import pytest

from camctl.config import load_config
from camctl.trial import run_trial

pytestmark = pytest.mark.slow


def test_fig6_hqp_survives_tracks_cam_better_and_commands_more_than_qp():
    hqp = run_trial(load_config(["controller=hqp_cam", "push=paper_350n"])).metrics
    qp = run_trial(load_config(["controller=qp_cam", "push=paper_350n"])).metrics
    assert hqp["survived"] is True, hqp
    assert hqp["qp_failures"] == 0
    # The paper's shape: HQP's RMS CAM error below QP's, HQP's peak commanded CAM larger.
    assert hqp["rms_cam_error_nms"] < qp["rms_cam_error_nms"]
    assert abs(hqp["peak_cam_cmd_y_nms"]) > abs(qp["peak_cam_cmd_y_nms"])
    # A backward push asks for negative CAM about y, and the HQP commands it.
    assert hqp["peak_cam_des_y_nms"] < -5.0
    assert hqp["peak_cam_cmd_y_nms"] < -5.0


def test_fig7_hqp_survives_the_317_n_push():
    hqp = run_trial(load_config(["controller=hqp_cam", "push=paper_317n"])).metrics
    assert hqp["survived"] is True, hqp
    assert hqp["peak_cam_des_y_nms"] < 0.0  # Algorithm 1 saturated and asked for CAM
    assert hqp["qp_failures"] == 0
