#!/usr/bin/python3
"""Accuracy gate: summaries of the canonical scenarios vs the goldens in bench/baselines/accuracy.json.

Usage: accuracy_gate.py --build-dir DIR [--ikbench PATH] [--golden FILE] [--jobs N]
       accuracy_gate.py --build-dir DIR --record [--spread-build DIR2 ...]   (record-baselines.sh)

Cases: scenarios/figure8.yaml with every solver of `ikbench list --json`, and figure8_pose.yaml and
figure8_mass.yaml with qp-pdnn, qp-exact and dls. Each is run with `ikbench run SCENARIO --solver S
--out TMP` and its summary.json compared with the golden: the counts (position_limit_violations,
velocity_limit_violations) and status must be equal; the real metrics (mean_error_m, max_error_m,
mean_kinetic_energy, min_limit_margin_rad) must agree within the metric's relative tolerance,
|x − golden| ≤ tol · max(|golden|, 1e-6). The tolerances come from the goldens' file and were
derived when recording: the same cases are run with each --spread-build (the same sources built
with other compiler flags), the observed relative spread per metric is the largest over the cases
and builds, and tol = max(10 × spread, 1e-9). Exit 0 pass, 1 fail. Standard library only.
"""
import argparse
import concurrent.futures
import datetime
import json
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The compared fields come from `ikbench schema` (the metrics table's `gate`): "tolerance" ones
# within the relative tolerance, "exact" ones (and the status) equal. Set in main().
REAL, EXACT = [], []


def gated_fields(ikbench):
    out = subprocess.run([ikbench, "schema"], check=True, capture_output=True, text=True).stdout
    metrics = json.loads(out)["metrics"]
    real = [m["key"] for m in metrics if m["gate"] == "tolerance"]
    exact = [m["key"] for m in metrics if m["gate"] == "exact"] + ["status"]
    return real, exact
OTHERS = ["qp-pdnn", "qp-exact", "dls"]
SCENARIOS = ["figure8.yaml", "figure8_pose.yaml", "figure8_mass.yaml"]
FLOOR = 1e-9   # smallest relative tolerance
SCALE = 1e-6   # values below it (µm, µrad, µJ) are compared on this absolute scale: a joint that
               # touches its limit has a margin of ~1e-14 rad whose relative spread means nothing


def solvers_from(ikbench):
    out = subprocess.run([ikbench, "list", "--json"], check=True, capture_output=True, text=True).stdout
    names = [s["name"] for s in json.loads(out)["solvers"]]
    return names


def cases_for(solvers):
    cases = [("figure8.yaml", s) for s in solvers]
    cases += [(sc, s) for sc in SCENARIOS[1:] for s in OTHERS if s in solvers]
    return cases


def run_case(ikbench, scenario, solver, tmp):
    out = os.path.join(tmp, os.path.splitext(scenario)[0] + "__" + solver)
    cmd = [ikbench, "run", os.path.join(ROOT, "scenarios", scenario), "--solver", solver, "--out", out]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stderr[-2000:]}")
    with open(os.path.join(out, solver, "summary.json"), encoding="utf-8") as f:
        s = json.load(f)
    return {k: s[k] for k in REAL + EXACT}


def run_all(ikbench, cases, jobs):
    results = {}
    with tempfile.TemporaryDirectory(prefix="ikb_accuracy.") as tmp, \
            concurrent.futures.ThreadPoolExecutor(max(1, jobs)) as pool:
        futs = {pool.submit(run_case, ikbench, sc, s, tmp): f"{sc}:{s}" for sc, s in cases}
        for fut in concurrent.futures.as_completed(futs):
            results[futs[fut]] = fut.result()
    return {f"{sc}:{s}": results[f"{sc}:{s}"] for sc, s in cases}


