#!/usr/bin/env bash
# Regenerates the committed reference report, reports/ (report.md, report.html, figures/; the
# data stays in the ignored reports/data/), on purpose: after a change that alters what the report
# shows. Review the figures and `git diff --stat reports/` before committing them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/release/bin/ikbench report --out reports --jobs "$(nproc)" "$@"
