"""The report's sections on the paper's own setting and figures (called by report.py):
"Settings" (every setting with its source), "Why 18.6 mm and not < 1 cm" (the lag law and the
sweeps that rule the other causes out) and "The paper's figures" (Figs. 4-9 with the numbers
they show)."""

import math
import os

import numpy as np

import plot_figures
from report_data import COL, DLS, LAG_FIT_MIN_M, PAPER_DR_M, PAPER_PEAK_M, QP
from report_measures import mm, signed
from report_measures import stat as S

C = COL


def settings(doc, v, limits):
    """Settings: each scenario setting, its value, and whether the paper gives it."""
    H, TAB = doc.h, doc.table
    scen, scen_robot, scen_files, kq = v.scen, v.scen_robot, v.scen_files, v.kq
    H(2, "Settings")
    sp = scen.get("solver_params", {})
    tr = scen.get("trajectory", {})
    t0_row = kq["cols"]
    i0 = int(np.argmin(np.abs(t0_row["t"])))
    start = np.array([t0_row["x"][0], t0_row["y"][0], t0_row["z"][0]])
    rd0 = np.array([t0_row["xd"][i0], t0_row["yd"][i0], t0_row["zd"][i0]])
    dyn_s = scen_robot.get("dynamic", {})
    settings = [
        (u"Δt", "%g ms" % (float(scen.get("dt")) * 1e3), "chosen here",
         "not stated; 1 ms is the KUKA FRI rate"),
        ("trajectory (eq. 29)", "A = %s m, C = %s m, D = %s m, k = %s 1/s, T = %s s"
         % (tr.get("A"), tr.get("C"), tr.get("D"), tr.get("k"), scen.get("duration")), "paper", ""),
        ("initial posture", "[%s] rad, flange %.1f mm from r_d(0)"
         % (", ".join("%g" % v for v in scen.get("initial_posture", [])),
            np.linalg.norm(start - rd0) * 1e3), "chosen here",
         "not stated; elbow bent, near r_d(0)"),
        ("approach", "%g s at constant velocity to r_d(0), before t = 0"
         % float(scen.get("approach", {}).get("duration", 0)), "chosen here",
         "not stated; the error at t = 0 starts small"),
        ("g (eq. 30)", "%s 1/s" % scen.get("tracking_gain"), "paper", ""),
        (u"γ (eq. 17), network steps", "%s 1/s, %s Euler step per control step"
         % (sp.get(QP, {}).get("gamma"), sp.get(QP, {}).get("iterations")), "paper", ""),
        (u"μp (eq. 10)", "%s 1/s" % scen.get("mu_p"), "paper", ""),
        ("H (eq. 5)", "diag(%s)" % ", ".join("%g" % v for v in scen.get("H", [])), "paper", ""),
        ("joint limits", u"±%s°" % ", ±".join("%g" % v for v in limits), "paper (the robot's)",
         "KUKA LWR 4+ data, models/kuka_lwr/README.md"),
        (u"DLS λ, threshold", "%s, %s" % (sp.get(DLS, {}).get("lambda"), sp.get(DLS, {}).get("threshold")),
         "chosen here", "not stated; a common DLS setting"),
        ("robot (dynamic mode)", "%s (model %s), %s FRI cycle delay, noise %g rad"
         % (scen_files.get("dynamic", "?"), os.path.basename(str(scen_robot.get("model", "?"))), dyn_s.get("delay_steps", 0), float(dyn_s.get("noise_std", 0))),
         "chosen here", "the LWR's joint-impedance law as published; stiffness, damping and noise "
         "are estimates (the scene's header)"),
    ]
    TAB(["setting", "value", "source", "why"], [list(r_) for r_ in settings])


