"""The report's findings (called by report.py): each claim of the paper beside what ikbench
measured and the verdict with its rule (claims), and the section "Findings: paper vs. ikbench"
with the main discrepancy (section)."""

import math
import types

from report_data import COL, DLS, MUCH_LOWER, PAPER_DLS_M, PAPER_DR_M, PAPER_PEAK_M, QP
from report_measures import limit_behaviour, mm, ratio_verdict
from report_measures import stat as S

C = COL


def claims(v, m, limits):
    """The findings table (rows: claim, paper, measured, verdict) from the inputs v and the
    figures' numbers m, with the numbers the text quotes beside it: dr (the QP's Δr), kh and kt
    (QP, DLS kinetic energy: paper H, true M(θ)), desc (the Δr vs k series), lbq and lbd (the
    limit behaviour of QP and DLS), rd, rk, rs (QP's Δr: robot, kinematic, stiff servo)."""
    f = types.SimpleNamespace(rows=[])

    def claim(text, paper, measured, verdict):
        f.rows.append((text, paper, measured, verdict))

    f.dr, f.kh, f.kt = _accuracy_and_energy(claim, v.kq, v.kd)
    f.desc = _error_grows_with_k(claim, m.series)
    f.lbq, f.lbd = _joint_limits(claim, v, limits)
    f.rd, f.rk, f.rs = _robot_motion(claim, v)
    _euler(claim, m.dt.dser)
    return f


def _accuracy_and_energy(claim, kq, kd):
    pk, dr = S(kq, "peak"), S(kq, "err")
    claim("QP error peaks ≈ 4 cm", "≈ 40 mm (Fig. 7)", "peak %s (k = %g)" % (mm(pk), S(kq, "k")),
          ratio_verdict(pk, PAPER_PEAK_M, "yes if within 0.5-2", lambda r: 0.5 <= r <= 2))
    claim("QP Δr < 1 cm at k = 0.4", "< 10 mm", "Δr = %s" % mm(dr),
          ratio_verdict(dr, PAPER_DR_M, "yes if < 1", lambda r: r < 1))
    dp = S(kd, "peak")
    claim("DLS error ≈ 1 mm", "≈ 1 mm", "Δr = %s, peak %s" % (mm(S(kd, "err")), mm(dp)),
          ratio_verdict(dp, PAPER_DLS_M, "of the peak; yes if ≤ 3",
                        lambda r: r <= 3))
    kh = (S(kq, "ke"), S(kd, "ke"))
    kt = (S(kq, "ke_true"), S(kd, "ke_true"))
    claim("kinetic energy lower with the QP", "much lower (Fig. 5)",
          "paper H: %.4f vs %.4f J; true M(θ): %.4f vs %.4f J" % (kh + kt),
          "lower: %s, QP/DLS = %.2f (H), %.2f (M(θ)) (yes if both < 1); much lower: %s (yes if both ≤ %.2f, a "
          "cut of a quarter or more: the paper gives no number, so this threshold is the report's)"
          % ("yes" if kh[0] < kh[1] and kt[0] < kt[1] else "no", kh[0] / kh[1], kt[0] / kt[1],
             "yes" if kh[0] <= MUCH_LOWER * kh[1] and kt[0] <= MUCH_LOWER * kt[1] else "no", MUCH_LOWER))
    return dr, kh, kt


def _error_grows_with_k(claim, series):
    mono, desc = 0, []
    for (mode, solver), pts in sorted(series.items()):
        pts = sorted(pts)
        if len(pts) < 2 or solver not in (QP, DLS):
            continue
        e = [p[1] for p in pts]
        mono += all(b >= a for a, b in zip(e, e[1:]))
        desc.append("%s %s: %s → %s (k %g → %g)" % (solver, mode, mm(e[0]), mm(e[-1]),
                                                    pts[0][0], pts[-1][0]))
    claim("Δr grows with k", "increasing (Fig. 8)", "; ".join(desc),
          "%s: %d of %d series non-decreasing (yes if all)" % ("yes" if desc and mono == len(desc)
                                                             else "no", mono, len(desc)))
    return desc


def _joint_limits(claim, v, limits):
    lq, ld, scen = v.lq, v.ld, v.scen
    lbq, lbd = limit_behaviour(lq, limits), limit_behaviour(ld, limits)
    ratio = lbd["max_acc"] / max(lbq["max_acc"], 1e-12)
    claim("QP avoids joint limits smoothly, DLS stops abruptly", "smooth vs abrupt (Fig. 9)",
          u"limit scenario: both reach joint %d's limit (QP to %.2f°, DLS to %.2f°); QP's speed "
          u"falls to 10 %% in %.0f ms (ln 10/μp = %.0f ms), DLS's in %.0f ms; max |θ̈| QP %.3g, "
          u"DLS %.3g °/s²"
          % (lbq["joint"], lbq["margin_deg"], lbd["margin_deg"], lbq["brake_s"] * 1e3,
             1e3 * math.log(10) / float(scen.get("mu_p", float("nan"))), lbd["brake_s"] * 1e3,
             lbq["max_acc"],
             lbd["max_acc"]),
          "%s: DLS/QP max |θ̈| = %.1f (max |θ̈| within ±1.5 s of reaching the limit; yes if ≥ 3)"
          % ("yes" if ratio >= 3 else "no", ratio))
    return lbq, lbd


