"""The report's numbers (called by report.py): what its figures draw and its text states, derived
from the runs and sweeps report_data.load_inputs read: the measures of one run (limit_behaviour,
stat), the lag law's fit, one function a sweep (k_series, solver_table, gamma_mu_grid,
dt_sensitivity, lag_law, and for "Why 18.6 mm" add_why_numbers: paper_params, steps_dt_grid,
peak_ratios), and the text helpers the sections share (signed, mm, ratio_verdict)."""

import math
import types

import numpy as np

import plot_figures
from report_data import (COL, DLS, LAG_FIT_MIN_M, PAPER_DLS_M, PAPER_DR_M, PAPER_PEAK_M, QP,
                         UNSTABLE_M, rows_of)

C = COL


def limit_behaviour(run, limits_deg):
    """plot_figures.limit_approach (the joint, the step it reaches its closest approach, the
    braking time) plus max |θ̈| (second difference of θ) within ±1.5 s of that step: large for
    a joint stopped by a clamp, small for a smooth avoidance."""
    lb = plot_figures.limit_approach(run, limits_deg)
    t = run["cols"]["t"]
    dt = float(run["summary"]["dt"])
    w = np.nonzero(np.abs(t - lb["t"]) <= 1.5)[0]
    qa = np.degrees(run["q"][w, lb["joint"] - 1])
    acc = np.abs(np.diff(qa, 2)) / dt ** 2 if len(qa) > 2 else np.array([0.0])
    lb["max_acc"] = float(acc.max())
    return lb


def signed(v, fmt="%.3f"):
    """'+ 1.000' / '− 1.000': a signed term of a sum, with a real minus sign."""
    return (u"− " if v < 0 else "+ ") + fmt % abs(v)


def mm(v):
    return "%.2f mm" % (v * 1e3)


def ratio_verdict(measured, paper, rule_text, yes):
    """'yes'/'no' with the measured/paper ratio and the rule beside it."""
    r = measured / paper if paper else float("nan")
    return "%s: measured/paper = %.2f (%s)" % ("yes" if yes(r) else "no", r, rule_text)


def fit_lag_law(points):
    """points: (γ, steps, Δr m). Returns (c [m/s] = geometric mean of Δr·γ·steps over the cases
    with Δr ≥ LAG_FIT_MIN_M, log-log slope of Δr against γ·steps over those cases, their number,
    the spread of Δr·γ·steps (min, max))."""
    sel = [(g * n, e) for g, n, e in points if e >= LAG_FIT_MIN_M]
    if len(sel) < 2:
        return float("nan"), float("nan"), len(sel), (float("nan"), float("nan"))
    x = np.log([p[0] for p in sel])
    y = np.log([p[1] for p in sel])
    slope = float(np.polyfit(x, y, 1)[0])
    prods = np.array([p[0] * p[1] for p in sel])
    return float(np.exp(np.mean(np.log(prods)))), slope, len(sel), (float(prods.min()), float(prods.max()))



def stat(run, key):
    """A run's summary value of COL's role key (NaN where the summary has none)."""
    return run["summary"].get(C[key], float("nan"))


def unstable(e, st):
    """A γ × μp case that diverged or lost the path (Δr above UNSTABLE_M)."""
    return st == "diverged" or not math.isfinite(e) or e > UNSTABLE_M


def k_series(sk):
    """The k sweep: {(mode, solver): [(k, Δr, status), ...]} (mode "kinematic" if unswept)."""
    series = {}
    for r in sk.rows:
        mode = sk.get(r, C["mode"]) if sk.has(C["mode"]) else "kinematic"
        series.setdefault((mode, sk.get(r, C["solver"])), []).append(
            (sk.get(r, C["k"], float), sk.get(r, C["err"], float), sk.get(r, C["status"])))
    return series


def solver_table(so, so_tkeys, so_timing):
    """The solvers sweep: its solvers in order, their rows by (solver, H), the H values (paper
    first), and timing_of(row) (mean, p99 ns) and sval(solver, H, role) to read them."""
    solvers, srows = [], {}
    for r in so.rows:
        sname, h = so.get(r, C["solver"]), so.get(r, C["H"])
        if sname not in solvers:
            solvers.append(sname)
        srows[(sname, h)] = r
    Hs = sorted({h for (_, h) in srows}, key=lambda h: (h != "paper", h))

    def timing_of(row):
        key = tuple(row[so.col(k)] if so.has(k) else "" for k in so_tkeys)
        key2 = tuple(row[i] for i in range(len(so.swept)))
        return so_timing.get(key) or so_timing.get(key2) or (float("nan"), float("nan"))

    def sval(sname, h, key):
        return so.get(srows[(sname, h)], C[key], float) if (sname, h) in srows else np.nan

    return types.SimpleNamespace(solvers=solvers, srows=srows, Hs=Hs, timing_of=timing_of, sval=sval)


