#!/bin/bash
# `ikbench bench` end to end, unedited, on URDFs of each shape users bring (an offset shoulder, a
# tree with a moving gripper, continuous joints, no inertials, two arms with mimic fingers) and on
# a built-in robot: every standard path placed with a start posture, bench.json/md written; on the
# offset-shoulder arm
# the reach path ends 5 cm (±5 mm) beyond the true reach and time_unreachable_s > 0; bench.html
# renders in headless Chromium with every image loaded (skipped without chromium).
#   tests/bench_test.sh [IKBENCH_BINARY]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
IKBENCH="${1:-$ROOT/build/release/bin/ikbench}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
fail() { echo "bench_test: FAIL: $*" >&2; exit 1; }
quick=(--postures 1 --pose-samples 50 --solver dls --solver qp-exact --solver bounded-lm --jobs 2)
run() {  # NAME ROBOT [options]
    local name=$1; shift
    "$IKBENCH" bench "$@" "${quick[@]}" --out "$TMP/$name" >"$TMP/$name.log" 2>&1 || fail "$name: $(tail -3 "$TMP/$name.log")"
    /usr/bin/python3 - "$TMP/$name" "$name" <<'PY' || fail "$name: bench.json"
import json, sys
d, name = sys.argv[1], sys.argv[2]
b = json.load(open(d + "/bench.json"))
paths = {p["path"]: p for p in b["paths"]}
assert set(paths) >= {"figure_eight", "circle", "line", "lissajous", "waypoints", "reach", "elbow", "wrist"}, paths
for p in b["paths"]:
    assert p["postures"] >= 1, p
assert {r["path"] for r in b["results"]} >= set(paths) | {"pose_reaching"}
assert all(r["status"] != "failed" for r in b["results"]), [r for r in b["results"] if r["status"] == "failed"]
assert {s["family"] for s in b["scores"]} == {"tracking", "stretch", "wrist", "pose_reaching"}
assert all(s["pick"] for s in b["scores"])
if name == "offset":
    for r in b["results"]:
        if r["path"] == "reach":
            assert abs(r["max_beyond_reach_m"] - 0.05) <= 0.005, r["max_beyond_reach_m"]
            assert r["time_unreachable_s"] > 0, r
md = open(d + "/bench.md").read()
assert "## tracking" in md and "**Pick " in md
PY
}
run offset "$ROOT/tests/data/offset_shoulder.urdf" --ee-link tool0
run tree "$ROOT/tests/data/tree_gripper.urdf" --ee-link flange
run continuous "$ROOT/tests/data/continuous6.urdf" --ee-link tool0
run massless "$ROOT/tests/data/no_inertia.urdf" --ee-link tool
run two_arms "$ROOT/tests/data/two_arms.urdf" --ee-link left_tool --base-link torso
run lwr kuka_lwr
# bad input: a name that is neither a robot nor a URDF, a URDF without --ee-link
"$IKBENCH" bench no_such_robot --out "$TMP/x" >/dev/null 2>"$TMP/err" && fail "no_such_robot accepted"
grep -q "neither a built-in robot (.*kuka_lwr.*) nor a .urdf file" "$TMP/err" || fail "no_such_robot: $(cat "$TMP/err")"
"$IKBENCH" bench "$ROOT/tests/data/tree_gripper.urdf" --out "$TMP/y" >/dev/null 2>"$TMP/err" && fail "no --ee-link accepted"
grep -q -- "--ee-link: required with a URDF" "$TMP/err" || fail "no --ee-link: $(cat "$TMP/err")"

# bench.html in Chromium: every image loaded, whole and not blank (77: no chromium)
status=0
line=$(bash "$ROOT/tests/html_images_check.sh" "$TMP/offset/bench.html" 4) || status=$?
[ "$status" -eq 77 ] && { echo "bench_test: ok (chromium not found: bench.html not rendered)"; exit 0; }
[ "$status" -eq 0 ] || fail "bench.html in chromium: $line"
echo "bench_test: ok ($line)"
