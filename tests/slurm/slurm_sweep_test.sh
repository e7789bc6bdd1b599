#!/usr/bin/env bash
# ctest slurm.sweep_array (label slurm): a small sweep submitted as a job array of 4 shards plus
# the dependent merge through a real single-node Slurm (scripts/slurm-local.sh); the merged
# sweep.csv must equal the single-process one byte for byte. Exit 77 (skipped) without Slurm or
# root. The daemons and the temporary folder are removed however the test ends.
set -euo pipefail
ikbench=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d /tmp/ikb-slurm-test-XXXXXX)
chmod 755 "$work"  # munged (user munge) reads its key and socket below it
cluster="$work/cluster"
cleanup() { bash "$root/scripts/slurm-local.sh" stop "$cluster" || true; rm -rf "$work"; }
trap cleanup EXIT
SECONDS=0
conf=$(bash "$root/scripts/slurm-local.sh" start "$cluster") || exit $?
eval "$conf"
cat > "$work/sweep.yaml" <<YAML
scenario: $root/scenarios/figure8.yaml
duration: 1
grid:
  trajectory.k: [0.2, 0.4, 0.6]
  solver: [qp-pdnn, dls, qp-exact]
YAML
"$ikbench" sweep "$work/sweep.yaml" --jobs 1 --out "$work/single" 2>/dev/null
"$ikbench" sweep "$work/sweep.yaml" --slurm --array-size 4 --submit --out "$work/slurm"
for _ in $(seq 120); do
  [[ -z "$(squeue -h 2>/dev/null)" ]] && break
  sleep 0.5
done
[[ -z "$(squeue -h)" ]] || { echo "FAIL: jobs still queued after 60 s"; squeue; exit 1; }
[[ -f "$work/slurm/sweep.csv" ]] || { echo "FAIL: no merged sweep.csv"; cat "$work"/slurm/slurm/logs/* || true; exit 1; }
cmp "$work/single/sweep.csv" "$work/slurm/sweep.csv" || { echo "FAIL: merged sweep.csv differs"; exit 1; }
for i in 0 1 2 3; do [[ -d "$work/slurm/shards/$i/cases" ]] || { echo "FAIL: shard $i did not run"; exit 1; }; done
echo "ok: 4-shard job array + merge through Slurm = single-process sweep.csv ($SECONDS s with start-up)"
