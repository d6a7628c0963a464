#!/usr/bin/env bash
# The engine as an axis: zmp_only's CP excursion at 317 N and its threshold (Table I's search,
# foot 1.0, 1 N) on another MuJoCo release, in a venv of its own (the pinned versions of
# everything else). 3.3.0 is the oldest release camctl runs on (MjSpec's name lookups);
# the authors' 2.1 has no MjSpec. Usage: engine.sh VERSION [FOLDER]
set -euo pipefail
version="$1"
out="${2:-reports/reality_gap}"
venv="${TMPDIR:-/tmp}/camctl-mujoco-$version"
python3 -m venv "$venv"
# Every pinned package but MuJoCo, then camctl without its own MuJoCo requirement (>= 4.0.1).
grep -v -e '^mujoco' -e '^#' constraints.txt > "$venv/requirements.txt"
"$venv/bin/pip" install -q -r "$venv/requirements.txt" "mujoco==$version"
"$venv/bin/pip" install -q --no-deps -e .
[ -d "$out/runs/mujoco_${version}_zmp_only_317n" ] || "$venv/bin/camctl" run controller=zmp_only \
  push.force_n=317 sim.duration_s=10 --out "$out/runs/mujoco_${version}_zmp_only_317n" -q
"$venv/bin/camctl" sweep controller=zmp_only --axis robot.foot_scale=1.0 --jobs 2 -q \
  --out "$out/sweeps/mujoco_$version"
