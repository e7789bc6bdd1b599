#!/usr/bin/env bash
# Regenerates the committed reference report, reports/ (report.md, report.html, figures/; the
# data stays in the ignored reports/data/), on purpose: after a change that alters what the report
# shows, then the copies of its tables in README.md and docs/ (scripts/docs_sync.py). Review the
# figures and `git diff --stat reports/ README.md docs/` before committing them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/release/bin/ikbench report --out reports --jobs "$(nproc)" "$@"
# the README's and docs/paper.md's copies of the report's tables (a test compares them)
/usr/bin/python3 scripts/docs_sync.py --ikbench build/release/bin/ikbench
