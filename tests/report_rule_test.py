#!/usr/bin/python3
"""The report's singularity verdict rule (scripts/report_robots.py, robust_on) on real runs: on
the LWR's reach path a solver made to stand still (fault-stall of tests/plugins/faulty_plugin.cpp,
θ̇ = 0 from t = 1 s) fails the rule for its stall, qp-exact beside it passes, and each clause fails
on the row that breaks it (a velocity bound left, a lag, pinv's own peak); the verdict over start
postures is yes only when the rule holds in every posture of every robot. Usage:
report_rule_test.py --ikbench BIN --faulty PLUGIN.so"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import report_robots  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--ikbench", required=True)
ap.add_argument("--faulty", required=True)
a = ap.parse_args()
failures = []


def expect(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


with tempfile.TemporaryDirectory() as d:
    scen = os.path.join(d, "reach.yaml")
    with open(scen, "w") as f:
        f.write("extends: %s/scenarios/kuka_lwr/reach.yaml\nsolver_params:\n  fault-stall:\n    after: 3000\n" % ROOT)
    solvers = ["pinv", "qp-exact", "fault-stall"]
    r = subprocess.run([a.ikbench, "run", scen, "--plugin", a.faulty, "--out", os.path.join(d, "out")] +
                       sum([["--solver", s] for s in solvers], []), capture_output=True, text=True)
    expect(r.returncode == 0, "the reach runs (%s)" % r.stderr[-300:])
    rows = {}
    for s in solvers:
        with open(os.path.join(d, "out", s, "summary.json")) as f:
            rows[s] = json.load(f)
    stall = rows["fault-stall"]["longest_stall_s"]
    # it stands still from t = 1 s to 8 s; the target is beyond the reach from 3.06 to 4.94 s (a
    # stall is counted only while it is reachable), so the longest stall is the way back from where
    # the target re-enters the reach, about 3.06 s
    expect(3.0 <= stall <= 3.1, "longest_stall_s of fault-stall is its stall on the way back, ~3.06 s (%g)" % stall)
    expect(rows["qp-exact"]["longest_stall_s"] < 0.1, "qp-exact does not stall on the LWR's reach")
    verdict = report_robots.robust_on("reach", rows, ["qp-exact", "fault-stall"])
    expect(any("stood still" in w for w in verdict["fault-stall"]), "the stalling solver fails the rule for its stall: %s"
           % verdict["fault-stall"])
    expect(verdict["qp-exact"] == [], "qp-exact passes beside it: %s" % verdict["qp-exact"])

    # each clause on its own: copies of qp-exact's row with one thing broken
    base = dict(rows["qp-exact"])
    cases = {"velocity bound left": (dict(base, velocity_limit_violations=3), "left its bounds"),
             "a lag": (dict(base, mean_error_reachable_m=10 * base["mean_error_reachable_m"] + 0.01), "Δr"),
             "pinv's peak": (dict(base, peak_joint_speed_ratio_reachable=0.9 * rows["pinv"]["peak_joint_speed_ratio_reachable"]),
                             "peak speed")}
    for what, (row, words) in cases.items():
        v = report_robots.robust_on("reach", {"pinv": rows["pinv"], "qp-exact": base, "x": row}, ["x"])["x"]
        expect(len(v) == 1 and words in v[0], "%s fails exactly that clause: %s" % (what, v))
    calm = dict(rows["pinv"], peak_joint_speed_ratio_reachable=0.8)  # pinv within its limits: not judged
    v = report_robots.robust_on("reach", {"pinv": calm, "qp-exact": base}, ["qp-exact"])["qp-exact"]
    expect(v == [] and not report_robots.speed_tested("reach", {"pinv": calm}),
           "where pinv stays within its limits the speed clause is not judged")

    # the verdict table over start postures (_verdicts): two robots, three postures each; the
    # candidate stalls in one posture of one robot, so it is "no" with that robot and count named
    report_robots.ROBOTS[:] = [("a", "Arm A"), ("b", "Arm B")]
    stalled = dict(base, longest_stall_s=2.0)
    good = {"pinv": rows["pinv"], "qp-exact": base}
    postures = {p: {"a": [good, good, good], "b": [good, {"pinv": rows["pinv"], "qp-exact": stalled}, good]}
                for p in report_robots.SINGULAR_PATHS}
    tables = []
    report_robots._verdicts(postures, lambda *_: None, lambda header, t: tables.append((header, t)))
    verdicts = {(r[0], r[1]): r for r in tables[-1][1]}
    row = verdicts[("reach", "qp-exact")]
    expect(row[2] == "Arm A 3/3, Arm B 2/3" and row[3] == "**no**" and row[4] == "Arm B: stall (1)",
           "one stalled posture of one robot makes the verdict no, named with its count: %s" % row[2:5])
    postures = {p: {"a": [good] * 3, "b": [good] * 3} for p in report_robots.SINGULAR_PATHS}
    tables = []
    report_robots._verdicts(postures, lambda *_: None, lambda header, t: tables.append((header, t)))
    row = {(r[0], r[1]): r for r in tables[-1][1]}[("reach", "qp-exact")]
    expect(row[3] == "**yes**" and row[4] == "-", "the rule holding in every posture of every robot is yes: %s" % row[2:5])

sys.exit(1 if failures else 0)
