#!/usr/bin/env bash
# ctest install.example: `cmake --install` into a temporary prefix, then examples/my_solver
# configured and built against that prefix ONLY (CMAKE_PREFIX_PATH; no package registry, no
# build tree), `check-solver` on its plug-in and a short run with it, from the prefix's binary
# and data, in a folder outside the source tree.
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$src/examples/my_solver" -B "$tmp/my_solver" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF >/dev/null
found=$(sed -n 's/^ikbench_DIR:PATH=//p' "$tmp/my_solver/CMakeCache.txt")
[[ "$found" == "$tmp/prefix/"* ]] || { echo "FAIL: ikbench found at '$found', not in the prefix"; exit 1; }
cmake --build "$tmp/my_solver" -j2 >/dev/null
plugin=$tmp/my_solver/my_solver.so
# The plug-in links nothing of ikbench: every ikb symbol it needs is undefined, for the host.
if nm -C --defined-only "$plugin" | grep -q ' T ikb::ParamSet::'; then
  echo "FAIL: $plugin carries its own copy of ikbench code"; exit 1
fi

ikbench=$tmp/prefix/bin/ikbench
"$ikbench" check-solver my-wpinv --plugin "$plugin" | tee check.txt
grep -q "robot $tmp/prefix/share/ikbench/models/kuka_lwr/scene.xml" check.txt ||
  { echo "FAIL: check-solver did not use the prefix's model"; exit 1; }
grep -q "^my-wpinv: pass" check.txt

cat > short.yaml <<YAML
extends: $tmp/prefix/share/ikbench/scenarios/figure8.yaml
duration: 2
solver_params:
  my-wpinv:
    kinetic: true
YAML
"$ikbench" run short.yaml --plugin "$plugin" --solver my-wpinv --solver dls --out run
test -s run/my-wpinv/summary.json
test -s run/dls/summary.json
echo "1 passed, 0 failed"
