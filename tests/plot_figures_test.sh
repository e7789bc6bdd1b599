#!/bin/bash
# plot_figures.py on a 1-second figure-eight run: every figure as PNG and SVG, figures.json,
# and exit 2 with one line on stderr for a missing run folder.
#   tests/plot_figures_test.sh [IKBENCH_BINARY]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
IKBENCH="${1:-$ROOT/build/release/bin/ikbench}"
PY=/usr/bin/python3
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
fail() { echo "plot_figures_test: FAIL: $*" >&2; exit 1; }

cat > "$TMP/short.yaml" <<YAML
extends: $ROOT/scenarios/figure8.yaml
name: plot_short
duration: 1
YAML
cat > "$TMP/short_robot.yaml" <<YAML
extends: $ROOT/scenarios/figure8_robot.yaml
name: plot_short_robot
duration: 1
YAML
"$IKBENCH" run "$TMP/short.yaml" --solver qp-pdnn --solver dls --out "$TMP/k" >/dev/null
"$IKBENCH" run "$TMP/short_robot.yaml" --solver qp-pdnn --out "$TMP/d" >/dev/null
"$PY" "$ROOT/scripts/plot_figures.py" --kinematic "$TMP/k" --dynamic "$TMP/d" --out "$TMP/fig" \
    || fail "plot_figures.py exited $?"

for f in fig4_desired fig5_kinetic_energy fig6_first_period fig7_error fig9_joint_limit; do
    [ -s "$TMP/fig/$f.png" ] || fail "$f.png missing"
    [ -s "$TMP/fig/$f.svg" ] || fail "$f.svg missing"
    [ "$(head -c 8 "$TMP/fig/$f.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] \
        || fail "$f.png is not a PNG"
    grep -q "<svg" "$TMP/fig/$f.svg" || fail "$f.svg is not an SVG"
done
[ -s "$TMP/fig/figures.json" ] || fail "figures.json missing"
"$PY" -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d["figures"]) == 10, d' \
    "$TMP/fig/figures.json" || fail "figures.json does not list 10 files"
if ls -A "$TMP/fig" | grep -q tmp; then fail "temporary files left: $(ls -A "$TMP/fig")"; fi

# Missing run folder: exit 2, one line naming it, nothing written.
set +e
"$PY" "$ROOT/scripts/plot_figures.py" --kinematic "$TMP/nope" --out "$TMP/fig2" 2>"$TMP/err"
rc=$?
set -e
[ "$rc" = 2 ] || fail "missing folder: exit $rc, expected 2"
[ "$(wc -l < "$TMP/err")" = 1 ] || fail "missing folder: stderr not one line: $(cat "$TMP/err")"
grep -q "$TMP/nope" "$TMP/err" || fail "missing folder: stderr does not name it"
[ ! -e "$TMP/fig2" ] || fail "missing folder: output folder created"

# Wrong header: exit 2 naming the trace.
mkdir -p "$TMP/bad/qp-pdnn" && cp -r "$TMP/k/dls" "$TMP/bad/" && cp "$TMP/k/qp-pdnn/summary.json" "$TMP/bad/qp-pdnn/"
printf 't,q1\n0,0\n' > "$TMP/bad/qp-pdnn/trace.csv"
set +e
"$PY" "$ROOT/scripts/plot_figures.py" --kinematic "$TMP/bad" --out "$TMP/fig3" 2>"$TMP/err"
rc=$?
set -e
[ "$rc" = 2 ] || fail "wrong header: exit $rc, expected 2"
grep -q "$TMP/bad/qp-pdnn/trace.csv" "$TMP/err" || fail "wrong header: stderr does not name the trace"
echo "plot_figures_test: ok"
