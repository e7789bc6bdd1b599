"""The report's figures beyond the paper's Figs. 4-7 and 9 (called by report.py): Fig. 8 (Δr
against k), fig10 (every solver), fig13 (solve time), fig11 (the γ × μp grid), fig12 (Δt) and
fig14 (the lag law), each drawn from the numbers of report_measures and saved through Figures
(figure_check first, then PNG and SVG)."""

import math
import os
import types

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator  # noqa: E402

import plot_figures  # noqa: E402
import report_measures as measures  # noqa: E402
from plot_figures import color_of  # noqa: E402
from report_data import (COL, DLS, EXACT, LAG_FIT_MIN_M, PAPER_DLS_M, PAPER_DR_M, QP,  # noqa: E402
                         ROBOT_LABEL, UNSTABLE_M)
from report_measures import signed, unstable  # noqa: E402

C = COL


class Figures:
    """Where the figures go: save(fig, stem, sources, title) lays the figure out, checks and
    writes it (plot_figures.save) and closes it."""

    def __init__(self, figdir):
        plt.rcParams.update({"font.size": 10, "axes.grid": True, "grid.alpha": 0.3,
                             "svg.hashsalt": "ikbench", "legend.fontsize": 9})
        self.figdir = figdir
        self.written = []

    def save(self, fig, stem, sources, title):
        fig.tight_layout()
        plot_figures.save(fig, self.figdir, stem, self.written, sources, title)
        plt.close(fig)


def log_axis(ax, which="y"):
    """Log scale first, then labelled ticks at 1, 2, 5 × 10^n (limits are set after this)."""
    axis = ax.yaxis if which == "y" else ax.xaxis
    (ax.set_yscale if which == "y" else ax.set_xscale)("log")
    axis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    axis.set_major_formatter(FuncFormatter(lambda v, _: "%g" % v))
    axis.set_minor_locator(LogLocator(base=10, subs=(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0)))
    axis.set_minor_formatter(FuncFormatter(lambda v, _: ""))

def draw(save, v):
    """Figs. 8 and 10-14 from the inputs v (report_data.load_inputs), each sweep's numbers read
    just before its figure is drawn; returns those numbers (a report_measures result a sweep)."""
    m = types.SimpleNamespace()
    m.series = measures.k_series(v.sk)
    fig8_error_vs_k(save, v.sk, m.series)
    m.solvers = measures.solver_table(v.so, v.so_tkeys, v.so_timing)
    fig10_solvers(save, v.so, m.solvers)
    fig13_solve_time(save, v.D, m.solvers)
    m.grid = measures.gamma_mu_grid(v.gm)
    fig11_gamma_mu(save, v.gm, m.grid)
    m.dt = measures.dt_sensitivity(v.dts)
    fig12_dt(save, v.dts, m.dt)
    m.lag = measures.lag_law(v.lag)
    fig14_lag_law(save, v.lag, m.lag, v.ke)
    return m