def gamma_mu_grid(gm):
    """The γ × μp sweep (qp-pdnn): cells {(γ, μp): (Δr, status, peak)}, the sorted γ and μp,
    Z (Δr in mm, NaN where unstable), the best stable case (Δr, γ, μp) or None, and the largest
    relative spread of Δr across μp within a γ row (mu_matters: above 1e-6)."""
    cells = {}
    for r in rows_of(gm, QP):
        cells[(gm.get(r, C["gamma"], float), gm.get(r, C["mu_p"], float))] = (
            gm.get(r, C["err"], float), gm.get(r, C["status"]), gm.get(r, C["peak"], float))
    gammas = sorted({g for g, _ in cells})
    mus = sorted({m_ for _, m_ in cells})
    Z = np.full((len(gammas), len(mus)), np.nan)
    for (g, m_), (e, st, _) in cells.items():
        Z[gammas.index(g), mus.index(m_)] = e * 1e3
    ok = [(e, g, m_) for (g, m_), (e, st, _) in cells.items() if not unstable(e, st)]
    best = min(ok) if ok else None
    for (g, m_), (e, st, _) in cells.items():
        if unstable(e, st):
            Z[gammas.index(g), mus.index(m_)] = np.nan   # drawn blank and hatched
    # does μp matter? per stable γ row, the largest relative spread of Δr across μp
    mu_spread = 0.0
    for gi in range(len(gammas)):
        row = [v for v in Z[gi] if math.isfinite(v)]
        if len(row) > 1 and min(row) > 0:
            mu_spread = max(mu_spread, (max(row) - min(row)) / min(row))
    return types.SimpleNamespace(cells=cells, gammas=gammas, mus=mus, Z=Z, best=best,
                                 mu_spread=mu_spread, mu_matters=mu_spread > 1e-6)


def dt_sensitivity(dts):
    """The Δt sweep: qp-pdnn's {integrator: [(Δt, Δr, status), ...]}, DLS's sorted (Δt, Δr), the
    line fitted to DLS's (slope, intercept) and the Δt at which that line gives the paper's 1 mm."""
    dser = {}
    for r in rows_of(dts, QP):
        dser.setdefault(dts.get(r, C["integrator"]), []).append(
            (dts.get(r, C["dt"], float), dts.get(r, C["err"], float), dts.get(r, C["status"])))
    dls_dt = sorted({(dts.get(r, C["dt"], float), dts.get(r, C["err"], float))
                     for r in rows_of(dts, DLS)})
    if len(dls_dt) >= 2:
        dls_slope, dls_icpt = np.polyfit([p[0] for p in dls_dt], [p[1] for p in dls_dt], 1)
    else:
        dls_slope = dls_icpt = float("nan")
    dt_1mm = (PAPER_DLS_M - dls_icpt) / dls_slope if dls_slope > 0 else float("nan")
    return types.SimpleNamespace(dser=dser, dls_dt=dls_dt, dls_slope=dls_slope, dls_icpt=dls_icpt,
                                 dt_1mm=dt_1mm)


def lag_law(lag):
    """The lag sweep: its cases (γ, steps, Δr, peak, status) and the law fitted to the stable ones
    (fit_lag_law: c, slope, number of cases, spread)."""
    pts = [(lag.get(r, C["gamma"], float), lag.get(r, C["iterations"], float),
            lag.get(r, C["err"], float), lag.get(r, C["peak"], float), lag.get(r, C["status"]))
           for r in lag.rows]
    c, slope, n, spread = fit_lag_law([(g, n_, e) for g, n_, e, _, st in pts if st != "diverged"])
    return types.SimpleNamespace(pts=pts, c=c, slope=slope, n=n, spread=spread)


def paper_params(scen):
    """The scenario's (γ, μp, network steps per control step) of qp-pdnn."""
    return (float(scen.get("solver_params", {}).get(QP, {}).get("gamma", float("nan"))),
            float(scen.get("mu_p", float("nan"))),
            float(scen.get("solver_params", {}).get(QP, {}).get("iterations", 1)))


def steps_dt_grid(sdt):
    """The steps × Δt sweep: cells {(steps, Δt): (Δr, peak)}, the sorted steps and Δt."""
    sd_cells = {}
    for r in sdt.rows:
        sd_cells[(sdt.get(r, C["iterations"], float), sdt.get(r, C["dt"], float))] = (
            sdt.get(r, C["err"], float), sdt.get(r, C["peak"], float))
    return sd_cells, sorted({k_[0] for k_ in sd_cells}), sorted({k_[1] for k_ in sd_cells})


def peak_ratios(v):
    """peak / Δr of every qp-pdnn case of the report's sweeps (diverged and Δr above UNSTABLE_M
    excluded): lag, steps_dt, posture, γ × μp, Δt, and the kinematic Δr vs k."""
    sk, gm, dts = v.sk, v.gm, v.dts
    ratios = []
    for sw, rows in ((v.lag, v.lag.rows), (v.sdt, v.sdt.rows), (v.pos, v.pos.rows), (gm, rows_of(gm, QP)),
                     (dts, rows_of(dts, QP)),
                     (sk, [r for r in rows_of(sk, QP) if not sk.has(C["mode"])
                           or sk.get(r, C["mode"]) == "kinematic"])):
        for r in rows:
            e, p_ = sw.get(r, C["err"], float), sw.get(r, C["peak"], float)
            if sw.get(r, C["status"]) != "diverged" and e > 0 and e <= UNSTABLE_M:
                ratios.append(p_ / e)
    return ratios


def add_why_numbers(m, v):
    """Adds to m the numbers of "Why 18.6 mm": params (paper_params), sd (steps_dt_grid), ratios
    (peak_ratios) and need, the peak/Δr that the paper's "peak ≈ 4 cm, Δr < 1 cm" needs."""
    m.params = paper_params(v.scen)
    m.sd = steps_dt_grid(v.sdt)
    m.ratios = peak_ratios(v)
    m.need = PAPER_PEAK_M / PAPER_DR_M
