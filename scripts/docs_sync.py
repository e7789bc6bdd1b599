#!/usr/bin/env python3
"""Fills the generated blocks of README.md and docs/*.md from the files that own their numbers.

A block is the text between two comment lines:

    <!-- generated: report "HEADING" table -->   the first table under ## HEADING of reports/report.md
    <!-- generated: report "HEADING" section --> all of that section (figure links made relative)
    <!-- generated: report "HEADING" intro -->   its text up to its first subheading
    <!-- generated: solvers -->                  the solver catalog of `ikbench list --json`
    <!-- generated: position-solvers -->         the position solvers of `ikbench list --json`
    <!-- generated: robots -->                   the robot folders of `ikbench list --json`
    <!-- generated: metrics -->                  the metrics of `ikbench list --json`
    <!-- end generated -->

so that a number in the docs is the number of the committed reference report or of the code,
never a copy typed by hand. `--check` rewrites nothing and exits 1 naming every block that
differs (tests/docs_test.py); without it the files are rewritten in place (scripts/
reference_report.sh runs it after regenerating reports/).

    /usr/bin/python3 scripts/docs_sync.py --ikbench build/release/bin/ikbench [--check]
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BLOCK = re.compile(r"(<!-- generated: (?P<what>[^>]*?) -->\n)(?P<body>.*?)(<!-- end generated -->)", re.S)


def report_heading(heading):
    """The lines of reports/report.md and the index of its `## heading` (or ###)."""
    with open(os.path.join(ROOT, "reports", "report.md"), encoding="utf-8") as f:
        lines = f.read().splitlines()
    for i, line in enumerate(lines):
        if re.fullmatch(r"#{2,3} " + re.escape(heading), line):
            return lines, i
    raise SystemExit(f"docs_sync: reports/report.md has no heading '{heading}'")


def report_table(heading):
    """The first Markdown table under that heading."""
    lines, start = report_heading(heading)
    table = []
    for line in lines[start + 1:]:
        if line.startswith("#"):
            break
        if line.startswith("|"):
            table.append(line)
        elif table:
            break
    if not table:
        raise SystemExit(f"docs_sync: no table under '{heading}' in reports/report.md")
    return "\n".join(table) + "\n"


def report_section(heading, whole, up):
    """The text under `## heading` of reports/report.md: up to the next heading of its level or
    higher (whole) or of any level (intro); figure links made relative to the page."""
    lines, start = report_heading(heading)
    level = len(lines[start]) - len(lines[start].lstrip("#"))
    body = []
    for line in lines[start + 1:]:
        m = re.match(r"(#+) ", line)
        if m and (not whole or len(m.group(1)) <= level):
            break
        body.append(line)
    text = "\n".join(body).strip("\n") + "\n"
    return text.replace("](figures/", f"]({up}reports/figures/")


def cell(text):
    return text.replace("|", "\\|")


def params_text(params):
    """A solver's parameters as "`key` = default unit, ..." ("required" where there is no default)."""
    return ", ".join(f"`{p['key']}` = {p['default'] or 'required'}" + (f" {p['unit']}" if p["unit"] else "")
                     for p in params) or "none"


def solvers_table(catalog):
    rows = ["| solver | bounds ξ± | task | what it is | parameters (`solver_params.<section>`) |",
            "|---|---|---|---|---|"]
    for s in catalog["solvers"]:
        params = params_text(s["params"])
        bounds = "honoured" if s["takes_bounds"] else "clamped after"
        qp = ", solves the QP" if s["solves_qp"] else ""
        rows.append(f"| `{s['name']}` | {bounds} | {s['task']}{qp} | {cell(s['description'])} | "
                    f"{s['section']}: {cell(params)} |")
    return "\n".join(rows) + "\n"


def position_table(catalog):
    rows = ["| solver | what it is | parameters |", "|---|---|---|"]
    for s in catalog["position_solvers"]:
        params = params_text(s["params"])
        rows.append(f"| `{s['name']}` | {cell(s['description'])} | {s['section']}: {cell(params)} |")
    return "\n".join(rows) + "\n"


def robots_table(catalog):
    rows = ["| name | robot | folder |", "|---|---|---|"]
    for r in catalog["robots"]:
        rows.append(f"| `{r['name']}` | {r['title']} | [{r['folder']}/]({{up}}{r['folder']}/) |")
    return "\n".join(rows) + "\n"


def metrics_table(catalog):
    rows = ["| key | unit | runs | what it is |", "|---|---|---|---|"]
    for m in catalog["metrics"]:
        where = "pose reaching" if m["scope"] == "pose_reaching" else "tracking"
        if m["machine_dependent"]:
            where += ", timing"
        rows.append(f"| `{m['key']}` | {m['unit']} | {where} | {cell(m['description'])} |")
    return "\n".join(rows) + "\n"


def render(what, catalog, page):
    up = os.path.relpath(ROOT, os.path.dirname(page))
    up = "" if up == "." else up + "/"
    m = re.fullmatch(r'report "(.+)" (table|section|intro)', what)
    if m:
        if m.group(2) == "table":
            return report_table(m.group(1))
        return report_section(m.group(1), m.group(2) == "section", up)
    makers = {"metrics": metrics_table, "solvers": solvers_table, "position-solvers": position_table, "robots": robots_table}
    if what not in makers:
        raise SystemExit(f"docs_sync: {os.path.relpath(page, ROOT)}: unknown block '{what}'")
    return makers[what](catalog).replace("{up}", up)


def pages(only=None):
    """README.md and docs/*.md (or those of them named, relative to the repository, in only)."""
    every = [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))
    return [p for p in every if not only or os.path.relpath(p, ROOT) in only]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ikbench", required=True)
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    out = subprocess.run([args.ikbench, "list", "--json"], check=True, capture_output=True, text=True).stdout
    catalog = json.loads(out)
    stale = []
    for page in pages():
        with open(page, encoding="utf-8") as f:
            text = f.read()

        def fill(m):
            body = render(m.group("what"), catalog, page)
            if body != m.group("body"):
                stale.append(f"{os.path.relpath(page, ROOT)}: block '{m.group('what')}'")
            return m.group(1) + body + m.group(4)

        new = BLOCK.sub(fill, text)
        if new != text and not args.check:
            with open(page, "w", encoding="utf-8") as f:
                f.write(new)
    if args.check and stale:
        print("docs_sync: out of date (run /usr/bin/python3 scripts/docs_sync.py --ikbench "
              "build/release/bin/ikbench):\n  " + "\n  ".join(stale))
        return 1
    print(f"docs_sync: {'checked' if args.check else 'wrote'} {len(pages())} pages"
          + ("" if args.check else f", {len(stale)} block(s) updated"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