def why_not_1cm(doc, v, m):
    """Why 18.6 mm and not < 1 cm: the lag law, steps × Δt, the posture, peak/Δr, DLS and Δt."""
    H, P, IMG, TAB = doc.h, doc.p, doc.img, doc.table
    ke, kd, pos, dr = v.ke, v.kd, v.pos, S(v.kq, "err")
    lag_pts, c_law, slope_law, n_law, spread_law = m.lag.pts, m.lag.c, m.lag.slope, m.lag.n, m.lag.spread
    gam, _, n_it = m.params
    sd_cells, sd_steps, sd_dts = m.sd
    ratios, need = m.ratios, m.need
    dser, dls_dt, dls_slope, dls_icpt, dt_1mm = m.dt.dser, m.dt.dls_dt, m.dt.dls_slope, m.dt.dls_icpt, m.dt.dt_1mm
    H(2, "Why 18.6 mm and not < 1 cm")
    P(u"**The lag law.** The network integrates eq. 17 with one Euler step of Δt per control step, "
      u"so its output trails the QP's solution by a time of order 1/(γ · steps) while the target "
      u"moves. The lag sweep (%d cases: γ ∈ {%s} × steps ∈ {%s}) gives Δr · γ · steps = c with "
      u"c = %.3f m/s (geometric mean over the %d cases with Δr ≥ %g mm; they span %.3f-%.3f m/s; "
      u"log-log slope of Δr against γ·steps %.3f, the law says −1). The paper's γ = %g with %g step: "
      u"c/(γ·steps) = %s; measured %s. Below ≈ %g mm the lag meets the floor of the exact QP "
      u"(qp-exact, no network: %s)."
      % (len(lag_pts), ", ".join("%g" % g for g in sorted({p[0] for p in lag_pts})),
         ", ".join("%g" % n_ for n_ in sorted({p[1] for p in lag_pts})), c_law, n_law,
         LAG_FIT_MIN_M * 1e3, spread_law[0], spread_law[1], slope_law, gam, n_it,
         mm(c_law / (gam * n_it)), mm(dr), LAG_FIT_MIN_M * 1e3, mm(S(ke, "err"))))
    P(u"To reach the paper's 1 cm the law needs γ · steps ≥ c / 1 cm = %.0f 1/s, i.e. about %.1f× "
      u"the paper's %g." % (c_law / PAPER_DR_M, c_law / PAPER_DR_M / (gam * n_it), gam * n_it))
    IMG("figures/fig14_lag_law.png", u"Δr against γ · steps (lag sweep) with the fitted law "
        u"c/(γ·steps), c = %.3f m/s." % c_law)
    P(u"**Steps × Δt** (γ = %g, Δr in mm; steps_dt sweep): more network steps per control step "
      u"divide Δr, a shorter or longer Δt hardly moves it." % gam)
    TAB(["steps \\ Δt"] + ["%g ms" % (d_ * 1e3) for d_ in sd_dts],
        [["%g" % n_] + ["%.2f" % (sd_cells[(n_, d_)][0] * 1e3) if (n_, d_) in sd_cells else "-"
                        for d_ in sd_dts] for n_ in sd_steps])
    pos_err = [pos.get(r, C["err"], float) for r in pos.rows if pos.get(r, C["status"]) != "diverged"]
    if pos_err:
        P(u"**Not the initial posture** (chosen here): over the %d postures of the posture sweep "
          u"(the chosen one and each joint moved from it, the 2 s approach to r_d(0) from each) Δr "
          u"lies within %s-%s (chosen posture: %s)."
          % (len(pos_err), mm(min(pos_err)), mm(max(pos_err)), mm(dr)))
    if ratios:
        P(u"**Peak and mean cannot both match the paper.** Under eq. 31's norm, a peak of ≈ 4 cm "
          u"with Δr < 1 cm needs peak/Δr ≥ %.0f. Over the %d stable qp-pdnn cases of this report's "
          u"sweeps (lag, steps_dt, posture, γ × μp, Δt, kinematic Δr vs k) peak/Δr lies within %.2f-%.2f, %d of them "
          u"≥ %.0f: with the measured ratio, a 4 cm peak comes with Δr ≥ %s."
          % (need, len(ratios), min(ratios), max(ratios), sum(r_ >= need for r_ in ratios), need,
             mm(PAPER_PEAK_M / max(ratios))))
    if math.isfinite(dls_slope):
        P(u"**DLS and Δt.** DLS has no lag; its error is eq. 32's Euler error and grows with Δt: "
          u"fit Δr = %.3f mm per ms · Δt %s mm over the Δt sweep (%d values). The paper's "
          u"\"≈ 1 mm\" fits Δt ≈ %.1f ms; at Δt = 1 ms DLS gives %s. The same Δt changes the "
          u"QP's Δr by only %s → %s (Δt %g → %g ms): its error is not the integration of eq. 32."
          % (dls_slope, signed(dls_icpt * 1e3), len(dls_dt), dt_1mm * 1e3, mm(S(kd, "err")),
             mm(sorted(dser.get("euler", [(0, float("nan"))]))[0][1]),
             mm(sorted(dser.get("euler", [(0, float("nan"))]))[-1][1]),
             sd_dts[0] * 1e3 if sd_dts else float("nan"), sd_dts[-1] * 1e3 if sd_dts else float("nan")))