def fig8_error_vs_k(save, sk, series):
    """Fig. 8: Δr vs k per (mode, solver), with the paper's 1 cm."""
    robot_label = ROBOT_LABEL
    fig, ax = plt.subplots(figsize=(9, 5))
    log_axis(ax)
    for (mode, solver), pts in sorted(series.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        pts.sort()
        ax.plot([p[0] for p in pts], [p[1] * 1e3 for p in pts],
                marker="o" if mode != "dynamic" else "s", markersize=4, color=color_of(solver),
                linestyle="--" if mode == "dynamic" else "-",
                label=plot_figures.label_of(solver, robot_label if mode == "dynamic" else False))
        bad = [p for p in pts if p[2] == "diverged"]
        if bad:
            ax.plot([p[0] for p in bad], [p[1] * 1e3 for p in bad], "x", color="k", markersize=9,
                    label="_diverged")
    ax.axhline(PAPER_DR_M * 1e3, color="k", linestyle=":", linewidth=1.2,
               label=u"paper: QP Δr < 1 cm at k = 0.4")
    ax.set_xlabel("k [1/s]")
    ax.set_ylabel(u"Δr = mean ‖r − r_d‖ [mm] (log)")
    ax.set_title(u"Paper Fig. 8: mean position error Δr against trajectory speed k")
    ax.legend(loc="lower right", ncol=2, fontsize=8)
    save(fig, "fig8_error_vs_k", [sk.path], "Fig. 8")


def fig10_solvers(save, so, st):
    """Solvers (H = paper and mass): dot plots of Δr and the kinetic energies."""
    solvers, Hs, sval = st.solvers, st.Hs, st.sval

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 5.2))
    log_axis(a1)
    x = np.arange(len(solvers))
    marks = {0: "o", 1: "s"}
    for hi, h in enumerate(Hs):
        off = (hi - (len(Hs) - 1) / 2) * 0.25
        a1.plot(x + off, [sval(sn, h, "err") * 1e3 for sn in solvers], marks.get(hi, "^"),
                color="k" if hi == 0 else "0.55", markersize=6, linestyle="none",
                label="H = %s" % h)
        if h != "mass":   # with H = M(θ), ½θ̇ᵀHθ̇ is the true KE drawn next
            a2.plot(x + off, [sval(sn, h, "ke") for sn in solvers], marks.get(hi, "^"),
                    color="k" if hi == 0 else "0.55", linestyle="none",
                    label=r"$\frac{1}{2}\dot\theta^T H \dot\theta$, run with H = %s" % h)
        a2.plot(x + off, [sval(sn, h, "ke_true") for sn in solvers], "D", mfc="none",
                color="k" if hi == 0 else "0.55", markersize=6, linestyle="none",
                label=r"$\frac{1}{2}\dot\theta^T M(\theta) \dot\theta$ (true), run with H = %s" % h)
    a1.axhline(PAPER_DR_M * 1e3, color="k", linestyle=":", linewidth=1.0, label="1 cm (paper's bound)")
    a1.set_ylabel(u"Δr [mm] (log)")
    a1.set_title(u"mean position error Δr per solver")
    a2.set_ylabel("mean kinetic energy [J]")
    a2.set_title("mean kinetic energy per solver")
    for a in (a1, a2):
        a.set_xticks(x)
        a.set_xticklabels(solvers, rotation=35, ha="right")
        for xi, sn in enumerate(solvers):
            a.axvspan(xi - 0.45, xi + 0.45, color=color_of(sn), alpha=0.12, linewidth=0)
        a.set_xlim(-0.6, len(solvers) - 0.4)
    a1.legend(loc="upper left", fontsize=8)
    a2.set_ylim(0, np.nanmax([sval(sn, h, k_) for sn in solvers for h in Hs
                              for k_ in ("ke", "ke_true")]) * 1.45)
    a2.legend(loc="upper left", fontsize=8)
    fig.suptitle(u"Beyond the paper: every solver on the figure-eight (black: paper H, grey: H = M(θ))")
    save(fig, "fig10_solvers", [so.path], "solvers")


def fig13_solve_time(save, D, st):
    """Solve time per step (H = paper): dot plot, log scale set before anything else."""
    solvers, srows, timing_of = st.solvers, st.srows, st.timing_of
    tpaper = [(sn, timing_of(srows[(sn, "paper")])) for sn in solvers if (sn, "paper") in srows]
    fig, ax = plt.subplots(figsize=(10, 4.8))
    log_axis(ax)
    xs = np.arange(len(tpaper))
    ax.plot(xs, [t_[1][0] for t_ in tpaper], "o", color="k", markersize=7, linestyle="none",
            label="mean")
    ax.plot(xs, [t_[1][1] for t_ in tpaper], "_", color="#d62728", markersize=18, mew=2,
            linestyle="none", label="p99")
    for xi, (_, (m_, p99)) in zip(xs, tpaper):
        ax.annotate("%.0f" % m_, (xi, m_), textcoords="offset points", xytext=(9, -3), fontsize=8)
    vals = [v for _, tv in tpaper for v in tv if math.isfinite(v) and v > 0]
    if vals:
        ax.set_ylim(min(vals) / 2, max(vals) * 2)
    ax.set_xticks(xs)
    ax.set_xticklabels([t_[0] for t_ in tpaper], rotation=35, ha="right")
    ax.set_xlim(-0.6, len(tpaper) - 0.4)
    ax.set_ylabel("solve time per control step [ns] (log)")
    ax.set_title("Beyond the paper: solver time per step (H = paper, wall clock, from the sweep)")
    ax.legend(loc="upper left")
    save(fig, "fig13_solve_time", [os.path.join(D, "solvers", "sweep_timing.csv")], "solve time")


