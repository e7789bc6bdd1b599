#!/usr/bin/env bash
# The main job: install, build, and run the paper's scenario with both solvers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/release/bin/ikbench run scenarios/figure8.yaml --out out/figure8