def paper_figures(doc, v, m, f):
    """The paper's figures: Figs. 4-9 with their captions (f: report_findings.claims)."""
    H, IMG = doc.h, doc.img
    kq, kd, ke, dq, lq = v.kq, v.kd, v.ke, v.dq, v.lq
    kh, kt, desc, lbq, lbd, rs, rk = f.kh, f.kt, f.desc, f.lbq, f.lbd, f.rs, f.rk
    mup = m.params[1]
    H(2, "The paper's figures")
    sc = kq["summary"]
    IMG("figures/fig4_desired.png", "Fig. 4: the desired figure-eight (eq. 29), k = %g 1/s, "
        "T = %g s, Δt = %g s." % (sc["k"], sc["duration"], sc["dt"]))
    IMG("figures/fig5_kinetic_energy.png",
        u"Fig. 5: kinetic energy ½θ̇ᵀHθ̇ over the first period, with each run's mean over [0, T] "
        u"(dotted): QP (qp-pdnn) %.4f J, exact QP (qp-exact) %.4f J, DLS %.4f J. The QP's mean is "
        u"lower although some of its peaks are higher than DLS's; with the true ½θ̇ᵀM(θ)θ̇: QP "
        u"%.4f J, DLS %.4f J." % (kh[0], S(ke, "ke"), kh[1], kt[0], kt[1]))
    IMG("figures/fig6_first_period.png", "Fig. 6: the first period (t ∈ [0, π/k]) of the path: "
        "desired, QP (Δr %s over T), DLS (Δr %s)." % (mm(S(kq, "err")), mm(S(kd, "err"))))
    IMG("figures/fig7_error.png", "Fig. 7: error norm against time. Δr / peak: QP kinematic "
        "%s / %s, DLS kinematic %s / %s, QP on the robot with the LWR's joint-impedance servo "
        "(MuJoCo physics, no velocity feed-forward, one FRI cycle of delay) %s / %s. With an ideal "
        "stiff position servo (figure8_robot.yaml) the robot's Δr is %s, i.e. robot/kinematic = "
        "%.4f: that case only shows that MuJoCo follows a stiff servo, not that a real LWR would."
        % (mm(S(kq, "err")), mm(S(kq, "peak")), mm(S(kd, "err")), mm(S(kd, "peak")),
           mm(S(dq, "err")), mm(S(dq, "peak")), mm(rs), rs / rk))
    IMG("figures/fig8_error_vs_k.png", u"Fig. 8: Δr against k, kinematic and on the robot (LWR "
        u"joint-impedance servo); dotted: the paper's 1 cm. " + "; ".join(desc) + ".")
    IMG("figures/fig9_joint_limit.png",
        u"Fig. 9 (scenario %s, a smaller figure-eight on which joint %d reaches its limit): both "
        u"solvers reach the limit (QP to %.2f°, DLS to %.2f°). The QP brakes as the bound of eq. 10 "
        u"closes, its speed falling to 10 %% in %.0f ms (an exponential of time constant 1/μp = "
        u"%.0f ms would take %.0f ms); DLS is stopped by its clamp within %.0f ms. Zooms: ±%g s "
        u"around the time each reaches the limit (dotted)."
        % (lq["summary"].get("scenario"), lbq["joint"], lbq["margin_deg"], lbd["margin_deg"],
           lbq["brake_s"] * 1e3, 1e3 / mup, 1e3 * math.log(10) / mup, lbd["brake_s"] * 1e3,
           plot_figures.ZOOM_S))
