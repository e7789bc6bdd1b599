#!/bin/bash
# The whole `ikbench report` (every figure passes scripts/figure_check.py, or report.py fails),
# then: report.md opens with the findings, names no absolute path of this machine, and
# report.html renders in headless Chromium with every image loaded and not blank.
#   tests/report_html_test.sh [IKBENCH_BINARY]
#   IKB_REPORT_DIR=reports tests/report_html_test.sh     # check an existing report instead
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
IKBENCH="${1:-$ROOT/build/release/bin/ikbench}"
CHROMIUM="$(command -v chromium || true)"
[ -n "$CHROMIUM" ] || { echo "report_html_test: chromium not found (scripts/install-deps.sh)"; exit 77; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
fail() { echo "report_html_test: FAIL: $*" >&2; exit 1; }

if [ -n "${IKB_REPORT_DIR:-}" ]; then
    cp -r "$IKB_REPORT_DIR" "$TMP/r"
else
    "$IKBENCH" report --out "$TMP/r" --jobs 2 >/dev/null 2>"$TMP/log" || fail "ikbench report: $(tail -3 "$TMP/log")"
fi

# The findings first: the first section after the title.
first=$(grep -m1 '^## ' "$TMP/r/report.md")
[ "$first" = "## Findings: paper vs. ikbench" ] || fail "report.md's first section is '$first'"
for f in "$TMP/r/report.md" "$TMP/r/report.html" "$TMP/r/figures/figures.json"; do
    if grep -q -e "$ROOT" -e "$TMP" "$f"; then fail "$f names an absolute path: $(grep -o -m1 -e "$ROOT[^ \"]*" -e "$TMP[^ \"]*" "$f")"; fi
done

# Chromium: every image loaded, whole and not blank.
line=$(bash "$ROOT/tests/html_images_check.sh" "$TMP/r/report.html" 10) || fail "$line"
echo "report_html_test: ok ($line)"
