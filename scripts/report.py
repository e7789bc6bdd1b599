#!/usr/bin/python3
"""The ikbench report: figures, report.md and report.html from the data `ikbench report` wrote.

    report.py --data DATA --out OUT

DATA holds kinematic/, dynamic/, limit/ (ikbench run folders), sweep_k/, solvers/, gamma_mu/,
dt/ (ikbench sweep folders: sweep.csv, sweep_timing.csv), renders/<solver>/still.png (+ *.mp4)
and manifest.json. Writes OUT/figures/*.{png,svg} (Figs. 4-9 of the paper via plot_figures.py,
and fig10-13 beyond it), OUT/report.md and OUT/report.html. Every number in the text is read
from DATA here. Every file is written under a temporary name and renamed. A missing file or
column prints one line naming the file on stderr and exits with status 2.

Runs with Debian's python3 (numpy, matplotlib 3.6).
"""

import argparse
import csv
import datetime
import glob
import html
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_figures  # noqa: E402
from plot_figures import InputError, color_of  # noqa: E402

SUMMARY_KEYS = ["solver", "scenario", "k", "dt", "duration", "steps", "mean_error_m",
                "max_error_m", "mean_kinetic_energy", "min_limit_margin_rad",
                "position_limit_violations", "velocity_limit_violations", "status",
                "mean_kinetic_energy_true", "completed_s"]
QP, DLS = "qp-pdnn", "dls"
UNSTABLE_M = 0.10   # Δr above this (m) counts as unstable in the γ × μp grid


# ---------------------------------------------------------------- files

def write_atomic(path, data, mode="w"):
    d = os.path.dirname(path) or "."
    tmp = os.path.join(d, ".%s.tmp.%d" % (os.path.basename(path), os.getpid()))
    try:
        with open(tmp, mode, **({"encoding": "utf-8"} if "b" not in mode else {})) as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


class Sweep:
    """sweep.csv: swept columns (before the summary block), then the summary keys."""

    def __init__(self, path, need=()):
        self.path = path
        if not os.path.isfile(path):
            raise InputError("%s: missing (run `ikbench sweep` / `ikbench report`)" % path)
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
        if not rows:
            raise InputError("%s: empty" % path)
        header = rows[0]
        start = None
        for i in range(len(header) - 1):
            if header[i] == "solver" and header[i + 1] == "scenario":
                start = i
                break
        if start is None:
            start = next((i for i, h in enumerate(header) if h in SUMMARY_KEYS), len(header))
        self.swept = header[:start]
        self.summary = header[start:]
        self.rows = [r for r in rows[1:] if r]
        for r in self.rows:
            if len(r) != len(header):
                raise InputError("%s: a row has %d fields, the header %d"
                                 % (path, len(r), len(header)))
        for name in need:
            self.col(name)

    def col(self, name):
        """Index: a summary key's first occurrence in the summary block, else a swept column
        whose name equals or ends with name (e.g. 'gamma' matches solver_params.qp-pdnn.gamma)."""
        if name in self.summary:
            return len(self.swept) + self.summary.index(name)
        for i, h in enumerate(self.swept):
            if h == name:
                return i
        for i, h in enumerate(self.swept):
            if h.endswith("." + name) or h.endswith(name):
                return i
        raise InputError("%s: no column %r (columns: %s)"
                         % (self.path, name, ",".join(self.swept + self.summary)))

    def has(self, name):
        try:
            self.col(name)
            return True
        except InputError:
            return False

    def get(self, row, name, conv=str):
        v = row[self.col(name)]
        try:
            return conv(v)
        except ValueError:
            raise InputError("%s: column %r: %r is not a number" % (self.path, name, v))


def load_timing(path):
    """{tuple of swept values: (mean ns, p99 ns)} from sweep_timing.csv."""
    if not os.path.isfile(path):
        raise InputError("%s: missing" % path)
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    h = rows[0] if rows else []
    if "solve_time_ns_mean" not in h or "solve_time_ns_p99" not in h:
        raise InputError("%s: needs columns solve_time_ns_mean, solve_time_ns_p99" % path)
    im, ip = h.index("solve_time_ns_mean"), h.index("solve_time_ns_p99")
    first = 1 if h and h[0] == "case" else 0
    keys = h[first:im]
    out = {}
    for r in rows[1:]:
        if r:
            out[tuple(r[first:im])] = (float(r[im]), float(r[ip]))
    return keys, out


