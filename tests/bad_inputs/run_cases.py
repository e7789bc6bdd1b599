#!/usr/bin/python3
"""Runs the bad-input table (cases.tsv) against the ikbench binary; one ctest (bad_inputs.table).

cases.tsv: one case a line, tab-separated:  id  command  exit  fragment  [file=content ...]
  command   ikbench arguments (shell words) after substitution
  exit      the expected exit code (2: bad input; 0: a correct result, checked by the fragment)
  fragment  must occur in the output (stdout + stderr)
  files     written into the case's folder before the run; content with \\n for newlines
            (a name ending in / is an empty folder)
Substitutions in commands and contents: {d} the case's folder, {S} the repository's scenarios/,
{M} its models/, {base} "extends: {S}/figure8.yaml" (the paper's scenario, as a base to override),
{V} the binary's version (ikbench --version), {F} the faulty test plug-in (--faulty: solvers that
crash, exit, hang, ...), {case:ID:SOLVER} a valid case file of that id (ikbench-case 2: the field
counts of `ikbench schema`, its FNV-1a checksum), {case-edited:ID:SOLVER} the same with a number
changed after the checksum was taken.

Every case must also: finish within 30 s (else: a hang); not die of a signal; with exit 2, print
exactly one line "ikbench: error: ..."; with a non-zero exit, leave the case folder as it was
(nothing half-written: no new file or folder, no temporary folder beside it, nothing in the
working folder). Exit status: the number of failing cases (0: all pass).
"""
import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
VERSION = ""
FAULTY = ""
FIELDS = (0, 0)  # a case file's row and timing fields (from ikbench schema)


def fnv1a64(data):
    h = 0xcbf29ce484222325
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


def case_file(cid, solver, edited=False):
    row = ",".join([solver] + ["x"] * (FIELDS[0] - 1))
    timing = ",".join([solver] + [""] * (FIELDS[1] - 1))
    body = (f"ikbench-case 2\nid {cid}\nversion {VERSION}\nresult done\nfields {FIELDS[0]} {FIELDS[1]}\n"
            f"row {row}\ntiming {timing}\n")
    text = body + "checksum %016x\n" % fnv1a64(body.encode())
    return text.replace(",x,", ",1.5,", 1) if edited else text


def expand(text, d):
    base = "extends: {S}/figure8.yaml"
    text = re.sub(r"\{case(-edited)?:([0-9a-f]{16}):([a-z-]+)\}", lambda m: case_file(m.group(2), m.group(3), bool(m.group(1))), text)
    return (text.replace("{base}", base).replace("{d}", str(d)).replace("{S}", str(ROOT / "scenarios"))
            .replace("{M}", str(ROOT / "models")).replace("{V}", VERSION).replace("{F}", FAULTY))


def snapshot(d):
    return sorted(str(p.relative_to(d)) for p in d.rglob("*"))


def run_case(ikbench, case, top):
    cid, command, code, fragment, *files = case
    d = top / cid
    d.mkdir()
    for f in files:
        name, _, content = f.partition("=")
        if name.endswith("/"):  # an empty folder
            (d / name).mkdir(parents=True)
            continue
        (d / name).parent.mkdir(parents=True, exist_ok=True)
        (d / name).write_text(expand(content.replace("\\n", "\n").replace("\\t", "\t"), d))
    work = d / "work"
    work.mkdir()
    before = snapshot(d)
    args = [str(Path(ikbench).resolve())] + shlex.split(expand(command, d))
    try:
        p = subprocess.run(args, cwd=work, capture_output=True, text=True, timeout=30)
    except subprocess.TimeoutExpired:
        return "hang: no exit within 30 s"
    out = p.stdout + p.stderr
    if p.returncode < 0:
        return f"killed by signal {-p.returncode}: {out[-400:]}"
    if p.returncode != int(code):
        return f"exit {p.returncode}, expected {code}: {out[-600:]}"
    if expand(fragment, d) not in out:
        return f"fragment '{fragment}' not in: {out[-600:]}"
    if p.returncode == 2:
        lines = p.stderr.splitlines()
        if len(lines) != 1 or not lines[0].startswith("ikbench: error: "):
            return f"not one 'ikbench: error:' line on stderr: {p.stderr[-600:]}"
    if p.returncode != 0 and snapshot(d) != before:
        return f"left files behind: {sorted(set(snapshot(d)) - set(before))}"
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ikbench", required=True)
    ap.add_argument("--cases", default=str(Path(__file__).with_name("cases.tsv")))
    ap.add_argument("--faulty", default="", help="tests/plugins/faulty_plugin.cpp built ({F})")
    ap.add_argument("--only", help="run only the cases whose id contains this")
    a = ap.parse_args()
    global VERSION, FAULTY, FIELDS
    VERSION = subprocess.run([str(Path(a.ikbench).resolve()), "--version"], capture_output=True,
                             text=True).stdout.split()[-1]
    FAULTY = str(Path(a.faulty).resolve()) if a.faulty else ""
    schema = json.loads(subprocess.run([str(Path(a.ikbench).resolve()), "schema"], capture_output=True, text=True).stdout)
    metrics = schema["metrics"]
    FIELDS = (len(schema["descriptors"]) + sum(not m["machine_dependent"] for m in metrics),
              1 + sum(m["machine_dependent"] for m in metrics))
    cases = []
    for n, line in enumerate(Path(a.cases).read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        fields = line.split("\t")
        if len(fields) < 4:
            sys.exit(f"{a.cases}:{n}: want id, command, exit, fragment, files...; got {len(fields)} fields")
        cases.append(fields)
    ids = [c[0] for c in cases]
    if len(set(ids)) != len(ids):
        sys.exit(f"{a.cases}: duplicate case ids")
    failed = 0
    with tempfile.TemporaryDirectory(prefix="ikb-bad-inputs-") as tmp:
        for case in cases:
            if a.only and a.only not in case[0]:
                continue
            why = run_case(a.ikbench, case, Path(tmp))
            if why:
                failed += 1
                print(f"FAIL {case[0]}: {why}")
    print(f"bad inputs: {len(cases) - failed} of {len(cases)} cases pass")
    return min(failed, 125)


if __name__ == "__main__":
    sys.exit(main())