def fig11_gamma_mu(save, gm, grid):
    """The γ × μp heatmap of Δr, unstable cells hatched, the best case (or row) framed."""
    cells, gammas, mus, Z, best, mu_matters = (grid.cells, grid.gammas, grid.mus, grid.Z, grid.best,
                                               grid.mu_matters)
    fig, ax = plt.subplots(figsize=(1.6 + 1.3 * len(mus), 1.6 + 0.7 * len(gammas)))
    Zc = np.where(np.isfinite(Z), np.clip(Z, 1e-3, None), np.nan)
    im = ax.imshow(np.log10(Zc), cmap="viridis_r", aspect="auto", origin="lower")
    cb = fig.colorbar(im, ax=ax)
    cb.set_label(u"log10 Δr [mm]")
    for (g, m_), (e, st, _) in cells.items():
        gi, mi = gammas.index(g), mus.index(m_)
        txt = "%.2f" % (e * 1e3) if math.isfinite(e) else "nan"
        if unstable(e, st):
            txt = ("diverged" if st == "diverged" else
                   "%s, Δr > %g cm\n%s" % (st, UNSTABLE_M * 100, txt))  # the status as the data has it
            ax.add_patch(plt.Rectangle((mi - 0.5, gi - 0.5), 1, 1, fill=False, hatch="xx",
                                       edgecolor="red", linewidth=0))
        ax.text(mi, gi, txt, ha="center", va="center", fontsize=8, color="k",
                bbox=dict(boxstyle="round,pad=0.2", fc="w", ec="none", alpha=0.85))
    if best:
        if mu_matters:
            ax.add_patch(plt.Rectangle((mus.index(best[2]) - 0.5, gammas.index(best[1]) - 0.5), 1, 1,
                                       fill=False, edgecolor="red", linewidth=2.5))
        else:   # a tie across μp: the whole row
            ax.add_patch(plt.Rectangle((-0.5, gammas.index(best[1]) - 0.5), len(mus), 1,
                                       fill=False, edgecolor="red", linewidth=2.5))
    ax.set_xticks(range(len(mus)))
    ax.set_xticklabels(["%g" % m_ for m_ in mus])
    ax.set_yticks(range(len(gammas)))
    ax.set_yticklabels(["%g" % g for g in gammas])
    ax.grid(False)
    ax.set_xlabel(u"μp [1/s]")
    ax.set_ylabel(u"γ [1/s]")
    ax.set_title(u"γ × μp grid search, qp-pdnn: Δr [mm]\n(hatched: diverged or Δr > %g cm; red: "
                 u"best%s)" % (UNSTABLE_M * 100, "" if not best else
                               (u" γ = %g, μp = %g" % (best[1], best[2]) if mu_matters else
                                u" γ = %g; every μp column identical" % best[1])), fontsize=9)
    save(fig, "fig11_gamma_mu", [gm.path], "gamma x mu_p")


