#!/usr/bin/env bash
# Beyond the paper: Table I's search (the paper's push, to 1 N) for busy_arms, hqp_cam with both
# hands held still above CAM, at the three foot sizes. Resumable.
set -euo pipefail
camctl sweep --axis controller=busy_arms --axis robot.foot_scale=1.0,0.85,0.7 --jobs 2 \
  --out "${1:-reports/busy_arms}"
