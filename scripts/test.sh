#!/usr/bin/env bash
# Install, build, and run every test (ctest), then the sanitizer stage: the asan build's unit,
# bad-input, fuzz-regression and fault tests and IKB_FUZZ_SECONDS (default 60) seconds of the
# parsers' fuzzer (scripts/sanitize.sh). IKB_FUZZ_SECONDS=N fuzzes as long as you like.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --preset release -j "$(nproc)"
# the sanitizer stage (issue 12)
bash scripts/sanitize.sh "${IKB_FUZZ_SECONDS:-60}"
