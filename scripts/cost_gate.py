#!/usr/bin/python3
"""Deterministic cost gate: instructions per control step under callgrind vs bench/baselines/cost.json.

Usage: cost_gate.py --build-dir DIR [--ikbench PATH] [--baseline FILE] [--record] [--jobs N]
                    [--steps N] [--reps R] [--tolerance 0.03] [--full qp-pdnn,qp-exact,dls]
                    [--qp-sets infeasible]

For every solver that `ikbench list --json` names (case SOLVER: solve() alone) and for the full control
step of a few (case full:SOLVER: kinematics + Jacobian + ṙ + ξ± + solve), runs
    valgrind --tool=callgrind --instr-atstart=no DIR/bin/ikb_cost --steps N --reps R CASE
which records N figure-eight control steps with dls first (not counted) and then counts the
instructions (Ir) of N·R solver steps only (CALLGRIND_START/STOP_INSTRUMENTATION in ikb_cost).
Ir/step is compared with the baseline: more than +tolerance is a FAIL (exit 1), less than
−tolerance is reported as "faster, re-record" (passes).

The tail: for each QP set of --qp-sets (bench/micro/qp_sets.hpp, built as for BM_QpSet) the case
qp-set:SET runs qp-exact on the set's N problems with one callgrind dump per problem
(--combine-dumps=yes), and the gate reads the instructions of each solve: the median, p99 and
maximum are printed, and a p99 above TAIL_LIMIT (2.5) × the median is a FAIL, whatever the
baseline. Beside it the wall-time p99 / median of BM_QpSet/SET is printed when BUILD_DIR/bin/ikb_micro
exists (one short run after the counts; not gated: times move with the machine's load).
Cases without a baseline are listed as
"new" (pass; re-record). The counts depend on the compiler and its flags: when the compiler
version or the build type differs from the baseline's, the gate prints why and skips (exit 77,
ctest's SKIP_RETURN_CODE); so it does when valgrind is missing. --record writes the baseline
(scripts/record-baselines.sh). Standard library only.
"""
import argparse
import concurrent.futures
import datetime
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_FULL = "qp-pdnn,qp-exact,dls,kdl-wdls"
DEFAULT_QP_SETS = "infeasible"
TAIL_LIMIT = 2.5  # p99 of the instructions per problem of a qp-set case ≤ TAIL_LIMIT × median
TRIGGER = "ikb_cost problem"  # CALLGRIND_DUMP_STATS_AT's text in ikb_cost's qp-set cases


def solvers_from(ikbench):
    out = subprocess.run([ikbench, "list", "--json"], check=True, capture_output=True, text=True).stdout
    names = [s["name"] for s in json.loads(out)["solvers"]]
    if not names:
        sys.exit(f"cost_gate: `{ikbench} list` printed no solvers")
    return names


def quantile(sorted_values, q):
    """The same order statistic as BM_QpSet's (bench/micro/qp_bench.cpp)."""
    return sorted_values[int(q * (len(sorted_values) - 1))]


def per_problem(out_file):
    """Ir of each part dumped by CALLGRIND_DUMP_STATS_AT(TRIGGER), in order (one file, combined dumps)."""
    costs, desc = [], ""
    with open(out_file, encoding="utf-8") as f:
        for line in f:
            if line.startswith("desc: Trigger:"):
                desc = line
            elif line.startswith("totals:") and TRIGGER in desc:
                costs.append(int(line.split()[1]))
                desc = ""
    return costs


def run_case(ikb_cost, case, steps, reps, tmp):
    out_file = os.path.join(tmp, "callgrind." + case.replace(":", "_") + ".out")
    qp_set = case.startswith("qp-set:")
    cmd = ["valgrind", "--tool=callgrind", "--instr-atstart=no", f"--callgrind-out-file={out_file}"] \
        + (["--combine-dumps=yes"] if qp_set else []) \
        + [ikb_cost, "--steps", str(steps), "--reps", str(reps), case]
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        raise RuntimeError(f"{case}: exit {p.returncode}\n{' '.join(cmd)}\n{p.stderr[-2000:]}")
    info = json.loads(p.stdout.strip().splitlines()[-1])
    if qp_set:
        costs = per_problem(out_file)
        if len(costs) != info["steps"]:
            raise RuntimeError(f"{case}: {len(costs)} per-problem dumps in {out_file}, {info['steps']} problems")
        s = sorted(costs)
        return {"ir_total": sum(costs), "steps": len(costs), "ir_per_step": sum(costs) / len(costs),
                "non_ok": info["non_ok"], "wall_s": wall,
                "tail": {"median": quantile(s, 0.5), "p99": quantile(s, 0.99), "max": s[-1]}}
    total = None
    with open(out_file, encoding="utf-8") as f:
        for line in f:
            if line.startswith("totals:") or (total is None and line.startswith("summary:")):
                total = int(line.split()[1])
    if total is None:
        raise RuntimeError(f"{case}: no totals in {out_file}")
    return {"ir_total": total, "steps": info["steps"], "ir_per_step": total / info["steps"],
            "non_ok": info["non_ok"], "wall_s": wall}


