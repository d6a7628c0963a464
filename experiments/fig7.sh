#!/usr/bin/env bash
# The paper's Fig. 7: a 317 N backward push at the pelvis for 0.1 s from 7.5 s, the three
# controllers, nominal foot. About 2 min on a 2-core machine (two trials at a time).
set -euo pipefail
out=${1:-reports/paper/fig7}
rm -rf "$out"
camctl run controller=hqp_cam push=paper_317n --out "$out/hqp_cam" -q &
camctl run controller=qp_cam push=paper_317n --out "$out/qp_cam" -q
wait
camctl run controller=zmp_only push=paper_317n --out "$out/zmp_only" -q
