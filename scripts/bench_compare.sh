#!/usr/bin/env bash
# Compares two Google Benchmark JSON files of ikb_micro (e.g. scripts/bench.sh before and after a
# change, IKB_BENCH_OUT=out/bench/before.json / after.json) for people: timing, not a gate.
#   bash scripts/bench_compare.sh A.json B.json [compare.py options, e.g. --alpha 0.01]
# 1. Debian's /usr/share/benchmark/compare.py (libbenchmark-tools; its U test needs python3-scipy)
#    `benchmarks A B`: per benchmark the relative change of time and CPU time (B vs A, negative
#    is faster) and, with enough repetitions in both files, the Mann-Whitney U test's p-value
#    (the "U Test, Repetitions" rows: significant when p < alpha, 0.05 by default).
# 2. scripts/bench_table.py on A, then on B: each solver's ns per step and its ratio to kdl-wdls
#    measured in the same run (ratios drift much less than absolute times on a shared machine);
#    left out for a file without BM_SolverStep/* benchmarks.
# scripts/bench_old.sh REV builds an older revision's ikb_micro and compares it here with the
# current one.
# The U test needs the individual repetitions in the JSON: record with
#   bash scripts/bench.sh --benchmark_repetitions=10 --benchmark_report_aggregates_only=false \
#     --benchmark_display_aggregates_only=true
# (scripts/bench.sh alone keeps only the aggregates: compare.py then compares the mean/median/...
# rows without a p-value).
set -euo pipefail
if (($# < 2)); then
  echo "usage: bench_compare.sh A.json B.json [compare.py options]" >&2
  exit 2
fi
a=$1 b=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
compare=/usr/share/benchmark/compare.py
if [[ ! -f $compare ]]; then
  echo "bench_compare: $compare not found: apt-get install libbenchmark-tools python3-scipy" \
       "(scripts/install-deps.sh)" >&2
  exit 2
fi
for f in "$a" "$b"; do
  [[ -r $f ]] || { echo "bench_compare: cannot read $f" >&2; exit 2; }
  if ! grep -q '"run_type": "iteration"' "$f"; then
    echo "bench_compare: note: $f has aggregates only, no U test (see the header of $0)" >&2
  fi
done
color=()
[[ -t 1 ]] || color=(--no-color)
echo "== compare.py benchmarks $a $b  (change = B vs A; negative is faster)"
/usr/bin/python3 "$compare" "${color[@]}" "$@" benchmarks "$a" "$b"
# the solver tables, when the files hold solver steps (not e.g. a --benchmark_filter=BM_QpSet/ run)
for f in "$a" "$b"; do
  grep -q '"name": "BM_SolverStep/' "$f" || continue
  echo
  echo "== $([[ $f == "$a" ]] && echo A || echo B): $f"
  /usr/bin/python3 "$here/bench_table.py" "$f"
done
