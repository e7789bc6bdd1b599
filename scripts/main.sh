#!/usr/bin/env bash
# The main job: install, build, run the paper's scenario with both solvers (the comparison
# table), then `ikbench report`: every experiment of the paper rerun, figures and
# out/report/report.md + report.html written from the data just produced. Everything goes to
# out/ (ignored): the tree stays as it was cloned. reports/ is the committed reference copy,
# rewritten only on purpose (scripts/reference_report.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/release/bin/ikbench run scenarios/figure8.yaml --out out/figure8
build/release/bin/ikbench report --out out/report
