#!/usr/bin/env bash
# ctest seams.add_a_thing: a new solver, trajectory type or robot folder is its own files plus at
# most one registration line, and then reaches everything the catalogs reach with no other edit.
#   $1 ikbench_seam_probe: ikbench with a throw-away solver (probe-descent) and trajectory type
#      (probe_bob) registered by one line each (tests/seams/probe_list.hpp)
#   $2 ikbench   $3 the build folder (for the installed copy)   $4 the source folder
set -euo pipefail
probe=$1 ikbench=$2 build=$3 src=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
fail() { echo "FAIL: $*"; exit 1; }
json() { /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(' '.join($2))" "$1"; }

# 1. the solver and the trajectory type are in `list` and `list --json`
"$probe" list --json > list.json
json list.json '[s["name"] for s in d["solvers"]]' | grep -qw probe-descent || fail "list --json: no probe-descent"
json list.json '[t["type"] for t in d["trajectories"]]' | grep -qw probe_bob || fail "list --json: no probe_bob"
"$probe" list > list.txt
grep -q '^probe-descent' list.txt || fail "list: no probe-descent"
"$probe" list --trajectories --params > types.txt
grep -q 'amplitude' types.txt || fail "list --trajectories --params: no probe_bob keys"

# 2. the contract (check-solver) runs on it like on any built-in
"$probe" check-solver probe-descent > check.txt || { cat check.txt; fail "check-solver probe-descent failed"; }

# 3. every every-solver sweep (`solver: [all]`, as the report's and the bench's) runs it, and a
#    scenario can follow the new trajectory type
cat > short.yaml <<YAML
extends: $src/scenarios/figure8.yaml
duration: 0.2
approach: {duration: 0.1}
YAML
printf 'scenario: short.yaml\ngrid:\n  solver: [all]\n' > all.yaml
"$probe" sweep all.yaml --jobs 2 --out sweep > /dev/null 2>&1 || fail "sweep solver: [all]"
grep -q '^probe-descent,' sweep/sweep.csv || fail "sweep.csv of solver: [all] has no probe-descent row"
printf 'extends: short.yaml\ntrajectory: {type: probe_bob, amplitude: 0.02}\nsolvers: [dls, probe-descent]\n' > bob.yaml
"$probe" run bob.yaml --out bob > bob.txt || { cat bob.txt; fail "run with trajectory.type probe_bob"; }
grep -q '"trajectory": "probe_bob"' bob/dls/summary.json || fail "summary.json: not the probe_bob path"
"$probe" bench kuka_lwr --solver probe-descent --solver dls --postures 1 --pose-samples 0 --no-figures --out bench \
  > /dev/null 2>&1 || fail "bench with probe-descent"
grep -q '"probe-descent"' bench/bench.json || fail "bench.json: no probe-descent"

# 4. the generated docs take it: docs_sync's solver block no longer matches the committed page
if /usr/bin/python3 "$src/scripts/docs_sync.py" --ikbench "$probe" --check > sync.txt; then
  fail "docs_sync.py --check passed with a solver the docs do not list"
fi
grep -q "docs/solvers.md: block 'solvers'" sync.txt || { cat sync.txt; fail "docs_sync did not name the solver block"; }

# 5. a robot folder: a copy of the iiwa renamed, in an installed ikbench's models/, reaches
#    `list --json`, `place` and `bench` with no list to edit
cmake --install "$build" --prefix "$tmp/prefix" > /dev/null
models=$tmp/prefix/share/ikbench/models
cp -r "$models/kuka_iiwa14" "$models/probe_arm"
printf '# Probe arm model\n' > "$models/probe_arm/README.md"
"$tmp/prefix/bin/ikbench" list --json > robots.json
json robots.json '[r["name"] + "=" + r["title"] for r in d["robots"]]' | grep -qw 'probe_arm=Probe' ||
  fail "list --json: no robot probe_arm"
"$tmp/prefix/bin/ikbench" place probe_arm --out place > /dev/null || fail "place probe_arm"
"$tmp/prefix/bin/ikbench" bench probe_arm --solver dls --postures 1 --pose-samples 5 --no-figures --out rbench \
  > /dev/null 2>&1 || fail "bench probe_arm"
grep -q '"robot": "probe_arm"' rbench/bench.json || fail "bench.json: not probe_arm"
echo "seams: a solver, a trajectory type and a robot folder each reached list, check-solver, sweeps, bench, the docs"