def wall_tail(build_dir, qp_set):
    """BM_QpSet/SET's wall-time median and p99 (ns) from one short ikb_micro run, or a reason why not."""
    ikb_micro = os.path.join(build_dir, "bin", "ikb_micro")
    if not os.access(ikb_micro, os.X_OK):
        return "no ikb_micro in this build"
    p = subprocess.run([ikb_micro, f"--benchmark_filter=^BM_QpSet/{qp_set}$", "--benchmark_min_time=0.1",
                        "--benchmark_format=json"], capture_output=True, text=True)
    try:
        b = json.loads(p.stdout)["benchmarks"][0]
        return (b["med_ns"], b["p99_ns"])
    except (ValueError, KeyError, IndexError):
        return f"ikb_micro exit {p.returncode}"


def print_tails(qp_sets, results, wall_tails):
    """Prints each qp-set case's per-problem tail beside BM_QpSet's; returns the cases over TAIL_LIMIT."""
    failed = []
    for s in qp_sets:
        c = "qp-set:" + s
        t = results[c]["tail"]
        ratio = t["p99"] / t["median"]
        ok = ratio <= TAIL_LIMIT
        if not ok:
            failed.append(c)
        w = wall_tails.get(s)
        wall = (f"wall time (BM_QpSet/{s}, not gated): median {w[0]:.0f} ns, p99 {w[1]:.0f} ns = "
                f"{w[1] / w[0]:.2f} x median" if isinstance(w, tuple) else f"wall time: not measured ({w})")
        print(f"cost_gate: tail of {c}: Ir per problem median {t['median']}, p99 {t['p99']} = {ratio:.2f} x median "
              f"(limit {TAIL_LIMIT} x: {'ok' if ok else 'FAIL'}), max {t['max']} = {t['max'] / t['median']:.2f} x; "
              + wall)
    return failed


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--ikbench", help="default: BUILD_DIR/bin/ikbench")
    ap.add_argument("--baseline", default=os.path.join(ROOT, "bench", "baselines", "cost.json"))
    ap.add_argument("--record", action="store_true", help="write the baseline instead of comparing")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--steps", type=int, help="recorded steps (default: the baseline's, else 2000)")
    ap.add_argument("--reps", type=int, help="replays of the sequence (default: the baseline's, else 1)")
    ap.add_argument("--tolerance", type=float, help="relative (default: the baseline's, else 0.03)")
    ap.add_argument("--full", default=DEFAULT_FULL, help="solvers measured as full:SOLVER too")
    ap.add_argument("--qp-sets", default=DEFAULT_QP_SETS,
                    help="QP sets whose per-problem tail is checked (case qp-set:SET, qp-exact)")
    args = ap.parse_args()

    ikb_cost = os.path.join(args.build_dir, "bin", "ikb_cost")
    ikbench = args.ikbench or os.path.join(args.build_dir, "bin", "ikbench")
    for exe in (ikb_cost, ikbench):
        if not os.access(exe, os.X_OK):
            sys.exit(f"cost_gate: {exe} not found (build the targets ikb_cost and ikbench)")
    if shutil.which("valgrind") is None:
        print("cost_gate: SKIPPED: valgrind is not installed (scripts/install-deps.sh installs it)")
        return SKIP
    build = json.loads(subprocess.run([ikb_cost, "--info"], check=True, capture_output=True,
                                      text=True).stdout)
    if not build.get("callgrind"):
        print("cost_gate: SKIPPED: ikb_cost was built without <valgrind/callgrind.h>")
        return SKIP
    valgrind = subprocess.run(["valgrind", "--version"], capture_output=True, text=True).stdout.strip()

    base = None
    if not args.record:
        try:
            with open(args.baseline, encoding="utf-8") as f:
                base = json.load(f)
        except (OSError, ValueError) as e:
            sys.exit(f"cost_gate: cannot read {args.baseline}: {e} (record it: scripts/record-baselines.sh)")
        meta = base["meta"]
        for key, what in (("compiler", "compiler version"), ("build_type", "build type")):
            if meta.get(key) != build.get(key):
                print(f"cost_gate: SKIPPED: {what} differs from the baseline's: this build "
                      f"{build.get(key)!r}, baseline {meta.get(key)!r} ({args.baseline}). "
                      "Instruction counts are only comparable for the same compiler and build type; "
                      "re-record with scripts/record-baselines.sh if this is the new reference.")
                return SKIP
        if meta.get("flags", "").split() != build.get("flags", "").split():
            print(f"cost_gate: note: compiler flags differ from the baseline's (this build "
                  f"{build.get('flags')!r}, baseline {meta.get('flags')!r}); comparing anyway")
        if meta.get("valgrind") != valgrind:
            print(f"cost_gate: note: {valgrind}, baseline recorded with {meta.get('valgrind')}")
    steps = args.steps or (base["meta"]["steps"] if base else 2000)
    reps = args.reps or (base["meta"]["reps"] if base else 1)
    tol = args.tolerance if args.tolerance is not None else (base["meta"]["tolerance"] if base else 0.03)
    if base and (steps, reps) != (base["meta"]["steps"], base["meta"]["reps"]):
        print(f"cost_gate: note: {steps}x{reps} steps, baseline {base['meta']['steps']}x{base['meta']['reps']}")

    solvers = solvers_from(ikbench)
    cases = solvers + ["full:" + s for s in args.full.split(",") if s and s in solvers]
    qp_sets = [s for s in args.qp_sets.split(",") if s] if "qp-exact" in solvers else []
    cases += ["qp-set:" + s for s in qp_sets]
    t0 = time.monotonic()
    results, errors = {}, []
    with tempfile.TemporaryDirectory(prefix="ikb_cost.") as tmp, \
            concurrent.futures.ThreadPoolExecutor(max(1, args.jobs)) as pool:
        futures = {pool.submit(run_case, ikb_cost, c, steps, reps, tmp): c for c in cases}
        for fut in concurrent.futures.as_completed(futures):
            try:
                results[futures[fut]] = fut.result()
            except Exception as e:  # noqa: BLE001 - report every failing case
                errors.append(str(e))
    wall = time.monotonic() - t0
    for e in errors:
        print(f"cost_gate: ERROR {e}")
    if errors:
        return 1
    wall_tails = {s: wall_tail(args.build_dir, s) for s in qp_sets}

    if args.record:
        out = {
            "meta": {
                "what": "callgrind instructions (Ir) per control step on the recorded figure-eight "
                        "(bench/cost/cost_main.cpp, scripts/cost_gate.py)",
                "compiler": build["compiler"], "build_type": build["build_type"],
                "flags": build["flags"].strip(), "valgrind": valgrind,
                "scenario": "scenarios/figure8.yaml", "steps": steps, "reps": reps,
                "tolerance": tol,
                "recorded": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
                "note": "recorded with the release preset (CMAKE_BUILD_TYPE=Release, default flags, "
                        "IKB_NATIVE=OFF) by scripts/record-baselines.sh; a different compiler version "
                        "or build type makes the gate skip",
            },
            "cases": {c: {"ir_per_step": round(results[c]["ir_per_step"], 3),
                          "ir_total": results[c]["ir_total"], "non_ok": results[c]["non_ok"],
                          **({"tail": results[c]["tail"]} if "tail" in results[c] else {})}
                      for c in cases},
        }
        os.makedirs(os.path.dirname(os.path.abspath(args.baseline)), exist_ok=True)
        tmpf = args.baseline + ".tmp"
        with open(tmpf, "w", encoding="utf-8") as f:
            json.dump(out, f, indent=2)
            f.write("\n")
        os.replace(tmpf, args.baseline)
        print(f"{'case':<22} {'Ir/step':>12} {'non-ok':>7}")
        for c in cases:
            print(f"{c:<22} {results[c]['ir_per_step']:>12.1f} {results[c]['non_ok']:>7}")
        tail_failed = print_tails(qp_sets, results, wall_tails)
        if tail_failed:
            print(f"cost_gate: note: recorded with the tail above the limit: {', '.join(tail_failed)}")
        print(f"cost_gate: recorded {len(cases)} cases ({steps}x{reps} steps, {build['compiler']}, "
              f"{build['build_type']}) to {args.baseline} in {wall:.0f} s")
        return 0

    bcases = base["cases"]
    failed, faster, new = [], [], []
    head = f"{'case':<22} {'baseline Ir/step':>17} {'Ir/step':>12} {'change':>8}  verdict"
    print(f"cost_gate: {steps}x{reps} steps per case, tolerance ±{tol:.1%}, {build['compiler']}, "
          f"{build['build_type']}")
    print(head)
    print("-" * len(head))
    for c in cases:
        cur = results[c]["ir_per_step"]
        b = bcases.get(c)
        if b is None:
            new.append(c)
            print(f"{c:<22} {'-':>17} {cur:>12.1f} {'':>8}  new: no baseline (re-record)")
            continue
        b_ir = b["ir_total"] / (base["meta"]["steps"] * base["meta"]["reps"]) \
            if "ir_total" in b and "tail" not in b else b["ir_per_step"]  # qp-set cases: one replay
        change = cur / b_ir - 1
        if change > tol:
            verdict = f"FAIL: slower by more than {tol:.0%}"
            failed.append(c)
        elif change < -tol:
            verdict = "faster, re-record"
            faster.append(c)
        else:
            verdict = "ok"
        print(f"{c:<22} {b_ir:>17.1f} {cur:>12.1f} {change:>+8.2%}  {verdict}")
    failed += print_tails(qp_sets, results, wall_tails)
    gone = [c for c in bcases if c not in results]
    if gone:
        print(f"cost_gate: note: in the baseline but not measured: {', '.join(gone)}")
    print(f"cost_gate: {len(cases)} cases in {wall:.0f} s: "
          + (f"FAILED ({', '.join(failed)})" if failed else "passed")
          + (f"; faster than the baseline: {', '.join(faster)} (re-record: scripts/record-baselines.sh)" if faster else "")
          + (f"; without a baseline: {', '.join(new)}" if new else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