def load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError:
        raise InputError("%s: missing" % path)
    except ValueError as e:
        raise InputError("%s: not JSON: %s" % (path, e))


# ---------------------------------------------------------------- measures

def limit_behaviour(run, limits_deg):
    """The joint closest to its limit; max |θ̈| (second difference of θ) within ±1.5 s of the
    closest approach: large for a joint stopped by a clamp, small for a smooth avoidance."""
    import numpy as np
    q = run["q"]
    t = run["cols"]["t"]
    dt = float(run["summary"]["dt"])
    lim = np.radians(np.array(limits_deg))
    margin = lim[None, :] - np.abs(q)
    j = int(np.unravel_index(np.argmin(margin), margin.shape)[1])
    i = int(np.argmin(margin[:, j]))
    w = np.nonzero(np.abs(t - t[i]) <= 1.5)[0]
    qa = np.degrees(q[w, j])
    acc = np.abs(np.diff(qa, 2)) / dt ** 2 if len(qa) > 2 else np.array([0.0])
    dv = np.abs(np.diff(qa)) / dt
    return {"joint": j + 1, "margin_deg": float(np.degrees(margin[i, j])), "t": float(t[i]),
            "max_acc": float(acc.max()), "max_dv": float(np.abs(np.diff(dv)).max())
            if len(dv) > 1 else 0.0}


def mm(v):
    return "%.2f mm" % (v * 1e3)


# ---------------------------------------------------------------- main

