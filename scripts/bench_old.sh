#!/usr/bin/env bash
# Times an older revision's microbenchmarks beside the current tree's, instead of keeping a frozen
# copy of old code in ikb_micro: for people, not a gate.
#   bash scripts/bench_old.sh REV [ikb_micro arguments...]
#   bash scripts/bench_old.sh 38b4ac4 --benchmark_filter='BM_QpSet/' --benchmark_min_time=0.1
# 1. Checks out REV (any commit-ish) in a temporary `git worktree` and builds its ikb_micro with
#    the release preset in a build folder of its own under the same temporary folder (both are
#    removed at the end, also on failure or Ctrl-C). REV must have the release preset (0.2 on).
# 2. Builds the current tree's ikb_micro (build/release, or IKB_BUILD_DIR as in scripts/bench.sh).
# 3. Runs REV's ikb_micro, then the current one, with the same arguments (so the same
#    --benchmark_filter), printing both outputs, and keeps each one's JSON
#    (IKB_BENCH_OUT_DIR, default out/bench/: old-REV.json and current.json).
# 4. If Debian's compare.py is installed (libbenchmark-tools), prints
#    scripts/bench_compare.sh old current: the change per benchmark (negative is faster) and the
#    solver tables. The two run one after the other, not interleaved: on a shared machine whose
#    speed drifts, compare ratios within a run, or repeat (--benchmark_repetitions=5).
# BM_QpSet against a revision from before this script (38b4ac4 and older): there one iteration
# also timed the frozen qp-exact-reference, so compare the per-problem counters (med_ns, p99_ns,
# p999_ns), not Time.
set -euo pipefail
if (($# < 1)); then
  echo "usage: bench_old.sh REV [ikb_micro arguments, e.g. --benchmark_filter=BM_QpSet/]" >&2
  exit 2
fi
rev=$1
shift
cd "$(dirname "$0")/.."
root=$(pwd)
sha=$(git rev-parse --verify --quiet "$rev^{commit}") || { echo "bench_old: unknown revision '$rev'" >&2; exit 2; }
short=$(git rev-parse --short "$sha")

tmp=$(mktemp -d "${TMPDIR:-/tmp}/ikb_bench_old.XXXXXX")
cleanup() {
  git -C "$root" worktree remove --force "$tmp/src" 2>/dev/null || true
  rm -rf "$tmp"
  git -C "$root" worktree prune
}
trap cleanup EXIT

echo "== building $short's ikb_micro in $tmp" >&2
git worktree add --detach --quiet "$tmp/src" "$sha"
# the build's output goes to a log, shown only if it fails
quiet() { "$@" >"$tmp/build.log" 2>&1 || { tail -n 40 "$tmp/build.log" >&2; echo "bench_old: failed: $*" >&2; exit 1; }; }
(cd "$tmp/src" && quiet cmake --preset release -B "$tmp/build")
quiet cmake --build "$tmp/build" -j "$(nproc)" --target ikb_micro

echo "== building the current tree's ikb_micro" >&2
if [[ -n "${IKB_BUILD_DIR:-}" ]]; then
  build_dir=$IKB_BUILD_DIR
  quiet cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
else
  build_dir=build/release
  quiet cmake --preset release
fi
quiet cmake --build "$build_dir" -j "$(nproc)" --target ikb_micro

out_dir=${IKB_BENCH_OUT_DIR:-out/bench}
mkdir -p "$out_dir"
old_json=$out_dir/old-$short.json
new_json=$out_dir/current.json
echo "== $short: ikb_micro $*"
"$tmp/build/bin/ikb_micro" --benchmark_out="$old_json" --benchmark_out_format=json "$@"
echo
echo "== current ($(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo ', modified')): ikb_micro $*"
"$build_dir/bin/ikb_micro" --benchmark_out="$new_json" --benchmark_out_format=json "$@"
echo
echo "bench_old: wrote $old_json and $new_json" >&2
if [[ -f /usr/share/benchmark/compare.py ]]; then
  bash scripts/bench_compare.sh "$old_json" "$new_json"
fi
