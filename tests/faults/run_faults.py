#!/usr/bin/python3
"""Fault scenarios for the output folders of run, sweep, render and report (ctest faults.*).

Sweep folders are durable (bench/runner/include/ikb/runner/sweep_dir.hpp): SIGTERM or kill -9
half-way, then a rerun, runs only the missing cases and gives the bytes of an uninterrupted run;
a killed shard is rerun and merged; a second sweep into the same folder is refused. The others
publish their folder whole (bench/runner/include/ikb/runner/publish.hpp): a rerun replaces
the old folder (no stale solver folders), SIGINT/SIGTERM leave no temporary folder and the old
result intact, kill -9 leaves a temporary folder that the next start removes, and a second writer
of the same folder is refused. Usage: run_faults.py --ikbench BIN [--only NAME]. Exit 0 if all pass.
"""
import argparse
import os
import select
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
IKB = None
FAULTY = None


def scenario(d, duration, solvers):
    f = d / f"s{duration}.yaml"
    f.write_text(f"extends: {ROOT}/scenarios/figure8.yaml\nduration: {duration}\nsolvers: [{', '.join(solvers)}]\n")
    return str(f)


def debris(d, name="out"):
    return sorted(p.name for p in d.iterdir() if p.name.startswith(f".{name}.tmp-") or p.name.startswith(f".{name}.old-"))


def tree(p):
    return sorted((str(q.relative_to(p)), q.stat().st_size if q.is_file() else -1) for q in p.rglob("*"))