def _servo_crossing(rsv, rk, rkd):
    """robot/kinematic over the servo's stiffness and command delay (data/robot_servo): where both
    solvers come within 1.1, or the closest each comes."""
    servo = {}
    for r in rsv.rows:
        key = (float(rsv.get(r, "dynamic.stiffness_scale")), int(float(rsv.get(r, "dynamic.delay_steps"))))
        sn = rsv.get(r, C["solver"])
        servo.setdefault(key, {})[sn] = rsv.get(r, C["err"], float) / (rk if sn == QP else rkd)
    close = sorted(k_ for k_, v in servo.items() if all(x <= 1.1 for x in v.values()))
    best_qp = min(servo.items(), key=lambda kv: kv[1].get(QP, float("inf")))
    best_dls = min(servo.items(), key=lambda kv: kv[1].get(DLS, float("inf")))
    crossing = ("robot/kinematic ≤ 1.1 for both solvers at (stiffness ×, delay) %s" %
                ", ".join("(%g, %d)" % k_ for k_ in close) if close else
                "≤ 1.1 nowhere in the grid (stiffness × 1, 4, 16; delay 0 or 2 cycles): the closest QP is %.2f "
                "(stiffness × %g, delay %d), DLS %.1f (× %g, delay %d); DLS's kinematic Δr is %s, so any servo lag "
                "is many times it" % (best_qp[1][QP], best_qp[0][0], best_qp[0][1], best_dls[1][DLS], best_dls[0][0],
                                      best_dls[0][1], mm(rkd)))
    return crossing


def _robot_motion(claim, v):
    kq, kd, dq, dd, sq = v.kq, v.kd, v.dq, v.dd, v.sq
    rd, rk, rs = S(dq, "err"), S(kq, "err"), S(sq, "err")
    rdd, rkd = S(dd, "err"), S(kd, "err")
    crossing = _servo_crossing(v.rsv, rk, rkd)
    claim("robot's motion close to the simulated one", "not significantly larger (Fig. 8)",
          "QP Δr: LWR joint-impedance robot %s, stiff ideal servo %s, kinematic %s; DLS: robot %s, "
          "kinematic %s" % (mm(rd), mm(rs), mm(rk), mm(rdd), mm(rkd)),
          "%s at the scene's servo figures: robot/kinematic = %.2f (QP), %.1f (DLS); stiff servo %.3f (yes if "
          "≤ 1.1). The servo's stiffness (1000 N·m/rad), damping (0.7), delay (1 cycle) and encoder noise are "
          "estimates (ESTIMATE in models/kuka_lwr/scene_servo_published.xml), so this verdict is theirs; over "
          "the servo's stiffness and delay (data/robot_servo): %s"
          % ("yes" if rd / rk <= 1.1 and rdd / rkd <= 1.1 else "no", rd / rk, rdd / rkd, rs / rk, crossing))
    return rd, rk, rs


def _euler(claim, dser):
    e1 = {i: [p for p in pts if abs(p[0] - 0.001) < 1e-9] for i, pts in dser.items()}
    if e1.get("euler") and e1.get("rk4"):
        ee, er = e1["euler"][0][1], e1["rk4"][0][1]
        claim("imprecision due to Euler integration", u"O(Δt) Euler error",
              "Δt = 1 ms: Euler %s, RK4 %s" % (mm(ee), mm(er)),
              "no: RK4/Euler = %.3f; it is the network lag (yes if RK4 halves Δr, ratio ≤ 0.5)"
              % (er / ee) if er / ee > 0.5 else "yes: RK4/Euler = %.3f (≤ 0.5)" % (er / ee))


def section(doc, f, m):
    """Findings: paper vs. ikbench (f: claims(), m: the report's numbers, report_measures)."""
    H, P, TAB = doc.h, doc.p, doc.table
    claims, dr, rd, rk, rs = f.rows, f.dr, f.rd, f.rk, f.rs
    c_law, ratios, need = m.lag.c, m.ratios, m.need
    gam, _, n_it = m.params
    H(2, "Findings: paper vs. ikbench")
    P("Each verdict is the measured value over the paper's figure, with the rule beside it.")
    TAB(["claim", "paper", "ikbench measured", "reproduces?"], [list(c_) for c_ in claims])
    P(u"**The main discrepancy**, the QP's Δr of %s against the paper's < 10 mm, is the network's "
      u"lag and not the integration: Δr · γ · steps ≈ %.3f m/s over the lag sweep, so the paper's "
      u"γ = %g with %g step per control step gives ≈ %s; %d of the %d stable cases of the sweeps "
      u"have the peak/Δr ≥ %.0f that \"peak ≈ 4 cm, Δr < 1 cm\" needs (section \"Why 18.6 mm\"). "
      u"On the robot, Δr is %.2f× the kinematic run's with the LWR's joint-impedance servo and "
      u"%.3f× with an ideal stiff one." % (mm(dr), c_law, gam, n_it, mm(c_law / (gam * n_it)),
                                           sum(r_ >= need for r_ in ratios), len(ratios), need,
                                           rd / rk, rs / rk))
