#!/usr/bin/env bash
# Builds the example plug-in solver (examples/my_solver) the way a user's own project would:
# ikbench installed into out/plugin/prefix, the example configured against that prefix only and
# built into out/plugin/my_solver/my_solver.so. Then:
#   ikbench check-solver my-wpinv --plugin out/plugin/my_solver/my_solver.so
set -euo pipefail
cd "$(dirname "$0")/.."
[[ -x build/release/bin/ikbench ]] || bash scripts/build.sh
out=$PWD/out/plugin
cmake --install build/release --prefix "$out/prefix" >/dev/null
cmake -S examples/my_solver -B "$out/my_solver" -DCMAKE_PREFIX_PATH="$out/prefix" >/dev/null
cmake --build "$out/my_solver" -j "$(nproc)" >/dev/null
echo "plug-in: out/plugin/my_solver/my_solver.so (ikbench installed in out/plugin/prefix)"
