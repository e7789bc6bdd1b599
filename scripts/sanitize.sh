#!/usr/bin/env bash
# The sanitizer stage of CI (scripts/test.sh runs it after the release tests). The asan preset
# (build/asan: clang-14, address + undefined behaviour, libFuzzer's coverage) builds the CLI, the
# unit tests, the fuzz replayer and the fuzzer; ctest runs under the sanitizers the unit tests
# (ikb_tests), the bad-input table, the fuzz regressions and the output-folder fault tests; then
# FUZZ_SECONDS of fuzzing (scripts/fuzz.sh). Usage: scripts/sanitize.sh [FUZZ_SECONDS] (default 60;
# 0: none).
# Not run here (they stay in the release ctest; what runs here is what parses, loads plug-ins,
# writes outputs and solves): simulation.* (ikb_simulation_tests: whole 60 s simulations per
# suite, minutes each under ASan), bench.* (ikbench bench end to end: placement and hundreds of
# cases, 5 min under ASan), slurm.* (job arrays of ikbench processes: 3 min under ASan), report.*
# (the whole report and headless Chromium), docs.* (every command of the docs, as a user runs
# them), seams.* (its probe binary is a release build), install.* (cmake --install and a plug-in
# built against it), the perf and accuracy gates (Release only), Placement.* (the IK searches of
# the placement, numerics: 2 min under ASan), PoseReaching.EverySolvedQueryIsVerifiedByFk (1000
# queries checked by forward kinematics) and QpPdnn.FixedPoint* (thousands of network steps: over
# 600 s under the sanitizers). Leaks inside libOSMesa are suppressed (tests/sanitizers/lsan.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds="${1:-60}"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset asan "${launcher[@]}" >/dev/null
cmake --build --preset asan -j "$(nproc)" --target ikbench ikb_tests ikb_fuzz_replay ikb_fuzz_parsers \
  ikb_plugin_broken ikb_plugin_wrong_version ikb_plugin_no_entry ikb_plugin_position ikb_plugin_faulty
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp"
slow='^(simulation|report|perf|accuracy|bench|docs|seams|slurm|install|Placement)\.|^QpPdnn\.FixedPoint|^PoseReaching\.EverySolvedQueryIsVerifiedByFk$'
ctest --preset asan -j "$(nproc)" -E "$slow"
[[ "$fuzz_seconds" == 0 ]] || bash scripts/fuzz.sh "$fuzz_seconds"