def start(args, d):
    return subprocess.Popen([IKB] + args, cwd=d, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for_tmp(d, p, name="out", timeout=60):
    end = time.time() + timeout
    while time.time() < end:
        if debris(d, name):
            return True
        if p.poll() is not None:
            return False
        time.sleep(0.02)
    return False


def check(cond, what):
    if not cond:
        raise AssertionError(what)


def t_rerun_replaces(d):
    s = scenario(d, 0.1, ["dls"])
    r = subprocess.run([IKB, "run", s, "--solver", "dls", "--solver", "pinv", "--out", "out"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 0, r.stderr)
    r = subprocess.run([IKB, "run", s, "--solver", "qp-pdnn", "--out", "out"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 0, r.stderr)
    names = sorted(p.name for p in (d / "out").iterdir())
    check(names == [".ikbench-output", "qp-pdnn"], f"old solvers' folders left beside the new one: {names}")
    check(debris(d) == [], f"debris {debris(d)}")


def interrupted(d, sig):
    s_short, s_long = scenario(d, 0.1, ["dls"]), scenario(d, 400, ["qp-pdnn", "dls", "pinv"])
    check(subprocess.run([IKB, "run", s_short, "--out", "out"], cwd=d, capture_output=True).returncode == 0, "first run")
    before = tree(d / "out")
    p = start(["run", s_long, "--out", "out"], d)
    check(wait_for_tmp(d, p), "the long run never created its temporary folder")
    time.sleep(0.3)
    p.send_signal(sig)
    p.communicate(timeout=60)
    check(p.returncode == -sig, f"exit {p.returncode}, expected death by signal {sig}")
    check(tree(d / "out") == before, "the old result changed")
    return p


def t_sigterm_run(d):
    interrupted(d, signal.SIGTERM)
    check(debris(d) == [], f"SIGTERM left {debris(d)}")


def t_sigint_run(d):
    interrupted(d, signal.SIGINT)
    check(debris(d) == [], f"SIGINT left {debris(d)}")


def t_kill9_then_rerun(d):
    interrupted(d, signal.SIGKILL)
    left = debris(d)
    check(len(left) == 1, f"kill -9 should leave one temporary folder, left {left}")
    s = scenario(d, 0.1, ["dls"])
    r = subprocess.run([IKB, "run", s, "--out", "out"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 0, r.stderr)
    check("removed" in r.stderr and left[0] in r.stderr, f"leftover not reported: {r.stderr}")
    check(debris(d) == [], f"leftover not removed: {debris(d)}")
    check(sorted(p.name for p in (d / "out").iterdir()) == [".ikbench-output", "dls"], "mixed result")


def t_second_writer_refused(d):
    s_long, s_short = scenario(d, 400, ["qp-pdnn", "dls"]), scenario(d, 0.1, ["dls"])
    p = start(["run", s_long, "--out", "out"], d)
    check(wait_for_tmp(d, p), "the long run never started")
    r = subprocess.run([IKB, "run", s_short, "--out", "out"], cwd=d, capture_output=True, text=True)
    p.send_signal(signal.SIGTERM)
    p.communicate(timeout=60)
    check(r.returncode == 2, f"second writer: exit {r.returncode}: {r.stderr}")
    check(f"another ikbench (pid {p.pid}) is writing this folder" in r.stderr, r.stderr)
    check(not (d / "out").exists() and debris(d) == [], "files left")


def t_dead_leftover_cleaned(d):
    (d / ".out.tmp-999999999-feed").mkdir()
    (d / ".out.tmp-999999999-feed" / "trace.csv.tmp").write_text("x" * 1000)
    s = scenario(d, 0.1, ["dls"])
    r = subprocess.run([IKB, "run", s, "--out", "out"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 0 and "removed" in r.stderr, r.stderr)
    check(debris(d) == [], f"left {debris(d)}")


def t_interrupted_commit_restored(d):
    s = scenario(d, 0.1, ["dls"])
    check(subprocess.run([IKB, "run", s, "--out", "out"], cwd=d, capture_output=True).returncode == 0, "run")
    (d / "out").rename(d / ".out.old-999999999-feed")  # killed between the two renames of a commit
    r = subprocess.run([IKB, "sweep", "/nonexistent.yaml", "--out", "out"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 2, r.stderr)
    r = subprocess.run([IKB, "run", s, "--solver", "pinv", "--out", "out"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 0 and "restored" in r.stderr, r.stderr)
    check(sorted(p.name for p in (d / "out").iterdir()) == [".ikbench-output", "pinv"], "not replaced whole")
    check(debris(d) == [], f"left {debris(d)}")


def t_long_run_prints_progress(d):
    s = scenario(d, 1100, ["dls"])  # 1.1e6 control steps
    p = start(["run", s, "--out", "out"], d)
    err, end = "", time.time() + 120
    while "ETA" not in err and time.time() < end and p.poll() is None:
        if select.select([p.stderr], [], [], 1.0)[0]:
            err += p.stderr.readline()
    p.send_signal(signal.SIGTERM)
    err += p.communicate(timeout=60)[1]
    check("run dls: t = " in err and "ETA" in err, f"no progress line: {err}")
    check(debris(d) == [], f"left {debris(d)}")


def interrupt_fresh(d, args, sig, name="out", delay=0.3):
    """Starts a command that writes d/NAME (not there yet), signals it mid-way: nothing may remain."""
    p = start(args + ["--out", name], d)
    check(wait_for_tmp(d, p, name), f"{args[0]} never created its temporary folder")
    time.sleep(delay)
    p.send_signal(sig)
    p.communicate(timeout=60)
    check(p.returncode == -sig, f"exit {p.returncode}, expected death by signal {sig}")
    check(debris(d, name) == [] and not (d / name).exists(), f"left {debris(d, name)}")


# 120 s cases take ~0.2-0.3 s each: the tests that interrupt a sweep mid-way (or start a second one
# beside it) need it still running when they act; at 20 s (~40 ms a case since the sweeps got
# faster) a loaded machine sometimes saw it finish first.
def sweep_file(d, duration=120, ks=(0.1, 0.2, 0.3, 0.4, 0.5, 0.6)):
    w = d / "w.yaml"
    w.write_text(f"scenario: {ROOT}/scenarios/figure8.yaml\nduration: {duration}\ngrid:\n"
                 f"  trajectory.k: [{', '.join(map(str, ks))}]\n  solver: [qp-pdnn, dls]\n")
    return str(w)


def cases(d, name="out"):
    c = d / name / "cases"
    return sorted(p.name for p in c.iterdir() if p.suffix == ".case") if c.exists() else []


def sweep_temps(d, name="out"):
    """Temporary files or folders inside a sweep folder (there must be none after any start)."""
    return sorted(str(p.relative_to(d)) for p in (d / name).rglob("*") if ".tmp" in p.name) if (d / name).exists() else []


def wait_for_cases(d, p, n, name="out", timeout=120):
    end = time.time() + timeout
    while time.time() < end and p.poll() is None:
        if len(cases(d, name)) >= n:
            return True
        time.sleep(0.05)
    return False


def interrupted_sweep(d, sig):
    """Kills a 12-case sweep once 4 cases are done; the rerun must run only the rest and give the
    bytes of an uninterrupted run."""
    w = sweep_file(d)
    ref = subprocess.run([IKB, "sweep", w, "--jobs", "2", "--out", "ref"], cwd=d, capture_output=True, text=True)
    check(ref.returncode == 0, ref.stderr)
    p = start(["sweep", w, "--jobs", "2", "--out", "out"], d)
    check(wait_for_cases(d, p, 4), "the sweep never wrote 4 case files")
    p.send_signal(sig)
    p.communicate(timeout=60)
    check(p.returncode == -sig, f"exit {p.returncode}, expected death by signal {sig}")
    done = len(cases(d))
    check(4 <= done < 12, f"{done} case files after the kill")
    check(not (d / "out" / "sweep.csv").exists(), "sweep.csv written by a killed sweep")
    if sig != signal.SIGKILL:
        check(sweep_temps(d) == [], f"signal {sig} left {sweep_temps(d)}")
    r = subprocess.run([IKB, "sweep", w, "--jobs", "2", "--out", "out"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 0, r.stderr)
    check(f"{done} of 12 cases already in" in r.stderr and f"ran {12 - done}," in r.stdout,
          f"the rerun did not skip the {done} done: {r.stdout} {r.stderr}")
    check(sweep_temps(d) == [], f"stale temporary files: {sweep_temps(d)}")
    check(len(cases(d)) == 12, f"{len(cases(d))} case files")
    check((d / "out" / "sweep.csv").read_bytes() == (d / "ref" / "sweep.csv").read_bytes(),
          "resumed sweep.csv differs from the uninterrupted one")


def t_sigterm_sweep_resumes(d):
    interrupted_sweep(d, signal.SIGTERM)


def t_kill9_sweep_resumes(d):
    interrupted_sweep(d, signal.SIGKILL)


def t_kill9_leftover_temp_removed(d):
    w = sweep_file(d, duration=0.05, ks=(0.1,))
    check(subprocess.run([IKB, "sweep", w, "--out", "out"], cwd=d, capture_output=True).returncode == 0, "sweep")
    dead = d / "out" / "cases" / ".tmp-999999999-feed"  # what kill -9 leaves mid-write
    dead.mkdir()
    (dead / "0123456789abcdef.case").write_text("ikbench-case 1\nid 0123")
    (d / "out" / "sweep.csv.tmp").write_text("half")
    r = subprocess.run([IKB, "sweep", w, "--out", "out"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 0 and "removed 2 temporary file(s)" in r.stderr, r.stderr)
    check(sweep_temps(d) == [], f"left {sweep_temps(d)}")


def t_kill9_shard_worker_then_merge(d):
    """Three shard processes; one is killed with kill -9 mid-way and rerun: the merge has every
    case once and equals the unsharded run."""
    w = sweep_file(d)
    ref = subprocess.run([IKB, "sweep", w, "--jobs", "1", "--out", "ref"], cwd=d, capture_output=True, text=True)
    check(ref.returncode == 0, ref.stderr)
    procs = [start(["sweep", w, "--jobs", "1", "--shard", f"{i}/3", "--out", f"s{i}"], d) for i in range(3)]
    check(wait_for_cases(d, procs[1], 1, name="s1"), "shard 1 never wrote a case")
    procs[1].send_signal(signal.SIGKILL)
    for p in procs:
        p.communicate(timeout=120)
    check(procs[1].returncode == -signal.SIGKILL, f"shard 1: exit {procs[1].returncode}")
    r = subprocess.run([IKB, "merge", "s0", "s1", "s2", "--out", "m"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 2 and "cases missing" in r.stderr, f"merge of an incomplete shard: {r.stderr}")
    r = subprocess.run([IKB, "sweep", w, "--shard", "1/3", "--out", "s1"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 0 and "already in" in r.stderr, r.stderr)
    r = subprocess.run([IKB, "merge", "s0", "s1", "s2", "--out", "m"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 0, r.stderr)
    check((d / "m" / "sweep.csv").read_bytes() == (d / "ref" / "sweep.csv").read_bytes(), "merged sweep.csv differs")
    check(sum(len(cases(d, f"s{i}")) for i in range(3)) == 12, "a case ran in two shards")
    for i in range(3):
        check(sweep_temps(d, f"s{i}") == [], f"left {sweep_temps(d, f's{i}')}")


def t_second_sweep_refused(d):
    w = sweep_file(d)
    p = start(["sweep", w, "--jobs", "1", "--out", "out"], d)
    check(wait_for_cases(d, p, 1), "the first sweep never wrote a case")
    r = subprocess.run([IKB, "sweep", w, "--out", "out"], cwd=d, capture_output=True, text=True)
    p.send_signal(signal.SIGTERM)
    p.communicate(timeout=60)
    check(r.returncode == 2, f"second sweep: exit {r.returncode}: {r.stderr}")
    check(f"another ikbench (pid {p.pid}) is writing this folder" in r.stderr, r.stderr)
    check(len(r.stderr.splitlines()) == 1, f"not one line: {r.stderr}")


def t_sigint_render(d):
    s = scenario(d, 8, ["dls"])
    interrupt_fresh(d, ["render", s, "--solver", "dls", "--no-video", "--width", "160", "--height", "120", "--every-s",
                        "0.01"], signal.SIGINT, delay=0.5)


def t_sigterm_report(d):
    interrupt_fresh(d, ["report", "--jobs", "1"], signal.SIGTERM, name="rep", delay=1.0)


# ---- solvers that crash, exit, hang or change the FP environment (tests/plugins/faulty_plugin.cpp)

GOOD = ["dls", "qp-pdnn", "pinv"]
# (under AddressSanitizer a SIGSEGV ends as its abort, and exit() runs its leak check: the words
# below hold for both builds)
BAD = {"fault-segv": "crashed: SIG", "fault-exit": "exited with status",
       "fault-hang": "timeout: one solve ran longer than 1 s", "fault-throw": "not a std::exception",
       "fault-fpmode": None}  # fpmode runs to the end: its case is ok, the cases after it must not change


def good_rows(csv_text):
    return [l for l in csv_text.splitlines()[1:] if l.split(",")[0] in GOOD]


def t_faulty_plugin_sweep(d):
    """Each study completes; the other cases are published, byte-identical to a run without the bad solvers."""
    check(FAULTY, "no --faulty plug-in")
    clean = d / "clean.yaml"
    clean.write_text(f"scenario: {ROOT}/scenarios/figure8.yaml\nduration: 3\ngrid:\n  solver: [{', '.join(GOOD)}]\n")
    bad = d / "bad.yaml"  # every good solver after a bad one, so that a worker reused after fpmode runs them
    order = ["fault-fpmode", "dls", "fault-segv", "qp-pdnn", "fault-exit", "fault-hang", "pinv", "fault-throw"]
    bad.write_text(f"scenario: {ROOT}/scenarios/figure8.yaml\nduration: 3\ngrid:\n  solver: [{', '.join(order)}]\n")
    r = subprocess.run([IKB, "sweep", str(clean), "--out", "clean", "--jobs", "1"], cwd=d, capture_output=True, text=True)
    check(r.returncode == 0, r.stderr[-400:])
    want = good_rows((d / "clean" / "sweep.csv").read_text())
    for jobs in ("1", "2"):
        out = f"bad{jobs}"
        r = subprocess.run([IKB, "sweep", str(bad), "--plugin", FAULTY, "--out", out, "--jobs", jobs, "--step-timeout", "1"],
                           cwd=d, capture_output=True, text=True, timeout=120)
        check(r.returncode == 0, f"--jobs {jobs}: exit {r.returncode}: {r.stderr[-400:]}")
        got = good_rows((d / out / "sweep.csv").read_text())
        check(got == want, f"--jobs {jobs}: the good solvers' rows differ from a run without the bad ones")
        failed = (d / out / "failed.csv").read_text()
        for solver, words in BAD.items():
            if words:
                check(solver in failed and words in failed, f"--jobs {jobs}: failed.csv lacks {solver}: {words}: {failed}")
        check("fault-fpmode" not in failed, f"--jobs {jobs}: fault-fpmode's case should complete")
        # a plain resume keeps the recorded crashes; --retry-failed runs them again (and they fail again)
        r = subprocess.run([IKB, "sweep", str(bad), "--plugin", FAULTY, "--out", out, "--jobs", jobs], cwd=d,
                           capture_output=True, text=True, timeout=120)
        check(r.returncode == 0 and "failed before: --retry-failed" in r.stderr, f"resume: {r.stderr[-300:]}")


def t_faulty_plugin_run(d):
    """`run` with a crashing solver publishes the others, identical to a run without it."""
    check(FAULTY, "no --faulty plug-in")
    s = scenario(d, 3, GOOD)
    r = subprocess.run([IKB, "run", s, "--out", "clean"] + sum([["--solver", g] for g in GOOD], []), cwd=d,
                       capture_output=True, text=True)
    check(r.returncode == 0, r.stderr[-300:])
    solvers = ["fault-fpmode", "dls", "fault-segv", "qp-pdnn", "fault-exit", "pinv"]
    r = subprocess.run([IKB, "run", s, "--plugin", FAULTY, "--out", "bad"] + sum([["--solver", g] for g in solvers], []),
                       cwd=d, capture_output=True, text=True, timeout=120)
    check(r.returncode == 0, f"exit {r.returncode}: {r.stderr[-300:]}")
    check("fault-segv: crashed: SIG" in r.stderr and "fault-exit: exited with status" in r.stderr, r.stderr[-400:])
    names = sorted(p.name for p in (d / "bad").iterdir() if not p.name.startswith("."))
    check(names == sorted(["fault-fpmode"] + GOOD), f"published: {names}")
    for g in GOOD:
        check((d / "bad" / g / "trace.csv").read_bytes() == (d / "clean" / g / "trace.csv").read_bytes(),
              f"{g}: trace differs from a run without the bad solvers")


def main():
    global IKB, FAULTY
    ap = argparse.ArgumentParser()
    ap.add_argument("--ikbench", required=True)
    ap.add_argument("--faulty", help="tests/plugins/faulty_plugin.cpp built")
    ap.add_argument("--only")
    a = ap.parse_args()
    IKB = str(Path(a.ikbench).resolve())
    FAULTY = str(Path(a.faulty).resolve()) if a.faulty else None
    tests = [(n, f) for n, f in globals().items() if n.startswith("t_") and (not a.only or a.only in n)]
    failed = 0
    with tempfile.TemporaryDirectory(prefix="ikb-faults-") as tmp:
        for name, fn in tests:
            d = Path(tmp) / name
            d.mkdir()
            t0 = time.time()
            try:
                fn(d)
                print(f"ok   {name} ({time.time() - t0:.1f} s)")
            except Exception as e:  # noqa: BLE001 - report every failure
                failed += 1
                print(f"FAIL {name}: {e}")
    return failed


if __name__ == "__main__":
    sys.exit(main())
