"""The report's sections beyond the paper (called by report.py): "Beyond the paper" (every
solver on the paper's figure-eight, the γ × μp grid, Δt) and "Renders" (the stills and videos of
DATA/renders/, copied into the report's figures)."""

import glob
import math
import os

from report_data import COL, PAPER_DR_M, UNSTABLE_M, write_atomic
from report_measures import mm, unstable

C = COL


def beyond_the_paper(doc, v, m, out):
    """Beyond the paper: the solvers table and figures 10-13 with their captions."""
    H, P, IMG, TAB = doc.h, doc.p, doc.img, doc.table
    so = v.so
    solvers, srows, timing_of = m.solvers.solvers, m.solvers.srows, m.solvers.timing_of
    cells, best, mu_spread, mu_matters = m.grid.cells, m.grid.best, m.grid.mu_spread, m.grid.mu_matters
    dser, dls_dt = m.dt.dser, m.dt.dls_dt
    H(2, "Beyond the paper")
    head = ["solver", "Δr [mm]", "peak [mm]", "KE paper H [J]", "KE true M(θ) [J]",
            "margin [deg]", "pos/vel violations", "solve ns mean / p99", "status"]
    trows = []
    for sn in solvers:
        if (sn, "paper") not in srows:
            continue
        r = srows[(sn, "paper")]
        tm = timing_of(r)
        trows.append([sn, "%.3f" % (so.get(r, C["err"], float) * 1e3),
                      "%.3f" % (so.get(r, C["peak"], float) * 1e3),
                      "%.4f" % so.get(r, C["ke"], float),
                      "%.4f" % so.get(r, C["ke_true"], float),
                      "%.2f" % math.degrees(so.get(r, C["margin"], float)),
                      "%d / %d" % (so.get(r, C["pos_viol"], int), so.get(r, C["vel_viol"], int)),
                      "%.0f / %.0f" % tm, so.get(r, C["status"])])
    P("Every solver on the figure-eight with the paper's H (duration %s s, from %s):"
      % (so.get(so.rows[0], C["duration"]) if so.rows else "?", os.path.relpath(so.path, out)))
    TAB(head, trows)
    if trows:
        tracking = [r_ for r_ in trows if float(r_[1]) < PAPER_DR_M * 1e3]
        lo = min(tracking or trows, key=lambda r_: float(r_[3]))
        lo_all = min(trows, key=lambda r_: float(r_[3]))
        acc = min(trows, key=lambda r_: float(r_[1]))
        fast = min(trows, key=lambda r_: float(r_[7].split("/")[0]))
        note = ("" if lo_all is lo else u" %s has a lower KE (%s J) but does not track (Δr %s mm)."
                % (lo_all[0], lo_all[3], lo_all[1]))
        IMG("figures/fig10_solvers.png", u"Δr (log, dots) and mean kinetic energy of every solver. "
            u"Lowest KE (paper H) among the solvers that track to Δr < 1 cm: %s, %s J; smallest "
            u"Δr: %s, %s mm.%s" % (lo[0], lo[3], acc[0], acc[1], note))
        IMG("figures/fig13_solve_time.png", "Solve time per control step (H = paper; dots: mean, "
            "red bars: p99). Fastest: %s, %s ns mean.%s" % (fast[0], fast[7].split("/")[0].strip(),
                "" if all(float(r_[7].split("/")[0]) <= float(r_[7].split("/")[1]) for r_ in trows)
                else " Where the mean lies above the p99, a few steps took far longer than the rest "
                     "(the machine was shared while the sweep ran): read the p99."))
    nbad = sum(1 for (e, st, _) in cells.values() if unstable(e, st))
    if best:
        P(u"**γ × μp grid.** Smallest Δr among stable cases: γ = %g, Δr = %s (paper's γ = 50, "
          u"μp = 25: %s). %s"
          % (best[1], mm(best[0]), mm(cells[(50.0, 25.0)][0]) if (50.0, 25.0) in cells else
             "not in the grid",
             u"μp changes Δr by at most %.2g %% within a γ row." % (100 * mu_spread) if mu_matters
             else u"Every μp column is identical (no joint enters the μp zone of eq. 10 on this "
                  u"path), so μp is not tuned by this grid; only γ is."))
    IMG("figures/fig11_gamma_mu.png", u"γ × μp grid search of Δr (qp-pdnn, %d cases, %d "
        u"diverged or with Δr > %g cm, hatched)." % (len(cells), nbad, UNSTABLE_M * 100))
    ddesc = "; ".join("%s: %s" % (i, ", ".join("Δt %g ms → %s" % (p[0] * 1e3, mm(p[1]))
                                              for p in sorted(pts))) for i, pts in sorted(dser.items()))
    IMG("figures/fig12_dt.png", u"Δt sensitivity. qp-pdnn: " + ddesc + u". dls: %s."
        % ", ".join("Δt %g ms → %s" % (p[0] * 1e3, mm(p[1])) for p in dls_dt))


def renders(doc, D, out):
    """Renders: each solver's still (copied to figures/render_<solver>.png) and its videos."""
    H, IMG = doc.h, doc.img
    renders = sorted(glob.glob(os.path.join(D, "renders", "*", "still.png")))
    if renders:
        H(2, "Renders")
        for st in renders:
            solver = os.path.basename(os.path.dirname(st))
            relp = os.path.join("figures", "render_%s.png" % solver)
            with open(st, "rb") as f:
                write_atomic(os.path.join(out, relp), f.read(), "wb")
            IMG(relp, "Off-screen render (MuJoCo, OSMesa), %s: desired path in blue, "
                "end-effector trail in green." % solver)
            for mp4 in sorted(glob.glob(os.path.join(os.path.dirname(st), "*.mp4"))):
                doc.link(os.path.relpath(mp4, out), "video: %s" % os.path.basename(mp4))
