#!/usr/bin/env bash
# Builds and runs the microbenchmarks (bench/micro, ikb_micro): 5 repetitions, aggregates only,
# JSON to out/bench/micro.json, then prints ns/step per solver and its ratio to kdl-wdls
# (scripts/bench_table.py). Extra arguments go to ikb_micro, e.g. --benchmark_filter=SolverStep.
#   IKB_BUILD_DIR=DIR  build in DIR with plain cmake (default: the release preset, build/release)
#   IKB_BENCH_OUT=FILE JSON output (default: out/bench/micro.json)
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -n "${IKB_BUILD_DIR:-}" ]]; then
  build_dir=$IKB_BUILD_DIR
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build_dir" -j "$(nproc)" --target ikb_micro
else
  bash scripts/build.sh
  build_dir=build/release
fi
out=${IKB_BENCH_OUT:-out/bench/micro.json}
mkdir -p "$(dirname "$out")"
"$build_dir/bin/ikb_micro" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_format=json --benchmark_out="$out.tmp" --benchmark_out_format=json "$@" >/dev/null
mv "$out.tmp" "$out"
echo "bench: wrote $out" >&2
/usr/bin/python3 scripts/bench_table.py "$out"