def rel(a, b):
    return abs(a - b) / max(abs(b), SCALE)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--ikbench", help="default: BUILD_DIR/bin/ikbench")
    ap.add_argument("--golden", default=os.path.join(ROOT, "bench", "baselines", "accuracy.json"))
    ap.add_argument("--record", action="store_true")
    ap.add_argument("--spread-build", action="append", default=[], metavar="DIR",
                    help="(--record) another build of the same sources with other flags")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = ap.parse_args()
    ikbench = args.ikbench or os.path.join(args.build_dir, "bin", "ikbench")
    if not os.access(ikbench, os.X_OK):
        sys.exit(f"accuracy_gate: {ikbench} not found")
    REAL[:], EXACT[:] = gated_fields(ikbench)

    t0 = time.monotonic()
    if args.record:
        solvers = solvers_from(ikbench)
        cases = cases_for(solvers)
        gold = run_all(ikbench, cases, args.jobs)
        spread = {m: {"spread": 0.0, "case": None} for m in REAL}
        exact_diffs = []
        builds = []
        for d in args.spread_build:
            other = run_all(os.path.join(d, "bin", "ikbench"), cases, args.jobs)
            flags = ""
            try:
                with open(os.path.join(d, "CMakeCache.txt"), encoding="utf-8") as f:
                    for line in f:
                        if line.startswith(("CMAKE_CXX_FLAGS_RELEASE:", "CMAKE_CXX_FLAGS:", "IKB_NATIVE:")):
                            flags += line.strip() + "; "
            except OSError:
                pass
            builds.append({"dir": d, "cache": flags.strip("; ")})
            for c, g in gold.items():
                for m in REAL:
                    r = rel(other[c][m], g[m])
                    if r > spread[m]["spread"]:
                        spread[m] = {"spread": r, "case": c, "build": d}
                for m in EXACT:
                    if other[c][m] != g[m]:
                        exact_diffs.append(f"{c} {m}: {g[m]} vs {other[c][m]} ({d})")
        tol = {m: max(10 * spread[m]["spread"], FLOOR) for m in REAL}
        out = {
            "meta": {
                "what": "golden summaries (ikbench run, summary.json) of the canonical scenarios",
                "recorded": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
                "build": "release preset (CMAKE_BUILD_TYPE=Release, default flags) by scripts/record-baselines.sh",
                "tolerance_rule": "relative, |x - golden| <= tol * max(|golden|, 1e-6); per metric "
                                  "tol = max(10 * s, 1e-9), s = the largest relative difference over all "
                                  "cases between the release build and each spread build (same sources, "
                                  "other compiler flags); counts and status exact",
                "spread_builds": builds,
                "observed_spread": spread,
                "exact_fields_differing_between_builds": exact_diffs,
            },
            "tolerance": tol,
            "cases": gold,
        }
        tmpf = args.golden + ".tmp"
        with open(tmpf, "w", encoding="utf-8") as f:
            json.dump(out, f, indent=2)
            f.write("\n")
        os.replace(tmpf, args.golden)
        for m in REAL:
            print(f"{m:<22} spread {spread[m]['spread']:.3e} ({spread[m]['case']})  tol {tol[m]:.3e}")
        for d in exact_diffs:
            print(f"note: differs between builds: {d}")
        print(f"accuracy_gate: recorded {len(gold)} cases to {args.golden} in {time.monotonic() - t0:.0f} s")
        return 0

    try:
        with open(args.golden, encoding="utf-8") as f:
            golden = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"accuracy_gate: cannot read {args.golden}: {e} (record: scripts/record-baselines.sh)")
    tol = golden["tolerance"]
    # fields the goldens predate are listed, not compared, until the next re-recording
    first = next(iter(golden["cases"].values()), {})
    unrecorded = [m for m in REAL + EXACT if m not in first or (m in REAL and m not in tol)]
    REAL[:] = [m for m in REAL if m not in unrecorded]
    EXACT[:] = [m for m in EXACT if m not in unrecorded]
    if unrecorded:
        print("accuracy_gate: note: no golden values yet for " + ", ".join(unrecorded)
              + " (scripts/record-baselines.sh records them)")
    solvers = solvers_from(ikbench)
    cases = cases_for(solvers)
    cur = run_all(ikbench, cases, args.jobs)
    failed, new = [], []
    print("accuracy_gate: relative tolerances " + ", ".join(f"{m} {tol[m]:.1e}" for m in REAL)
          + "; counts and status exact")
    for c, r in cur.items():
        g = golden["cases"].get(c)
        if g is None:
            new.append(c)
            print(f"{c:<32} new: no golden (re-record)")
            continue
        bad = []
        for m in REAL:
            if rel(r[m], g[m]) > tol[m]:
                bad.append(f"{m} {r[m]:.9g} vs golden {g[m]:.9g} ({r[m] / g[m] - 1 if g[m] else float('inf'):+.3e})")
        for m in EXACT:
            if r[m] != g[m]:
                bad.append(f"{m} {r[m]} vs golden {g[m]}")
        if bad:
            failed.append(c)
            print(f"{c:<32} FAIL: " + "; ".join(bad))
        else:
            worst = max(rel(r[m], g[m]) for m in REAL)
            print(f"{c:<32} ok (largest relative difference {worst:.1e})")
    gone = [c for c in golden["cases"] if c not in cur]
    if gone:
        print(f"accuracy_gate: note: golden but not run: {', '.join(gone)}")
    print(f"accuracy_gate: {len(cur)} cases in {time.monotonic() - t0:.0f} s: "
          + (f"FAILED ({', '.join(failed)})" if failed else "passed")
          + (f"; without a golden: {', '.join(new)}" if new else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
