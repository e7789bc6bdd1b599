#!/usr/bin/env python3
"""ctest docs.pages: README.md and docs/*.md as a user meets them.

- every command of a code block that starts with `ikbench` or `bash scripts/` (or is one of the
  set-up lines the pages use: `mkdir`, `printf`, `cp`, `/usr/bin/python3 scripts/`) runs and exits 0
  (or with the code a trailing `# exit N` gives); one marked `# (long)` is skipped and listed
  (`--long` runs those too), one marked `# (cluster)` (it needs a Slurm cluster) is skipped. Each page's commands run in order in a sandbox of its own: a
  temporary folder holding links to the repository's top-level entries (so out/ is the
  sandbox's), with build/release/bin first on PATH;
- every relative link and image exists;
- no page carries an absolute path of a machine, a clock time, a commit hash or an issue number;
- the generated blocks are current (scripts/docs_sync.py --check).

    /usr/bin/python3 tests/docs_test.py --build-dir build/release [--long] [--page README.md]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from docs_sync import pages  # noqa: E402  (README.md and docs/*.md: the pages both check)

FENCE = re.compile(r"^```")
# what a reader pastes: ikbench itself, the scripts, and the file set-up lines the pages use
RUNNABLE = ("ikbench ", "bash scripts/", "/usr/bin/python3 scripts/", "mkdir ", "printf ", "cp ")
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FORBIDDEN = [
    (re.compile(r"(?<![\w.~])/(home|root|work|Users|mnt|srv|opt|tmp)/"), "an absolute path of a machine"),
    (re.compile(r"\b([01]?\d|2[0-3]):[0-5]\d(:[0-5]\d)?\s*(UTC|GMT|CET|CEST)\b"), "a clock time"),
    (re.compile(r"\b([01]?\d|2[0-3]):[0-5]\d\s*[-–]\s*([01]?\d|2[0-3]):[0-5]\d\b"), "a clock time"),
    (re.compile(r"\b(?=[0-9a-f]*[a-f])(?=[0-9a-f]*\d)[0-9a-f]{7,40}\b"), "a commit hash"),
    (re.compile(r"\bissues? \d+|\bissue #?\d+|(?<![\w&])#\d+\b", re.I), "an issue number"),
    (re.compile(r"\b(this|the) (session|VM)\b|\bworktree\b", re.I), "words about how it was developed"),
]


def commands(text):
    """(line number, command, expected exit code, long) of the runnable lines of code blocks."""
    out, inside, pending, start = [], False, "", 0
    for number, line in enumerate(text.splitlines(), 1):
        if FENCE.match(line.strip()):
            inside = not inside
            continue
        if not inside:
            continue
        stripped = line.strip()
        if pending:
            pending += " " + stripped
        else:
            if stripped.startswith("$ "):
                stripped = stripped[2:]
            if not stripped.startswith(RUNNABLE) and stripped != "ikbench":
                continue
            pending, start = stripped, number
        if pending.endswith("\\"):
            pending = pending[:-1].rstrip()
            continue
        command, _, comment = pending.partition(" # ")
        code = re.search(r"\bexit (\d+)\b", comment)
        out.append((start, command.strip(), int(code.group(1)) if code else 0,
                    "(long)" in comment or "(cluster)" in comment))
        pending = ""
    return out


def sandbox():
    box = tempfile.mkdtemp(prefix="ikb_docs_")
    for entry in os.listdir(ROOT):
        if entry in ("out", ".git"):
            continue
        os.symlink(os.path.join(ROOT, entry), os.path.join(box, entry))
    return box


def check_links(page, text, errors):
    base = os.path.dirname(page)
    for number, line in enumerate(text.splitlines(), 1):
        for target in LINK.findall(line):
            if re.match(r"[a-z]+:", target) or target.startswith("#"):
                continue
            path = target.split("#")[0]
            if path and not os.path.exists(os.path.join(base, path)):
                errors.append(f"{os.path.relpath(page, ROOT)}:{number}: link to a missing file: {target}")


def check_words(page, text, errors):
    for number, line in enumerate(text.splitlines(), 1):
        for pattern, what in FORBIDDEN:
            m = pattern.search(line)
            if m:
                errors.append(f"{os.path.relpath(page, ROOT)}:{number}: {what}: '{m.group(0)}'")


def run_commands(page, text, build_bin, long, errors, skipped):
    cmds = commands(text)
    if not cmds:
        return 0
    box = sandbox()
    env = dict(os.environ, PATH=build_bin + os.pathsep + os.environ["PATH"])
    ran = 0
    try:
        for number, command, code, is_long in cmds:
            where = f"{os.path.relpath(page, ROOT)}:{number}"
            if is_long and (not long or "(cluster)" in command):
                skipped.append(f"{where}: {command}")
                continue
            start = time.time()
            r = subprocess.run(command, shell=True, cwd=box, env=env, capture_output=True, text=True,
                               executable="/bin/bash", timeout=1800)
            ran += 1
            print(f"  {time.time() - start:6.1f} s  exit {r.returncode}  {where}: {command}")
            if r.returncode != code:
                tail = "\n      ".join((r.stdout + r.stderr).strip().splitlines()[-8:])
                errors.append(f"{where}: `{command}` exited {r.returncode}, expected {code}:\n      {tail}")
    finally:
        shutil.rmtree(box, ignore_errors=True)
    return ran


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build", "release"))
    ap.add_argument("--long", action="store_true", help="also run the commands marked # (long)")
    ap.add_argument("--page", action="append", help="only this page (relative to the repository)")
    args = ap.parse_args()
    build_bin = os.path.join(os.path.abspath(args.build_dir), "bin")
    errors, skipped, ran = [], [], 0
    for page in pages(args.page):
        with open(page, encoding="utf-8") as f:
            text = f.read()
        print(os.path.relpath(page, ROOT))
        check_links(page, text, errors)
        check_words(page, text, errors)
        ran += run_commands(page, text, build_bin, args.long, errors, skipped)
    sync = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "docs_sync.py"), "--ikbench",
                           os.path.join(build_bin, "ikbench"), "--check"], capture_output=True, text=True)
    if sync.returncode != 0:
        errors.append(sync.stdout.strip() + sync.stderr.strip())
    if skipped:
        print(f"skipped {len(skipped)} long command(s) (--long runs them):\n  " + "\n  ".join(skipped))
    for e in errors:
        print("FAIL " + e)
    print(f"{ran} command(s) run, {len(errors)} failure(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
