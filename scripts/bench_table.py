#!/usr/bin/python3
"""Prints the per-step cost of every solver from ikb_micro's JSON (Google Benchmark format).

Usage: bench_table.py [micro.json] [--stat median|mean] [--baseline kdl-wdls]

Rows: the BM_SolverStep/<solver> benchmarks (solve() alone on the recorded figure-eight), with
the full control step (BM_FullControlStep/<solver>) beside them, both in ns per control step, and
the ratio of the solver's time to the baseline's (kdl-wdls by default). With repetitions the
chosen aggregate is used (median by default), else the single run. CPU time is shown, since it is
the robust one on a loaded machine; wall time is in the JSON. Standard library only.
"""
import argparse
import json
import sys

UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def load(path, stat):
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    rows = {}  # run_name -> (cpu ns, real ns, the JSON entry with its counters)
    for b in data.get("benchmarks", []):
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != stat:
            continue
        name = b.get("run_name", b["name"])
        if b.get("run_type") != "aggregate" and name in rows:
            continue  # repetitions without aggregates: keep the first
        scale = UNIT_NS[b.get("time_unit", "ns")]
        rows[name] = (b["cpu_time"] * scale, b["real_time"] * scale, b)
    return data.get("context", {}), rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json", nargs="?", default="out/bench/micro.json")
    ap.add_argument("--stat", default="median", choices=["median", "mean"])
    ap.add_argument("--baseline", default="kdl-wdls")
    args = ap.parse_args()
    try:
        context, rows = load(args.json, args.stat)
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"bench_table: cannot read {args.json}: {e}")

    solvers = [n.split("/", 1)[1] for n in rows if n.startswith("BM_SolverStep/")]
    if not solvers:
        sys.exit(f"bench_table: no BM_SolverStep/* benchmarks in {args.json}")
    base = rows.get("BM_SolverStep/" + args.baseline)
    base_ns = base[0] if base else None

    print(f"{context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz, "
          f"{args.stat} CPU time, ns per control step")
    head = f"{'solver':<14} {'solve ns':>10} {'vs ' + args.baseline:>12} {'full step ns':>13} {'non-ok':>7}"
    print(head)
    print("-" * len(head))
    for s in solvers:
        cpu, _, b = rows["BM_SolverStep/" + s]
        ratio = f"{cpu / base_ns:.3f}" if base_ns else "n/a"
        full = rows.get("BM_FullControlStep/" + s)
        full_s = f"{full[0]:.0f}" if full else "-"
        non_ok = b.get("non_ok")
        non_ok_s = f"{non_ok:.3f}" if isinstance(non_ok, (int, float)) else "-"
        print(f"{s:<14} {cpu:>10.1f} {ratio:>12} {full_s:>13} {non_ok_s:>7}")
    for name in ("BM_Kinematics", "BM_KdlWdlsCartToJnt", "BM_PdnnEulerIteration"):
        if name in rows:
            print(f"{name:<22} {rows[name][0]:>10.1f} ns")
    pdnn = rows.get("BM_PdnnEulerIteration")
    if pdnn:
        verdict = "<=" if pdnn[0] <= 50.0 else ">"
        print(f"qp-pdnn solve() with one Euler iteration: {pdnn[0]:.1f} ns {verdict} 50 ns")
    loop = rows.get("BM_PdnnEulerIterationInLoop")
    if loop and "s_per_iteration" in loop[2]:
        per = loop[2]["s_per_iteration"] * 1e9
        verdict = "<=" if per <= 50.0 else ">"
        print(f"qp-pdnn Euler iteration inside a 100-step solve(): {per:.1f} ns {verdict} 50 ns")
    full, kdl = rows.get("BM_FullControlStep/qp-exact"), rows.get("BM_KdlWdlsCartToJnt")
    if full and kdl:
        print(f"full control step with qp-exact / KDL wdls CartToJnt: {full[0] / kdl[0]:.2f} (target <= 0.5)")


if __name__ == "__main__":
    main()
