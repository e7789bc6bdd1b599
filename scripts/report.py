#!/usr/bin/python3
"""The ikbench report: figures, report.md and report.html from the data `ikbench report` wrote.

    report.py --data DATA --out OUT

DATA holds kinematic/, dynamic/, limit/ (ikbench run folders), the sweep folders manifest.json
lists (sweep.csv, sweep_timing.csv), the singular paths' traces <path>/<robot>/<solver>/,
renders/<solver>/still.png (+ *.mp4), robots.json and manifest.json. Writes OUT/figures/*.{png,svg}
(Figs. 4-9 of the paper via plot_figures.py, and fig10-18 beyond it), OUT/report.md and
OUT/report.html. Every number in the text is read
from DATA here. Every file is written under a temporary name and renamed. A missing file or
column prints one line naming the file on stderr and exits with status 2.

main() reads DATA (report_data.py), has plot_figures.py draw the paper's figures, then report()
draws the others (report_figures.py, from the numbers of report_measures.py) and writes the
sections in order: report_findings.py, report_paper.py, report_beyond.py, report_robots.py;
report_document.py renders them as report.md and report.html.

Runs with Debian's python3 (numpy, matplotlib 3.6).
"""

import argparse
import glob
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_figures  # noqa: E402
from plot_figures import InputError  # noqa: E402
from report_data import ROBOT_LABEL, Sweep, load_inputs, load_timing  # noqa: E402
from report_document import Document  # noqa: E402


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--limits-deg", default="170,120,170,120,170,120,170")
    args = ap.parse_args(argv)
    t0 = time.time()
    D = args.data
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # the source tree
    limits = [float(v) for v in args.limits_deg.split(",")]
    if not os.path.isdir(D):
        print("%s: no such data folder" % D, file=sys.stderr)
        return 2
    try:
        v = load_inputs(D, root)
    except InputError as e:
        print(str(e), file=sys.stderr)
        return 2

    out = args.out
    figdir = os.path.join(out, "figures")
    os.makedirs(figdir, exist_ok=True)
    # Figs. 4-7 and 9 of the paper.
    rc = plot_figures.main(["--kinematic", os.path.join(D, "kinematic"),
                            "--dynamic", os.path.join(D, "dynamic"),
                            "--limit", os.path.join(D, "limit"),
                            "--robot-label", ROBOT_LABEL,
                            "--out", figdir, "--limits-deg", args.limits_deg])
    if rc != 0:
        return rc

    doc = report(v, out, figdir, limits)
    doc.write_markdown(out)
    doc.write_html(out, time.time() - t0)
    print("report: %s/report.md, report.html, %d figures in %.1f s"
          % (out, len(glob.glob(os.path.join(figdir, "fig*.png"))), time.time() - t0))
    return 0


def report(v, out, figdir, limits):
    """Draws the figures beyond plot_figures' into figdir and returns the report's Document, its
    sections in order (the modules that draw or write them are imported here, after
    plot_figures.main has chosen matplotlib's backend)."""
    import report_beyond
    import report_figures
    import report_findings
    import report_measures
    import report_paper
    figures = report_figures.Figures(figdir)
    m = report_figures.draw(figures.save, v)
    f = report_findings.claims(v, m, limits)
    report_measures.add_why_numbers(m, v)
    doc = Document()
    doc.h(1, "ikbench report: minimum-kinetic-energy IK (QP/PDNN) vs DLS on the KUKA LWR")
    doc.p("Every number below is read from the CSV/JSON files the report's own runs and sweeps wrote "
          "to `%s/` (how it was produced, and its timings: appendix)." % os.path.relpath(v.D, out))
    report_findings.section(doc, f, m)
    report_paper.settings(doc, v, limits)
    report_paper.why_not_1cm(doc, v, m)
    report_paper.paper_figures(doc, v, m, f)
    report_beyond.beyond_the_paper(doc, v, m, out)
    import report_robots  # "Every solver on every robot", "Robust to singularities?"
    report_robots.sections(v.D, out, Sweep, load_timing, figures.save, report_figures.plt,
                           report_figures.np, doc.h, doc.p, doc.img, doc.table)
    report_beyond.renders(doc, v.D, out)
    appendix(doc, v.manifest)
    return doc


def appendix(doc, manifest):
    """Appendix: how this report was produced (the manifest's command, files, plug-ins, timings)."""
    H, P, TAB = doc.h, doc.p, doc.table
    H(2, "Appendix: how this report was produced")
    P("`ikbench %s` (version %s, %s jobs, video %s). Scenarios and sweeps, relative to the "
      "repository:" % ("report", manifest.get("ikbench_version", "?"), manifest.get("jobs", "?"),
                       "on" if manifest.get("video") else "off"))
    TAB(["role", "file"], [[k_, v_] for grp in ("scenarios", "sweeps")
                           for k_, v_ in sorted(manifest.get(grp, {}).items())])
    plugins = manifest.get("plugin_solvers")
    if isinstance(plugins, dict) and plugins:
        P("Plug-in solvers (`--plugin`), with the file and the FNV-1a hash of its bytes:")
        TAB(["solver", "plug-in"], [[k_, str(v_)] for k_, v_ in sorted(plugins.items())])
    tim = manifest.get("timings_s")
    if isinstance(tim, dict) and tim:
        TAB(["step", "wall time [s]"], [[str(k_), "%.2f" % v_ if isinstance(v_, (int, float))
                                         else str(v_)] for k_, v_ in tim.items()])


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except InputError as e:
        print(str(e), file=sys.stderr)
        sys.exit(2)
