#!/usr/bin/env bash
# Re-records the regression gates' baselines (docs/performance.md "Regression gates"):
#   bench/baselines/cost.json      callgrind instructions per control step (scripts/cost_gate.py)
#   bench/baselines/accuracy.json  golden summaries and their tolerances (scripts/accuracy_gate.py)
# with the release build (the release preset, build/release; or IKB_BUILD_DIR=DIR, configured as
# Release with default flags). The accuracy tolerances come from the floating-point spread between
# that build and two builds of the same sources with other flags (ikbench only):
#   build/spread-o2   -O2                                   (IKB_SPREAD_DIR_O2)
#   build/spread-fma  -O3 -ffp-contract=fast -march=native  (IKB_SPREAD_DIR_FMA)
# Use it when a change is meant to alter the numbers (a faster solver, a deliberate change of
# results), or after a compiler upgrade; commit the two JSON files with the change and say why.
#   IKB_RECORD=cost|accuracy  record only one of the two (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -n "${IKB_BUILD_DIR:-}" ]]; then
  build_dir=$IKB_BUILD_DIR
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build_dir" -j "$(nproc)" --target ikbench ikb_cost
else
  bash scripts/build.sh
  build_dir=build/release
fi
what=${IKB_RECORD:-all}
if [[ $what == all || $what == cost ]]; then
  /usr/bin/python3 scripts/cost_gate.py --build-dir "$build_dir" --record
fi
if [[ $what == all || $what == accuracy ]]; then
  o2=${IKB_SPREAD_DIR_O2:-build/spread-o2}
  fma=${IKB_SPREAD_DIR_FMA:-build/spread-fma}
  cmake -S . -B "$o2" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
    -DIKB_BUILD_TESTS=OFF -DIKB_BUILD_BENCHMARKS=OFF >/dev/null
  cmake -S . -B "$fma" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O3 -DNDEBUG -ffp-contract=fast" -DIKB_NATIVE=ON \
    -DIKB_BUILD_TESTS=OFF -DIKB_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$o2" -j "$(nproc)" --target ikbench
  cmake --build "$fma" -j "$(nproc)" --target ikbench
  /usr/bin/python3 scripts/accuracy_gate.py --build-dir "$build_dir" --record \
    --spread-build "$o2" --spread-build "$fma"
fi
