#!/usr/bin/env python3
"""Plug-ins through the real binary (ctest plugins.check_solver).

check-solver fails each broken solver of tests/plugins/broken_plugin.cpp on exactly the check it
breaks and passes the others; the loader refuses another interface version, a library without
entry points, a file that is no shared library, a missing file and a solver name defined twice, each with one line naming the
plug-in and exit 2; a plug-in solver runs in `run` and `sweep` and takes `solver_params:`.
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

ap = argparse.ArgumentParser()
for a in ("--ikbench", "--source", "--broken", "--wrong-version", "--no-entry", "--position", "--faulty"):
    ap.add_argument(a, required=True)
args = ap.parse_args()
failures, passes = [], []


def ikbench(*argv):
    return subprocess.run([args.ikbench, *argv], capture_output=True, text=True, timeout=300)


def expect(cond, what):
    print(("ok    " if cond else "FAIL  ") + what)
    (passes if cond else failures).append(what)


def table(stdout):
    """check name -> result, from check-solver's table (columns split by two spaces or more)."""
    rows = {}
    for line in stdout.splitlines()[2:]:
        cells = [c for c in line.split("  ") if c.strip()]
        if len(cells) >= 2 and cells[1].strip() in ("pass", "FAIL", "skip", "info"):
            rows[cells[0].strip()] = cells[1].strip()
    return rows


CHECKS = ["task (position)", "task (pose)", "bounds", "singular J", "determinism, reset()",
          "heap allocations", "KKT vs qp-exact", "output on every call", "heap allocations, every call",
          "FP environment", "time per call", "time per step"]
BREAKS = {"broken-bounds": ["bounds"], "broken-alloc": ["heap allocations", "heap allocations, every call"],
          "broken-nan": ["singular J"]}
for solver, broken in BREAKS.items():
    r = ikbench("check-solver", solver, "--plugin", args.broken)
    rows = table(r.stdout)
    expect(r.returncode == 1, "%s: check-solver exits 1 (got %d; %s)" % (solver, r.returncode, r.stderr.strip()))
    expect(sorted(rows) == sorted(CHECKS), "%s: the table has every check (%s)" % (solver, sorted(rows)))
    failed = sorted(k for k, v in rows.items() if v == "FAIL")
    expect(failed == sorted(broken), "%s: fails exactly %s (failed: %s)" % (solver, broken, failed))
    expect(("FAIL: " + ", ".join(broken)) in r.stdout, "%s: the last line names the failed check" % solver)
    expect("against" in r.stdout.splitlines()[-1], "%s: the verdict line gives the task tolerance" % solver)

# Faults a real plug-in can have (tests/plugins/faulty_plugin.cpp): a crash, an exit, a hang fail
# the part they happen in, named, and the other parts still run; what is rare (one NaN in 500
# calls, one allocation in 64) or global (the FP environment) fails its every-call check.
# (under AddressSanitizer a SIGSEGV ends as its abort and exit() runs its leak check: the words
# hold for both builds)
FAULTS = {"fault-segv": ("timed loop", "crashed: SIG"),
          "fault-abort": ("timed loop", "crashed: SIGABRT in solve at step 2000"),
          "fault-exit": ("timed loop", "exited with status"),
          "fault-throw": ("timed loop", "threw an exception that is not a std::exception in solve at step 2000"),
          "fault-hang": ("timed loop", "timeout: one solve ran longer than 1 s"),
          "fault-rarenan": ("output on every call", "first: call 250"),
          "fault-rarealloc": ("heap allocations, every call", "78 in 5000 timed calls"),
          "fault-fpmode": ("FP environment", "rounding mode upward, flush-to-zero on, denormals-are-zero on")}
for solver, (part, words) in FAULTS.items():
    r = ikbench("check-solver", solver, "--plugin", args.faulty, "--step-timeout", "1")
    rows = table(r.stdout)
    expect(r.returncode == 1, "%s: check-solver exits 1 (got %d; %s)" % (solver, r.returncode, r.stderr.strip()[-300:]))
    expect(rows.get(part) == "FAIL" and words in r.stdout, "%s: '%s' fails with '%s' (%s)" % (solver, part, words, r.stdout[-600:]))
    expect(rows.get("task (position)") == "pass", "%s: the parts before it still ran and passed" % solver)

# The same binary passes a built-in solver (exit 0), beside the plug-in.
r = ikbench("check-solver", "dls", "--plugin", args.broken)
expect(r.returncode == 0 and "dls: pass" in r.stdout, "dls passes (exit %d)" % r.returncode)


def refused(argv, words, what):
    r = ikbench(*argv)
    lines = r.stderr.strip().splitlines()
    ok = (r.returncode == 2 and len(lines) == 1 and all(w in lines[0] for w in words))
    expect(ok, "%s: exit 2, one line with %s (exit %d: %r)" % (what, words, r.returncode, r.stderr.strip()))


# the host's interface version, from the header (the wrong-version plug-in declares it + 1)
with open(os.path.join(args.source, "solvers/include/ikb/solvers/plugin.hpp"), encoding="utf-8") as f:
    host = int(re.search(r"kPluginInterfaceVersion = (\d+);", f.read()).group(1))
refused(["list", "--plugin", args.wrong_version],
        [args.wrong_version, f"interface version {host + 1}", f"has {host}"],
        "another interface version")
refused(["list", "--plugin", args.no_entry], [args.no_entry, "not an ikbench plug-in"], "no entry point")
refused(["list", "--plugin", args.broken, "--plugin", args.broken], ["broken-bounds", "already defined"],
        "a solver defined twice")