def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--limits-deg", default="170,120,170,120,170,120,170")
    args = ap.parse_args(argv)
    t_start = datetime.datetime.now()
    import time
    t0 = time.time()
    D = args.data
    limits = [float(v) for v in args.limits_deg.split(",")]
    if not os.path.isdir(D):
        print("%s: no such data folder" % D, file=sys.stderr)
        return 2
    try:
        kq = plot_figures.load_run(os.path.join(D, "kinematic"), QP)
        kd = plot_figures.load_run(os.path.join(D, "kinematic"), DLS)
        dq = plot_figures.load_run(os.path.join(D, "dynamic"), QP)
        lq = plot_figures.load_run(os.path.join(D, "limit"), QP)
        ld = plot_figures.load_run(os.path.join(D, "limit"), DLS)
        sk = Sweep(os.path.join(D, "sweep_k", "sweep.csv"),
                   ("solver", "k", "mean_error_m", "status"))
        so = Sweep(os.path.join(D, "solvers", "sweep.csv"),
                   ("solver", "H", "mean_error_m", "max_error_m", "mean_kinetic_energy",
                    "mean_kinetic_energy_true", "min_limit_margin_rad",
                    "position_limit_violations", "velocity_limit_violations", "status"))
        so_tkeys, so_timing = load_timing(os.path.join(D, "solvers", "sweep_timing.csv"))
        gm = Sweep(os.path.join(D, "gamma_mu", "sweep.csv"),
                   ("gamma", "mu_p", "solver", "mean_error_m", "status"))
        dts = Sweep(os.path.join(D, "dt", "sweep.csv"),
                    ("integrator", "solver", "dt", "mean_error_m", "status"))
        manifest_path = os.path.join(D, "manifest.json")
        manifest = load_json(manifest_path) if os.path.isfile(manifest_path) else {}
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
                            "--out", figdir, "--limits-deg", args.limits_deg])
    if rc != 0:
        return rc

    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"font.size": 10, "axes.grid": True, "grid.alpha": 0.3,
                         "svg.hashsalt": "ikbench", "legend.fontsize": 9})
    written = []

    def save(fig, stem, sources, title):
        fig.tight_layout()
        plot_figures.save(fig, figdir, stem, written, sources, title)
        plt.close(fig)

    # ---- Fig. 8: Δr vs k per (mode, solver).
    series = {}
    for r in sk.rows:
        mode = sk.get(r, "mode") if sk.has("mode") else "kinematic"
        series.setdefault((mode, sk.get(r, "solver")), []).append(
            (sk.get(r, "k", float), sk.get(r, "mean_error_m", float), sk.get(r, "status")))
    fig, ax = plt.subplots(figsize=(9, 5))
    for (mode, solver), pts in sorted(series.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        pts.sort()
        ks = [p[0] for p in pts]
        ax.plot(ks, [p[1] * 1e3 for p in pts], marker="o" if mode != "dynamic" else "s",
                markersize=4, color=color_of(solver),
                linestyle="--" if mode == "dynamic" else "-",
                label=plot_figures.label_of(solver, mode == "dynamic"))
        bad = [p for p in pts if p[2] == "diverged"]
        if bad:
            ax.plot([p[0] for p in bad], [p[1] * 1e3 for p in bad], "x", color="k",
                    markersize=9)
    ax.set_yscale("log")
    ax.set_xlabel("k [1/s]")
    ax.set_ylabel(u"Δr = mean ‖r − r_d‖ [mm] (log)")
    ax.set_title(u"Paper Fig. 8: mean position error Δr against trajectory speed k")
    ax.legend(loc="best", ncol=2)
    save(fig, "fig8_error_vs_k", [sk.path], "Fig. 8")

    # ---- Solvers (H = paper and mass).
    solvers = []
    srows = {}
    for r in so.rows:
        s, h = so.get(r, "solver"), so.get(r, "H")
        if s not in solvers:
            solvers.append(s)
        srows[(s, h)] = r
    Hs = sorted({h for (_, h) in srows}, key=lambda h: (h != "paper", h))

    def timing_of(row):
        key = tuple(row[so.col(k)] if so.has(k) else "" for k in so_tkeys)
        key2 = tuple(row[i] for i in range(len(so.swept)))
        return so_timing.get(key) or so_timing.get(key2) or (float("nan"), float("nan"))

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 5))
    x = np.arange(len(solvers))
    wdt = 0.8 / max(1, len(Hs))
    for hi, h in enumerate(Hs):
        er = [so.get(srows[(s, h)], "mean_error_m", float) * 1e3 if (s, h) in srows else np.nan
              for s in solvers]
        kh = [so.get(srows[(s, h)], "mean_kinetic_energy", float) if (s, h) in srows else np.nan
              for s in solvers]
        kt = [so.get(srows[(s, h)], "mean_kinetic_energy_true", float) if (s, h) in srows
              else np.nan for s in solvers]
        off = (hi - (len(Hs) - 1) / 2) * wdt
        a1.bar(x + off, er, wdt, color=[color_of(s) for s in solvers],
               alpha=1.0 if hi == 0 else 0.5, hatch=None if hi == 0 else "//",
               edgecolor="k", linewidth=0.5, label="H = %s" % h)
        a2.bar(x + off - wdt / 4, kh, wdt / 2, color=[color_of(s) for s in solvers],
               alpha=1.0 if hi == 0 else 0.5, hatch=None if hi == 0 else "//",
               edgecolor="k", linewidth=0.5, label=r"$\frac{1}{2}\dot\theta^T H \dot\theta$, H = %s" % h)
        a2.plot(x + off + wdt / 4, kt, "D", color="k", markersize=4,
                label=r"$\frac{1}{2}\dot\theta^T M(\theta) \dot\theta$ (true), run with H = %s"
                % h, alpha=1.0 if hi == 0 else 0.5)
    a1.set_yscale("log")
    a1.set_ylabel(u"Δr [mm] (log)")
    a1.set_title(u"mean position error Δr per solver")
    a2.set_ylabel("mean kinetic energy [J]")
    a2.set_title("mean kinetic energy per solver")
    for a in (a1, a2):
        a.set_xticks(x)
        a.set_xticklabels(solvers, rotation=35, ha="right")
        a.legend(loc="upper left", fontsize=8)
    a2.set_ylim(0, a2.get_ylim()[1] * 1.25)
    fig.suptitle(u"Beyond the paper: every solver on the figure-eight (solid: paper H, hatched: H = M(θ))")
    save(fig, "fig10_solvers", [so.path], "solvers")

    # ---- Solve time per step (H = paper).
    tpaper = [(s, timing_of(srows[(s, "paper")])) for s in solvers if (s, "paper") in srows]
    fig, ax = plt.subplots(figsize=(10, 4.8))
    xs = np.arange(len(tpaper))
    ax.bar(xs, [t[1][0] for t in tpaper], 0.6, color=[color_of(t[0]) for t in tpaper],
           edgecolor="k", linewidth=0.5, label="mean")
    ax.plot(xs, [t[1][1] for t in tpaper], "_", color="k", markersize=18, mew=2, label="p99")
    for xi, (_, (m, p99)) in zip(xs, tpaper):
        ax.text(xi, max(m, p99) * 1.15, "%.0f" % m, ha="center", va="bottom", fontsize=8)
    ax.set_ylim(top=ax.get_ylim()[1] * 2)
    ax.set_yscale("log")
    ax.set_xticks(xs)
    ax.set_xticklabels([t[0] for t in tpaper], rotation=35, ha="right")
    ax.set_ylabel("solve time per control step [ns] (log)")
    ax.set_title("Beyond the paper: solver time per step (H = paper, wall clock, from the sweep)")
    ax.legend(loc="upper left")
    save(fig, "fig13_solve_time", [os.path.join(D, "solvers", "sweep_timing.csv")], "solve time")

    # ---- γ × μp heatmap.
    cells = {}
    for r in gm.rows:
        if gm.get(r, "solver") != QP:
            continue
        cells[(gm.get(r, "gamma", float), gm.get(r, "mu_p", float))] = (
            gm.get(r, "mean_error_m", float), gm.get(r, "status"))
    gammas = sorted({g for g, _ in cells})
    mus = sorted({m for _, m in cells})
    Z = np.full((len(gammas), len(mus)), np.nan)
    for (g, m), (e, st) in cells.items():
        Z[gammas.index(g), mus.index(m)] = e * 1e3

    def unstable(e, st):
        return st == "diverged" or not math.isfinite(e) or e > UNSTABLE_M

    ok = [(e, g, m) for (g, m), (e, st) in cells.items() if not unstable(e, st)]
    best = min(ok) if ok else None
    fig, ax = plt.subplots(figsize=(1.6 + 1.3 * len(mus), 1.4 + 0.7 * len(gammas)))
    for (g, m), (e, st) in cells.items():
        if unstable(e, st):
            Z[gammas.index(g), mus.index(m)] = np.nan   # drawn blank and hatched
    Zc = np.where(np.isfinite(Z), np.clip(Z, 1e-3, None), np.nan)
    im = ax.imshow(np.log10(Zc), cmap="viridis_r", aspect="auto", origin="lower")
    cb = fig.colorbar(im, ax=ax)
    cb.set_label(u"log10 Δr [mm]")
    for (g, m), (e, st) in cells.items():
        gi, mi = gammas.index(g), mus.index(m)
        txt = "%.2f" % (e * 1e3) if math.isfinite(e) else "nan"
        if unstable(e, st):
            txt = ("diverged" if st == "diverged" else "unstable\n%s" % txt)
            ax.add_patch(plt.Rectangle((mi - 0.5, gi - 0.5), 1, 1, fill=False, hatch="xx",
                                       edgecolor="red", linewidth=0))
        ax.text(mi, gi, txt, ha="center", va="center", fontsize=8, color="k",
                bbox=dict(boxstyle="round,pad=0.2", fc="w", ec="none", alpha=0.85))
    if best:
        ax.add_patch(plt.Rectangle((mus.index(best[2]) - 0.5, gammas.index(best[1]) - 0.5), 1, 1,
                                   fill=False, edgecolor="red", linewidth=2.5))
    ax.set_xticks(range(len(mus)))
    ax.set_xticklabels(["%g" % m for m in mus])
    ax.set_yticks(range(len(gammas)))
    ax.set_yticklabels(["%g" % g for g in gammas])
    ax.grid(False)
    ax.set_xlabel(u"μp [1/s]")
    ax.set_ylabel(u"γ [1/s]")
    ax.set_title(u"γ × μp grid search, qp-pdnn: Δr [mm]\n(hatched: diverged or Δr > %g cm; "
                 u"red box: best%s)" % (UNSTABLE_M * 100, "" if not best else
                                         u" γ = %g, μp = %g" % (best[1], best[2])), fontsize=9)
    save(fig, "fig11_gamma_mu", [gm.path], "gamma x mu_p")

    # ---- Δt sensitivity.
    dser = {}
    for r in dts.rows:
        if dts.get(r, "solver") != QP:
            continue
        dser.setdefault(dts.get(r, "integrator"), []).append(
            (dts.get(r, "dt", float), dts.get(r, "mean_error_m", float), dts.get(r, "status")))
    dls_dt = sorted((dts.get(r, "dt", float), dts.get(r, "mean_error_m", float))
                    for r in dts.rows if dts.get(r, "solver") == DLS)
    fig, ax = plt.subplots(figsize=(8, 5))
    styles = {"euler": ("-", "o"), "rk4": ("--", "s")}
    for integ, pts in sorted(dser.items()):
        pts.sort()
        ls, mk = styles.get(integ, (":", "^"))
        ax.plot([p[0] * 1e3 for p in pts], [p[1] * 1e3 for p in pts], linestyle=ls, marker=mk,
                color=color_of(QP) if integ == "euler" else "#ff9896",
                label="qp-pdnn, %s" % integ)
    if dls_dt:
        ax.plot([p[0] * 1e3 for p in dls_dt], [p[1] * 1e3 for p in dls_dt], ":", marker=".",
                color=color_of(DLS), label="dls (reference)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    dtv = sorted({p[0] * 1e3 for pts in dser.values() for p in pts})
    ax.set_xticks(dtv)
    ax.set_xticklabels(["%g" % v for v in dtv])
    ax.minorticks_off()
    ax.set_xlabel(u"Δt [ms] (log)")
    ax.set_ylabel(u"Δr [mm] (log)")
    ax.set_title(u"Beyond the paper: Δt sensitivity of the PDNN, Euler vs RK4 (eq. 19)")
    ax.legend(loc="best")
    save(fig, "fig12_dt", [dts.path], "dt")

    # ---------------------------------------------------------- numbers and claims
    S = lambda run, key: run["summary"].get(key, float("nan"))  # noqa: E731
    claims = []

    def claim(text, paper, measured, verdict, rule):
        claims.append((text, paper, measured, verdict + " (" + rule + ")"))

    pk = S(kq, "max_error_m")
    claim("QP error peaks ≈ 4 cm", "≈ 40 mm (Fig. 7)", "peak %s (k = %g)" % (mm(pk), S(kq, "k")),
          "yes" if 0.02 <= pk <= 0.08 else "no", "yes if peak within 20-80 mm")
    dr = S(kq, "mean_error_m")
    claim("QP Δr < 1 cm at k = 0.4", "< 10 mm", "Δr = %s" % mm(dr),
          "yes" if dr < 0.01 else ("partly" if dr < 0.02 else "no"),
          "yes if < 10 mm, partly if < 20 mm")
    dp = S(kd, "max_error_m")
    claim("DLS error ≈ 1 mm", "≈ 1 mm", "Δr = %s, peak %s" % (mm(S(kd, "mean_error_m")), mm(dp)),
          "yes" if dp <= 0.003 else "no", "yes if peak ≤ 3 mm")
    kh = (S(kq, "mean_kinetic_energy"), S(kd, "mean_kinetic_energy"))
    kt = (S(kq, "mean_kinetic_energy_true"), S(kd, "mean_kinetic_energy_true"))
    nlow = int(kh[0] < kh[1]) + int(kt[0] < kt[1])
    claim("kinetic energy lower with the QP", "much lower (Fig. 5)",
          "paper H: %.4f vs %.4f J (%+.0f %%); true M(θ): %.4f vs %.4f J (%+.0f %%)"
          % (kh[0], kh[1], 100 * (kh[0] / kh[1] - 1), kt[0], kt[1], 100 * (kt[0] / kt[1] - 1)),
          ["no", "partly", "yes"][nlow], "yes if lower with both H and M(θ), partly if one")
    mono, grows, desc = 0, 0, []
    for (mode, solver), pts in sorted(series.items()):
        pts = sorted(pts)
        if len(pts) < 2 or solver not in (QP, DLS):
            continue
        e = [p[1] for p in pts]
        mono += all(b >= a for a, b in zip(e, e[1:]))
        grows += e[-1] > e[0]
        desc.append("%s %s: %s → %s (k %g → %g)" % (solver, mode, mm(e[0]), mm(e[-1]),
                                                    pts[0][0], pts[-1][0]))
    nser = len(desc)
    claim("Δr grows with k", "increasing (Fig. 8)", "; ".join(desc),
          "yes" if nser and mono == nser else ("partly" if nser and grows == nser else "no"),
          "yes if every series is non-decreasing, partly if each ends higher than it starts")
    lbq, lbd = limit_behaviour(lq, limits), limit_behaviour(ld, limits)
    ratio = lbd["max_acc"] / max(lbq["max_acc"], 1e-12)
    claim("QP avoids joint limits smoothly, DLS stops abruptly", "smooth vs abrupt (Fig. 9)",
          u"limit scenario: QP joint %d margin %.2f°, max |θ̈| %.3g °/s²; DLS joint %d margin "
          u"%.2f°, max |θ̈| %.3g °/s² (×%.1f)" % (lbq["joint"], lbq["margin_deg"], lbq["max_acc"],
                                                 lbd["joint"], lbd["margin_deg"], lbd["max_acc"],
                                                 ratio),
          "yes" if ratio >= 3 else ("partly" if ratio > 1 else "no"),
          u"max |θ̈| of the limiting joint within ±1.5 s of its closest approach; yes if DLS's "
          u"≥ 3× QP's, partly if larger")
    rd, rk = S(dq, "mean_error_m"), S(kq, "mean_error_m")
    rel = abs(rd - rk) / rk
    claim("robot's motion close to the simulated one", "not significantly larger (Fig. 8)",
          "QP Δr dynamic %s vs kinematic %s (%+.2f %%)" % (mm(rd), mm(rk), 100 * (rd / rk - 1)),
          "yes" if rel < 0.1 else ("partly" if rel < 0.5 else "no"),
          "MuJoCo physics; yes if within 10 %, partly within 50 %")
    e1 = {i: [p for p in pts if abs(p[0] - 0.001) < 1e-9] for i, pts in dser.items()}
    if e1.get("euler") and e1.get("rk4"):
        ee, er = e1["euler"][0][1], e1["rk4"][0][1]
        d = abs(ee - er) / ee
        claim("imprecision due to Euler integration", u"O(Δt) Euler error",
              "Δt = 1 ms: Euler %s, RK4 %s (%+.2f %%)" % (mm(ee), mm(er), 100 * (er / ee - 1)),
              "no — it is the network lag" if d < 0.05 else ("yes" if er < 0.5 * ee else "partly"),
              "no if RK4 within 5 % of Euler, yes if RK4 halves Δr")
    else:
        claim("imprecision due to Euler integration", "O(Δt) Euler error",
              "no Δt = 1 ms euler/rk4 pair in %s" % dts.path, "not measured", "missing data")

    # ---------------------------------------------------------- document
    blocks = []  # ("h", level, text) ("p", text) ("img", path, caption) ("table", head, rows)
    H = lambda lv, t: blocks.append(("h", lv, t))  # noqa: E731
    P = lambda t: blocks.append(("p", t))  # noqa: E731
    IMG = lambda p, c: blocks.append(("img", p, c))  # noqa: E731
    TAB = lambda h, r: blocks.append(("table", h, r))  # noqa: E731

    H(1, "ikbench report: minimum-kinetic-energy IK (QP/PDNN) vs DLS on the KUKA LWR")
    cmd = manifest.get("command") or "ikbench report"
    date = manifest.get("date") or t_start.strftime("%Y-%m-%d %H:%M")
    # paths relative to the report: the folder it is built in is renamed into place afterwards
    P("Produced by `%s` on %s; figures and text by `scripts/report.py --data %s --out %s`. "
      "Every number below is read from the CSV/JSON files in the data folder." %
      (cmd, date, os.path.relpath(D, out), "."))
    tim = manifest.get("timings_s")
    if isinstance(tim, dict) and tim:
        TAB(["step", "wall time [s]"], [[str(k), "%.2f" % v if isinstance(v, (int, float)) else
                                         str(v)] for k, v in tim.items()])
    extra = {k: v for k, v in manifest.items() if k not in ("command", "date", "timings_s")}
    if extra:
        P("Manifest: " + "; ".join("%s = %s" % (k, json.dumps(v)[:200]) for k, v in extra.items()))

    H(2, "Paper vs. ikbench")
    TAB(["claim", "paper", "ikbench measured", "reproduces?"], [list(c) for c in claims])

    H(2, "The paper's figures")
    sc = kq["summary"]
    IMG("figures/fig4_desired.png", "Fig. 4: the desired figure-eight (eq. 29), k = %g 1/s, "
        "T = %g s, Δt = %g s." % (sc["k"], sc["duration"], sc["dt"]))
    IMG("figures/fig5_kinetic_energy.png",
        u"Fig. 5: kinetic energy against time. Mean ½θ̇ᵀHθ̇: QP %.4f J, DLS %.4f J; "
        u"true ½θ̇ᵀM(θ)θ̇: QP %.4f J, DLS %.4f J." % (kh + kt))
    IMG("figures/fig6_first_period.png", "Fig. 6: the first period (t ∈ [0, π/k]) of the path: "
        "desired, QP (Δr %s over T), DLS (Δr %s)." % (mm(S(kq, "mean_error_m")),
                                                     mm(S(kd, "mean_error_m"))))
    IMG("figures/fig7_error.png", "Fig. 7: error norm against time. Δr / peak: QP kinematic "
        "%s / %s, DLS kinematic %s / %s, QP robot (MuJoCo dynamics) %s / %s."
        % (mm(S(kq, "mean_error_m")), mm(S(kq, "max_error_m")), mm(S(kd, "mean_error_m")),
           mm(S(kd, "max_error_m")), mm(S(dq, "mean_error_m")), mm(S(dq, "max_error_m"))))
    IMG("figures/fig8_error_vs_k.png", u"Fig. 8: Δr against k. " + "; ".join(desc) + ".")
    IMG("figures/fig9_joint_limit.png",
        u"Fig. 9 (scenario %s, a figure-eight on which the joints reach their limits): QP "
        u"joint %d comes to %.2f° of its limit, max |θ̈| %.3g °/s² near it; DLS joint %d to "
        u"%.2f°, max |θ̈| %.3g °/s²." % (lq["summary"].get("scenario"), lbq["joint"],
                                        lbq["margin_deg"], lbq["max_acc"], lbd["joint"],
                                        lbd["margin_deg"], lbd["max_acc"]))

    H(2, "Beyond the paper")
    head = ["solver", "Δr [mm]", "peak [mm]", "KE paper H [J]", "KE true M(θ) [J]",
            "margin [deg]", "pos/vel violations", "solve ns mean / p99", "status"]
    trows = []
    for s in solvers:
        if (s, "paper") not in srows:
            continue
        r = srows[(s, "paper")]
        tm = timing_of(r)
        trows.append([s, "%.3f" % (so.get(r, "mean_error_m", float) * 1e3),
                      "%.3f" % (so.get(r, "max_error_m", float) * 1e3),
                      "%.4f" % so.get(r, "mean_kinetic_energy", float),
                      "%.4f" % so.get(r, "mean_kinetic_energy_true", float),
                      "%.2f" % math.degrees(so.get(r, "min_limit_margin_rad", float)),
                      "%d / %d" % (so.get(r, "position_limit_violations", int),
                                   so.get(r, "velocity_limit_violations", int)),
                      "%.0f / %.0f" % tm, so.get(r, "status")])
    P("Every solver on the figure-eight with the paper's H (duration %s s, from %s):"
      % (so.get(so.rows[0], "duration") if so.rows else "?", os.path.relpath(so.path, out)))
    TAB(head, trows)
    if trows:
        lo = min(trows, key=lambda r: float(r[3]))
        acc = min(trows, key=lambda r: float(r[1]))
        fast = min(trows, key=lambda r: float(r[7].split("/")[0]))
        IMG("figures/fig10_solvers.png", u"Δr and mean kinetic energy of every solver. Lowest KE "
            u"(paper H): %s, %s J; smallest Δr: %s, %s mm." % (lo[0], lo[3], acc[0], acc[1]))
        IMG("figures/fig13_solve_time.png", "Solve time per control step (H = paper). Fastest: "
            "%s, %s ns mean." % (fast[0], fast[7].split("/")[0].strip()))
    nbad = sum(1 for (e, st) in cells.values() if unstable(e, st))
    if best:
        P(u"**Best γ/μp pair** (smallest Δr among stable cases): γ = %g, μp = %g, Δr = %s "
          u"(paper's γ = 50, μp = 25: %s)." % (best[1], best[2], mm(best[0]),
                                               mm(cells[(50.0, 25.0)][0]) if (50.0, 25.0) in
                                               cells else "not in the grid"))
    IMG("figures/fig11_gamma_mu.png", u"γ × μp grid search of Δr (qp-pdnn, %d cases, %d "
        u"diverged or with Δr > %g cm, hatched)." % (len(cells), nbad, UNSTABLE_M * 100))
    dd = "; ".join("%s: %s" % (i, ", ".join("Δt %g ms → %s" % (p[0] * 1e3, mm(p[1]))
                                           for p in sorted(pts))) for i, pts in sorted(dser.items()))
    IMG("figures/fig12_dt.png", u"Δt sensitivity of qp-pdnn, Euler vs RK4: " + dd + ".")

    renders = sorted(glob.glob(os.path.join(D, "renders", "*", "still.png")))
    if renders:
        H(2, "Renders")
        for st in renders:
            solver = os.path.basename(os.path.dirname(st))
            rel = os.path.join("figures", "render_%s.png" % solver)
            with open(st, "rb") as f:
                write_atomic(os.path.join(out, rel), f.read(), "wb")
            IMG(rel, "Off-screen render (MuJoCo, OSMesa), %s: desired path in blue, "
                "end-effector trail in green." % solver)
            for mp4 in sorted(glob.glob(os.path.join(os.path.dirname(st), "*.mp4"))):
                blocks.append(("link", os.path.relpath(mp4, out), "video: %s" % os.path.basename(mp4)))

    # Markdown
    md = []
    for b in blocks:
        if b[0] == "h":
            md.append("#" * b[1] + " " + b[2] + "\n")
        elif b[0] == "p":
            md.append(b[1] + "\n")
        elif b[0] == "img":
            md.append("![%s](%s)\n\n*%s*\n" % (b[2].split(":")[0], b[1], b[2]))
        elif b[0] == "link":
            md.append("[%s](%s)\n" % (b[2], b[1]))
        else:
            md.append("| " + " | ".join(b[1]) + " |\n|" + "---|" * len(b[1]))
            for r in b[2]:
                md.append("| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |")
            md.append("")
    write_atomic(os.path.join(out, "report.md"), "\n".join(md) + "\n")

    # HTML
    import re
    def inline(t):
        t = html.escape(t)
        t = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", t)
        return re.sub(r"`(.+?)`", r"<code>\1</code>", t)
    hb = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>ikbench report</title><style>"
          "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;"
          "line-height:1.45;color:#222}table{border-collapse:collapse;margin:1em 0;"
          "font-size:90%}th,td{border:1px solid #bbb;padding:4px 8px;text-align:left}"
          "th{background:#eee}figure{margin:1.5em 0}img{max-width:100%;border:1px solid #ddd}"
          "figcaption{font-style:italic;color:#444}code{background:#f3f3f3;padding:0 3px}"
          "</style></head><body>"]
    for b in blocks:
        if b[0] == "h":
            hb.append("<h%d>%s</h%d>" % (b[1], inline(b[2]), b[1]))
        elif b[0] == "p":
            hb.append("<p>%s</p>" % inline(b[1]))
        elif b[0] == "img":
            hb.append("<figure><img src='%s' alt='%s'><figcaption>%s</figcaption></figure>"
                      % (html.escape(b[1]), html.escape(b[2].split(":")[0]), inline(b[2])))
        elif b[0] == "link":
            hb.append("<p><a href='%s'>%s</a></p>" % (html.escape(b[1]), html.escape(b[2])))
        else:
            hb.append("<table><tr>" + "".join("<th>%s</th>" % inline(h) for h in b[1]) + "</tr>")
            for r in b[2]:
                hb.append("<tr>" + "".join("<td>%s</td>" % inline(str(c)) for c in r) + "</tr>")
            hb.append("</table>")
    hb.append("<p><small>generated in %.1f s by scripts/report.py</small></p></body></html>"
              % (time.time() - t0))
    write_atomic(os.path.join(out, "report.html"), "\n".join(hb) + "\n")
    print("report: %s/report.md, report.html, %d figures in %.1f s"
          % (out, len(glob.glob(os.path.join(figdir, "fig*.png"))), time.time() - t0))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except InputError as e:
        print(str(e), file=sys.stderr)
        sys.exit(2)
