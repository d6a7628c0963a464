#!/usr/bin/env bash
# The paper's QP weight-ratio ablation: QP-CAM at w_cam:w_init = 5:1 and 10:1 under the 350 N
# push (compare with hqp_cam and qp_cam 1:1 of fig6.sh). About 1 min on a 2-core machine.
set -euo pipefail
out=${1:-reports/paper/weight_ratio}
rm -rf "$out"
camctl run controller=qp_cam_5to1 push=paper_350n --out "$out/qp_cam_5to1" -q &
camctl run controller=qp_cam_10to1 push=paper_350n --out "$out/qp_cam_10to1" -q
wait