def fig12_dt(save, dts, dt):
    """Δt sensitivity: qp-pdnn Euler/RK4 (linear axis) and DLS with its linear fit."""
    dser, dls_dt, dls_slope, dls_icpt = dt.dser, dt.dls_dt, dt.dls_slope, dt.dls_icpt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.8))
    styles = {"euler": ("-", "o", color_of(QP)), "rk4": ("--", "s", "#ff9896")}
    for integ, pts in sorted(dser.items()):
        pts.sort()
        ls, mk, colr = styles.get(integ, (":", "^", "0.4"))
        a1.plot([p[0] * 1e3 for p in pts], [p[1] * 1e3 for p in pts], linestyle=ls, marker=mk,
                color=colr, label="qp-pdnn, %s" % integ)
    a1.set_ylim(0, a1.get_ylim()[1] * 1.15)
    a1.set_xlabel(u"Δt [ms]")
    a1.set_ylabel(u"Δr [mm]")
    a1.set_title(u"qp-pdnn (γ = 50, one step): Δr barely moves with Δt")
    a1.legend(loc="lower right")
    if dls_dt:
        xd = np.array([p[0] for p in dls_dt])
        a2.plot(xd * 1e3, [p[1] * 1e3 for p in dls_dt], "o", color=color_of(DLS), label="dls")
        xf = np.linspace(0, xd.max() * 1.05, 50)
        a2.plot(xf * 1e3, (dls_slope * xf + dls_icpt) * 1e3, "-", color=color_of(DLS), alpha=0.6,
                label=u"fit: %.3f mm per ms · Δt %s mm" % (dls_slope, signed(dls_icpt * 1e3)))
        a2.axhline(PAPER_DLS_M * 1e3, color="k", linestyle=":", label=u"paper: DLS ≈ 1 mm")
    a2.set_xlim(left=0)
    a2.set_ylim(bottom=0)
    a2.set_xlabel(u"Δt [ms]")
    a2.set_ylabel(u"Δr [mm]")
    a2.set_title(u"dls: Δr grows linearly with Δt (Euler of eq. 32)")
    a2.legend(loc="upper left")
    fig.suptitle(u"Beyond the paper: Δt sensitivity (same sweep, scenario otherwise the paper's)")
    save(fig, "fig12_dt", [dts.path], "dt")


def fig14_lag_law(save, lag, law, ke):
    """Why 18.6 mm: the lag law Δr ≈ c / (γ · steps) over the lag sweep, with qp-exact's floor."""
    lag_pts, c_law = law.pts, law.c
    fig, ax = plt.subplots(figsize=(8.5, 5))
    log_axis(ax)
    log_axis(ax, "x")
    for si, n_ in enumerate(sorted({p[1] for p in lag_pts})):
        pts = sorted((p[0] * p[1], p[2]) for p in lag_pts if p[1] == n_)
        # open markers of decreasing size: cases with the same γ·steps stay visible
        ax.plot([p[0] for p in pts], [p[1] * 1e3 for p in pts], "osD^v"[si % 5], mfc="none",
                mew=1.5, markersize=11 - 2 * (si % 4),
                label=u"%g step%s per control step" % (n_, "" if n_ == 1 else "s"))
    gx = np.array(sorted({p[0] * p[1] for p in lag_pts}))
    ax.plot(gx, c_law / gx * 1e3, "-", color="k", linewidth=1.0,
            label=u"Δr = c/(γ·steps), c = %.3f m/s (fit on Δr ≥ %g mm)" % (c_law, LAG_FIT_MIN_M * 1e3))
    S_ = ke["summary"].get(C["err"], float("nan")) * 1e3
    ax.axhline(S_, color=color_of(EXACT),
               linestyle="--", linewidth=1.0, label=u"qp-exact (no lag): %.2f mm" % S_)
    ax.axhline(PAPER_DR_M * 1e3, color="k", linestyle=":", linewidth=1.0, label=u"paper: 1 cm")
    ax.set_xlabel(u"γ · steps per control step [1/s] (log)")
    ax.set_ylabel(u"Δr [mm] (log)")
    ax.set_title(u"Why 18.6 mm: Δr is inversely proportional to the network's effective gain\n"
                 u"(lag sweep: γ = %s 1/s at each number of steps)"
                 % ", ".join("%g" % g for g in sorted({p[0] for p in lag_pts})), fontsize=10)
    ax.legend(loc="lower left", fontsize=8)
    save(fig, "fig14_lag_law", [lag.path], "lag law")
