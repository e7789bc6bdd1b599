#!/usr/bin/env bash
# Fuzzes the scenario and sweep parsers with libFuzzer (the `fuzz` preset = the asan build,
# build/asan: clang-14, address + undefined sanitizers). Usage: scripts/fuzz.sh [SECONDS]
# (default 60; CI runs it bounded, through scripts/sanitize.sh); IKB_FUZZ_JOBS=N runs N fuzzing
# processes side by side. Prints the executions run; exit 1 if anything was found.
# Seeds: scenarios/ and tests/fuzz/regressions/; the growing corpus is build/asan/fuzz/corpus/.
# A crash leaves build/asan/fuzz/artifacts/crash-*: copy it into tests/fuzz/regressions/ (ctest
# replays that folder: fuzz.regressions) once it is fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset fuzz "${launcher[@]}" >/dev/null
cmake --build --preset fuzz -j "$(nproc)" --target ikb_fuzz_parsers >/dev/null
work=build/asan/fuzz
mkdir -p "$work/corpus" "$work/artifacts"
# Fast enough for a million executions in CI-sized minutes: no malloc fill, a small quarantine
# and short allocation stacks (what is checked is unchanged); inputs written to a tmpfs.
export ASAN_OPTIONS=detect_leaks=1:malloc_context_size=5:quarantine_size_mb=16:max_malloc_fill_size=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
[[ -d /dev/shm && -w /dev/shm ]] && export TMPDIR=/dev/shm
jobs="${IKB_FUZZ_JOBS:-1}"  # processes fuzzing side by side, sharing the corpus
start=$(date +%s)
pids=()
for ((i = 0; i < jobs; ++i)); do
  # new inputs go into the first folder; the others (read recursively) are the seeds
  build/asan/bin/ikb_fuzz_parsers "$work/corpus" scenarios tests/fuzz/regressions -dict=tests/fuzz/scenario.dict \
    -max_len=4096 -timeout=60 -rss_limit_mb=2048 -max_total_time="$seconds" -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/" >"$work/fuzz-$i.log" 2>&1 &
  pids+=($!)
done
wait "${pids[@]}" || true
grep -hE '^(==[0-9]+==|SUMMARY)' "$work"/fuzz-*.log || true
execs=$(grep -h '^stat::number_of_executed_units' "$work"/fuzz-*.log | awk '{s += $2} END {print s + 0}')
wall=$(($(date +%s) - start))
echo "fuzz: $execs executions in $wall s ($jobs process(es), $((execs / (wall > 0 ? wall : 1))) exec/s); logs $work/fuzz-*.log"
# crash-, leak-, timeout- and oom- files are findings (slow-unit- files are only reports)
findings=$(find "$work/artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \))
[[ -z "$findings" ]] || { echo "fuzz: findings: $findings" >&2; exit 1; }