not_elf = os.path.join(args.source, "scenarios", "figure8.yaml")
refused(["list", "--plugin", not_elf], [not_elf, "cannot load"], "a file dlopen refuses")
refused(["run", os.path.join(args.source, "scenarios", "figure8.yaml"), "--plugin", "no/such.so"],
        ["no/such.so", "no such file"], "a missing file")

r = ikbench("list", "--params", "--plugin", args.broken)
expect(r.returncode == 0 and all(s in r.stdout for s in BREAKS) and "scale" in r.stdout,
       "list shows the plug-in's solvers and their parameters")

with tempfile.TemporaryDirectory() as tmp:
    base = os.path.join(args.source, "scenarios", "figure8.yaml")
    scen = os.path.join(tmp, "short.yaml")
    with open(scen, "w") as f:
        f.write("extends: %s\nduration: 0.5\nsolver_params:\n  broken-alloc:\n    scale: 1\n" % base)
    r = ikbench("run", scen, "--plugin", args.broken, "--solver", "broken-alloc", "--solver", "dls",
                "--out", os.path.join(tmp, "run"))
    summary = os.path.join(tmp, "run", "broken-alloc", "summary.json")
    expect(r.returncode == 0 and os.path.exists(summary), "run: the plug-in solver runs (exit %d: %s)"
           % (r.returncode, r.stderr.strip()[-300:]))

    bad = os.path.join(tmp, "bad.yaml")
    with open(bad, "w") as f:
        f.write("extends: %s\nduration: 0.5\nsolver_params:\n  broken-alloc:\n    scale: -1\n" % base)
    refused(["run", bad, "--plugin", args.broken, "--solver", "broken-alloc"],
            ["bad.yaml:5", "solver_params.broken-alloc.scale", "(0, 10]"], "a plug-in parameter out of its declared range")

    sweep = os.path.join(tmp, "sweep.yaml")
    with open(sweep, "w") as f:
        f.write("scenario: %s\ngrid:\n  solver: [broken-bounds, dls]\n  solver_params.broken-bounds.scale: [1, 0.5]\n"
                % scen)
    r = ikbench("sweep", sweep, "--plugin", args.broken, "--jobs", "1", "--out", os.path.join(tmp, "sweep"))
    path = os.path.join(tmp, "sweep", "sweep.csv")
    rows = list(csv.DictReader(open(path))) if os.path.exists(path) else []
    expect(r.returncode == 0 and [x["solver"] for x in rows].count("broken-bounds") == 2,
           "sweep: the plug-in solver's cases run (exit %d: %s)" % (r.returncode, r.stderr.strip()[-300:]))
    # the case ids carry the plug-in's bytes: the same .so resumes every case, a rebuilt one
    # (other bytes, same name) reruns its own cases and keeps only dls's
    r = ikbench("sweep", sweep, "--plugin", args.broken, "--jobs", "1", "--out", os.path.join(tmp, "sweep"))
    expect("3 of 3 cases already in" in r.stderr, "sweep: the same plug-in resumes all 3 cases (%s)" % r.stderr.strip()[-200:])
    rebuilt = os.path.join(tmp, "rebuilt", os.path.basename(args.broken))
    os.makedirs(os.path.dirname(rebuilt))
    with open(args.broken, "rb") as src, open(rebuilt, "wb") as dst:
        dst.write(src.read() + b"\0rebuilt")  # trailing bytes: the ELF loads the same
    r = ikbench("sweep", sweep, "--plugin", rebuilt, "--jobs", "1", "--out", os.path.join(tmp, "sweep"))
    expect(r.returncode == 0 and "1 of 3 cases already in" in r.stderr,
           "sweep: a rebuilt plug-in reruns its cases (%s)" % r.stderr.strip()[-200:])

    # a position solver from a plug-in runs in pose reaching beside the built-in ones
    r = ikbench("list", "--position", "--plugin", args.position)
    expect(r.returncode == 0 and "plugin-newton" in r.stdout, "list --position shows the plug-in's position solver")
    pose = os.path.join(tmp, "pose.yaml")
    with open(pose, "w") as f:
        f.write("extends: %s\npose_reaching: {samples: 20, time_limit_s: 1, max_iterations: 500}\n"
                "solver_params:\n  plugin-newton:\n    damping: 1e-5\n"
                % os.path.join(args.source, "scenarios", "kuka_lwr", "pose_reaching.yaml"))
    r = ikbench("run", pose, "--plugin", args.position, "--solver", "plugin-newton", "--solver", "bounded-lm",
                "--out", os.path.join(tmp, "pose"))
    summary = os.path.join(tmp, "pose", "plugin-newton", "summary.json")
    rate = json.load(open(summary))["solve_rate"] if os.path.exists(summary) else None
    expect(r.returncode == 0 and rate is not None and rate > 0 and
           os.path.exists(os.path.join(tmp, "pose", "plugin-newton", "queries.csv")),
           "run: the plug-in position solver answers pose-reaching queries (exit %d, solve_rate %s: %s)"
           % (r.returncode, rate, r.stderr.strip()[-300:]))
    r = ikbench("check-solver", "plugin-newton", "--plugin", args.position)
    expect(r.returncode == 0 and "plug-in position solver" in r.stdout and "plugin-newton: pass" in r.stdout,
           "check-solver runs the position contract on the plug-in's position solver (exit %d: %s)"
           % (r.returncode, r.stdout.strip()[-400:]))
    refused(["run", pose, "--solver", "plugin-newton"], ["plugin-newton"],
            "without --plugin the position solver is unknown")

print("%d passed, %d failed" % (len(passes), len(failures)))
sys.exit(1 if failures else 0)
