#!/usr/bin/env bash
# ctest slurm.bench_array (label slurm): `ikbench bench --slurm --submit` on a test URDF whose
# path holds a space and a quote, through a real single-node Slurm (scripts/slurm-local.sh): 3
# array tasks, then the merge and the scoring job; the merged sweep.csv must equal a
# single-process bench's byte for byte and bench.md must be written. Exit 77 (skipped) without
# Slurm or root. The daemons and the temporary folder are removed however the test ends.
set -euo pipefail
ikbench=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d /tmp/ikb-slurm-bench-XXXXXX)
chmod 755 "$work"
cluster="$work/cluster"
cleanup() { bash "$root/scripts/slurm-local.sh" stop "$cluster" || true; rm -rf "$work"; }
trap cleanup EXIT
SECONDS=0
conf=$(bash "$root/scripts/slurm-local.sh" start "$cluster") || exit $?
eval "$conf"
odd="$work/it's a dir"
mkdir -p "$odd"
cp "$root/tests/data/no_inertia.urdf" "$odd/arm.urdf"
args=(--ee-link tool --postures 1 --pose-samples 20 --solver dls --solver qp-exact --solver bounded-lm --no-figures)
"$ikbench" bench "$odd/arm.urdf" "${args[@]}" --jobs 1 --out "$work/single" >/dev/null 2>&1
"$ikbench" bench "$odd/arm.urdf" "${args[@]}" --slurm --array-size 3 --submit --out "$odd/slurm" >/dev/null
for _ in $(seq 240); do
  [[ -z "$(squeue -h 2>/dev/null)" ]] && break
  sleep 0.5
done
[[ -z "$(squeue -h)" ]] || { echo "FAIL: jobs still queued after 120 s"; squeue; exit 1; }
[[ -f "$odd/slurm/bench.md" ]] || { echo "FAIL: no bench.md"; cat "$odd"/slurm/slurm/logs/* || true; exit 1; }
cmp "$work/single/sweep/sweep.csv" "$odd/slurm/sweep/sweep.csv" || { echo "FAIL: merged sweep.csv differs"; exit 1; }
for i in 0 1 2; do [[ -d "$odd/slurm/shards/$i/sweep/cases" ]] || { echo "FAIL: shard $i did not run"; exit 1; }; done
echo "ok: bench as a 3-task job array + merge + scoring through Slurm = single-process sweep.csv ($SECONDS s with start-up)"
