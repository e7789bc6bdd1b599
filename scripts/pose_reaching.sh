#!/usr/bin/env bash
# The pose-reaching benchmark (docs/design.md "Pose reaching"): TRAC-IK's protocol (10 000
# random reachable poses per arm, 6-D within 1e-5 per axis, 5 ms per query, mid-range seeds) with
# every solver on the four built-in arms, as sweeps (scenarios/pose_reaching/<robot>.yaml) on all
# cores; then the table beside TRAC-IK's published figures (scripts/pose_reaching_table.py) in
# out/pose_reaching/table.md. Usage: scripts/pose_reaching.sh [extra `ikbench sweep` options],
# e.g. --jobs 1. Rates depend on the machine's speed and load (the limit is wall time).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=out/pose_reaching
robots=()
for f in scenarios/pose_reaching/*.yaml; do
  robot=$(basename "$f" .yaml)
  robots+=("$robot")
  build/release/bin/ikbench sweep "$f" --out "$out/$robot" --jobs "$(nproc)" --fresh "$@"
done
/usr/bin/python3 scripts/pose_reaching_table.py "$out" "${robots[@]}" | tee "$out/table.md"
