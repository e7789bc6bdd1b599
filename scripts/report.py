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
QP, DLS, EXACT = "qp-pdnn", "dls", "qp-exact"
UNSTABLE_M = 0.10   # Δr above this (m) counts as unstable in the γ × μp grid
MUCH_LOWER = 0.75   # "much lower" kinetic energy: QP/DLS at most this (a cut of a quarter)
PAPER_DR_M = 0.01   # the paper's "Δr < 1 cm" (section 4.3)
PAPER_PEAK_M = 0.04  # the paper's "peaks ≈ 4 cm" (Fig. 7)
PAPER_DLS_M = 0.001  # the paper's "DLS error ≈ 1 mm"
LAG_FIT_MIN_M = 0.002  # lag-law fit: cases with Δr ≥ this (5× the exact QP's floor)

# The summary / sweep columns this script reads, in one place (the lead's metrics schema can feed
# this dict later): role -> column name.
COL = {"err": "mean_error_m", "peak": "max_error_m", "ke": "mean_kinetic_energy",
       "ke_true": "mean_kinetic_energy_true", "margin": "min_limit_margin_rad",
       "pos_viol": "position_limit_violations", "vel_viol": "velocity_limit_violations",
       "status": "status", "solver": "solver", "k": "k", "dt": "dt", "duration": "duration",
       "gamma": "gamma", "mu_p": "mu_p", "iterations": "iterations", "integrator": "integrator",
       "H": "H", "mode": "mode", "t_mean": "solve_time_ns_mean", "t_p99": "solve_time_ns_p99"}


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
    """plot_figures.limit_approach (the joint, the step it reaches its closest approach, the
    braking time) plus max |θ̈| (second difference of θ) within ±1.5 s of that step: large for
    a joint stopped by a clamp, small for a smooth avoidance."""
    import numpy as np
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


def alt_of(block):
    """An image block's alt text: its caption up to the first ':' if short, else the file stem."""
    head = block[2].split(":")[0]
    return head if len(head) <= 40 else os.path.splitext(os.path.basename(block[1]))[0]


def ratio_verdict(measured, paper, rule_text, yes):
    """'yes'/'no' with the measured/paper ratio and the rule beside it."""
    r = measured / paper if paper else float("nan")
    return "%s: measured/paper = %.2f (%s)" % ("yes" if yes(r) else "no", r, rule_text)


def load_scenario_yaml(path):
    """The scenario file's keys with its `extends:` chain laid under them (as ikbench does)."""
    import yaml
    try:
        with open(path, encoding="utf-8") as f:
            d = yaml.safe_load(f) or {}
    except OSError:
        raise InputError("%s: missing" % path)
    except yaml.YAMLError as e:
        raise InputError("%s: not YAML: %s" % (path, str(e).splitlines()[0]))
    if not isinstance(d, dict):
        raise InputError("%s: expected a mapping of scenario keys" % path)
    base = d.pop("extends", None)
    if base:
        merged = load_scenario_yaml(os.path.join(os.path.dirname(path), base))

        def lay(a, b):
            for k, v in b.items():
                a[k] = lay(a.get(k, {}), v) if isinstance(v, dict) and isinstance(a.get(k), dict) else v
            return a
        d = lay(merged, d)
    return d


def fit_lag_law(points):
    """points: (γ, steps, Δr m). Returns (c [m/s] = geometric mean of Δr·γ·steps over the cases
    with Δr ≥ LAG_FIT_MIN_M, log-log slope of Δr against γ·steps over those cases, their number,
    the spread of Δr·γ·steps (min, max))."""
    import numpy as np
    sel = [(g * n, e) for g, n, e in points if e >= LAG_FIT_MIN_M]
    if len(sel) < 2:
        return float("nan"), float("nan"), len(sel), (float("nan"), float("nan"))
    x = np.log([p[0] for p in sel])
    y = np.log([p[1] for p in sel])
    slope = float(np.polyfit(x, y, 1)[0])
    prods = np.array([p[0] * p[1] for p in sel])
    return float(np.exp(np.mean(np.log(prods)))), slope, len(sel), (float(prods.min()), float(prods.max()))


# ---------------------------------------------------------------- main

def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--limits-deg", default="170,120,170,120,170,120,170")
    args = ap.parse_args(argv)
    import time
    t0 = time.time()
    D = args.data
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # the source tree
    limits = [float(v) for v in args.limits_deg.split(",")]
    if not os.path.isdir(D):
        print("%s: no such data folder" % D, file=sys.stderr)
        return 2
    C = COL
    try:
        kq = plot_figures.load_run(os.path.join(D, "kinematic"), QP)
        kd = plot_figures.load_run(os.path.join(D, "kinematic"), DLS)
        ke = plot_figures.load_run(os.path.join(D, "kinematic"), EXACT)
        dq = plot_figures.load_run(os.path.join(D, "dynamic"), QP)
        dd = plot_figures.load_run(os.path.join(D, "dynamic"), DLS)
        sq = plot_figures.load_run(os.path.join(D, "dynamic_stiff"), QP)
        lq = plot_figures.load_run(os.path.join(D, "limit"), QP)
        ld = plot_figures.load_run(os.path.join(D, "limit"), DLS)
        sk = Sweep(os.path.join(D, "sweep_k", "sweep.csv"), (C["solver"], C["k"], C["err"], C["status"]))
        so = Sweep(os.path.join(D, "solvers", "sweep.csv"),
                   (C["solver"], C["H"], C["err"], C["peak"], C["ke"], C["ke_true"], C["margin"],
                    C["pos_viol"], C["vel_viol"], C["status"]))
        so_tkeys, so_timing = load_timing(os.path.join(D, "solvers", "sweep_timing.csv"))
        gm = Sweep(os.path.join(D, "gamma_mu", "sweep.csv"),
                   (C["gamma"], C["mu_p"], C["solver"], C["err"], C["peak"], C["status"]))
        dts = Sweep(os.path.join(D, "dt", "sweep.csv"),
                    (C["integrator"], C["solver"], C["dt"], C["err"], C["peak"], C["status"]))
        lag = Sweep(os.path.join(D, "lag", "sweep.csv"),
                    (C["gamma"], C["iterations"], C["err"], C["peak"], C["status"]))
        sdt = Sweep(os.path.join(D, "steps_dt", "sweep.csv"),
                    (C["iterations"], C["dt"], C["err"], C["peak"], C["status"]))
        pos = Sweep(os.path.join(D, "posture", "sweep.csv"),
                    ("initial_posture", C["err"], C["peak"], C["status"]))
        rsv = Sweep(os.path.join(D, "robot_servo", "sweep.csv"),
                    ("dynamic.stiffness_scale", "dynamic.delay_steps", C["solver"], C["err"], C["status"]))
        manifest = load_json(os.path.join(D, "manifest.json"))
        scen_files = manifest.get("scenarios", {})
        if not isinstance(scen_files, dict) or "kinematic" not in scen_files:
            raise InputError("%s: field scenarios.kinematic missing"
                             % os.path.join(D, "manifest.json"))
        scen = load_scenario_yaml(os.path.join(root, scen_files["kinematic"]))
        scen_robot = load_scenario_yaml(os.path.join(root, scen_files.get("dynamic", "")))
    except InputError as e:
        print(str(e), file=sys.stderr)
        return 2

    out = args.out
    figdir = os.path.join(out, "figures")
    os.makedirs(figdir, exist_ok=True)
    robot_label = "robot (LWR joint impedance)"

    # Figs. 4-7 and 9 of the paper.
    rc = plot_figures.main(["--kinematic", os.path.join(D, "kinematic"),
                            "--dynamic", os.path.join(D, "dynamic"),
                            "--limit", os.path.join(D, "limit"),
                            "--robot-label", robot_label,
                            "--out", figdir, "--limits-deg", args.limits_deg])
    if rc != 0:
        return rc

    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import LogLocator, LogFormatterSciNotation, FuncFormatter
    plt.rcParams.update({"font.size": 10, "axes.grid": True, "grid.alpha": 0.3,
                         "svg.hashsalt": "ikbench", "legend.fontsize": 9})
    written = []

    def save(fig, stem, sources, title):
        fig.tight_layout()
        plot_figures.save(fig, figdir, stem, written, sources, title)
        plt.close(fig)

    def log_axis(ax, which="y"):
        """Log scale first, then labelled ticks at 1, 2, 5 × 10^n (limits are set after this)."""
        axis = ax.yaxis if which == "y" else ax.xaxis
        (ax.set_yscale if which == "y" else ax.set_xscale)("log")
        axis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(FuncFormatter(lambda v, _: "%g" % v))
        axis.set_minor_locator(LogLocator(base=10, subs=(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0)))
        axis.set_minor_formatter(FuncFormatter(lambda v, _: ""))

    def rows_of(sw, solver=None):
        return [r for r in sw.rows if solver is None or sw.get(r, C["solver"]) == solver]

    # ---- Fig. 8: Δr vs k per (mode, solver), with the paper's 1 cm.
    series = {}
    for r in sk.rows:
        mode = sk.get(r, C["mode"]) if sk.has(C["mode"]) else "kinematic"
        series.setdefault((mode, sk.get(r, C["solver"])), []).append(
            (sk.get(r, C["k"], float), sk.get(r, C["err"], float), sk.get(r, C["status"])))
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

    # ---- Solvers (H = paper and mass): dot plots.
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

    # ---- Solve time per step (H = paper): dot plot, log scale set before anything else.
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

    # ---- γ × μp heatmap.
    cells = {}
    for r in rows_of(gm, QP):
        cells[(gm.get(r, C["gamma"], float), gm.get(r, C["mu_p"], float))] = (
            gm.get(r, C["err"], float), gm.get(r, C["status"]), gm.get(r, C["peak"], float))
    gammas = sorted({g for g, _ in cells})
    mus = sorted({m_ for _, m_ in cells})
    Z = np.full((len(gammas), len(mus)), np.nan)
    for (g, m_), (e, st, _) in cells.items():
        Z[gammas.index(g), mus.index(m_)] = e * 1e3

    def unstable(e, st):
        return st == "diverged" or not math.isfinite(e) or e > UNSTABLE_M

    ok = [(e, g, m_) for (g, m_), (e, st, _) in cells.items() if not unstable(e, st)]
    best = min(ok) if ok else None
    fig, ax = plt.subplots(figsize=(1.6 + 1.3 * len(mus), 1.6 + 0.7 * len(gammas)))
    for (g, m_), (e, st, _) in cells.items():
        if unstable(e, st):
            Z[gammas.index(g), mus.index(m_)] = np.nan   # drawn blank and hatched
    # does μp matter? per stable γ row, the largest relative spread of Δr across μp
    mu_spread = 0.0
    for gi in range(len(gammas)):
        row = [v for v in Z[gi] if math.isfinite(v)]
        if len(row) > 1 and min(row) > 0:
            mu_spread = max(mu_spread, (max(row) - min(row)) / min(row))
    mu_matters = mu_spread > 1e-6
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

    # ---- Δt sensitivity: qp-pdnn Euler/RK4 (linear axis) and DLS with its linear fit.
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

    # ---- Why 18.6 mm: the lag law Δr ≈ c / (γ · steps).
    lag_pts = [(lag.get(r, C["gamma"], float), lag.get(r, C["iterations"], float),
                lag.get(r, C["err"], float), lag.get(r, C["peak"], float), lag.get(r, C["status"]))
               for r in lag.rows]
    c_law, slope_law, n_law, spread_law = fit_lag_law([(g, n, e) for g, n, e, _, st in lag_pts
                                                       if st != "diverged"])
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

    # ---------------------------------------------------------- numbers and claims
    S = lambda run, key: run["summary"].get(C[key], float("nan"))  # noqa: E731
    claims = []

    def claim(text, paper, measured, verdict):
        claims.append((text, paper, measured, verdict))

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
    rd, rk, rs = S(dq, "err"), S(kq, "err"), S(sq, "err")
    rdd, rkd = S(dd, "err"), S(kd, "err")
    # robot/kinematic over the servo's stiffness and command delay (data/robot_servo)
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
    claim("robot's motion close to the simulated one", "not significantly larger (Fig. 8)",
          "QP Δr: LWR joint-impedance robot %s, stiff ideal servo %s, kinematic %s; DLS: robot %s, "
          "kinematic %s" % (mm(rd), mm(rs), mm(rk), mm(rdd), mm(rkd)),
          "%s at the scene's servo figures: robot/kinematic = %.2f (QP), %.1f (DLS); stiff servo %.3f (yes if "
          "≤ 1.1). The servo's stiffness (1000 N·m/rad), damping (0.7), delay (1 cycle) and encoder noise are "
          "estimates (ESTIMATE in models/kuka_lwr/scene_servo_published.xml), so this verdict is theirs; over "
          "the servo's stiffness and delay (data/robot_servo): %s"
          % ("yes" if rd / rk <= 1.1 and rdd / rkd <= 1.1 else "no", rd / rk, rdd / rkd, rs / rk, crossing))
    e1 = {i: [p for p in pts if abs(p[0] - 0.001) < 1e-9] for i, pts in dser.items()}
    if e1.get("euler") and e1.get("rk4"):
        ee, er = e1["euler"][0][1], e1["rk4"][0][1]
        claim("imprecision due to Euler integration", u"O(Δt) Euler error",
              "Δt = 1 ms: Euler %s, RK4 %s" % (mm(ee), mm(er)),
              "no: RK4/Euler = %.3f; it is the network lag (yes if RK4 halves Δr, ratio ≤ 0.5)"
              % (er / ee) if er / ee > 0.5 else "yes: RK4/Euler = %.3f (≤ 0.5)" % (er / ee))

    # ---- the numbers of "Why 18.6 mm"
    gam, mup, n_it = (float(scen.get("solver_params", {}).get(QP, {}).get("gamma", float("nan"))),
                      float(scen.get("mu_p", float("nan"))),
                      float(scen.get("solver_params", {}).get(QP, {}).get("iterations", 1)))
    sd_cells = {}
    for r in sdt.rows:
        sd_cells[(sdt.get(r, C["iterations"], float), sdt.get(r, C["dt"], float))] = (
            sdt.get(r, C["err"], float), sdt.get(r, C["peak"], float))
    sd_steps = sorted({k_[0] for k_ in sd_cells})
    sd_dts = sorted({k_[1] for k_ in sd_cells})
    ratios = []   # peak / Δr of every qp-pdnn case of the report's sweeps (diverged excluded)
    for sw, rows in ((lag, lag.rows), (sdt, sdt.rows), (pos, pos.rows), (gm, rows_of(gm, QP)),
                     (dts, rows_of(dts, QP)),
                     (sk, [r for r in rows_of(sk, QP) if not sk.has(C["mode"])
                           or sk.get(r, C["mode"]) == "kinematic"])):
        for r in rows:
            e, p_ = sw.get(r, C["err"], float), sw.get(r, C["peak"], float)
            if sw.get(r, C["status"]) != "diverged" and e > 0 and e <= UNSTABLE_M:
                ratios.append(p_ / e)
    need = PAPER_PEAK_M / PAPER_DR_M

    # ---------------------------------------------------------- document
    blocks = []  # ("h", level, text) ("p", text) ("img", path, caption) ("table", head, rows)
    H = lambda lv, t: blocks.append(("h", lv, t))  # noqa: E731
    P = lambda t: blocks.append(("p", t))  # noqa: E731
    IMG = lambda p, c: blocks.append(("img", p, c))  # noqa: E731
    TAB = lambda h, r: blocks.append(("table", h, r))  # noqa: E731

    H(1, "ikbench report: minimum-kinetic-energy IK (QP/PDNN) vs DLS on the KUKA LWR")
    P("Every number below is read from the CSV/JSON files the report's own runs and sweeps wrote "
      "to `%s/` (how it was produced, and its timings: appendix)." % os.path.relpath(D, out))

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

    import report_robots  # "Every solver on every robot", "Robust to singularities?"
    report_robots.sections(D, out, Sweep, load_timing, save, plt, np, H, P, IMG, TAB)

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
                blocks.append(("link", os.path.relpath(mp4, out), "video: %s" % os.path.basename(mp4)))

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

    # Markdown
    md = []
    for b in blocks:
        if b[0] == "h":
            md.append("#" * b[1] + " " + b[2] + "\n")
        elif b[0] == "p":
            md.append(b[1] + "\n")
        elif b[0] == "img":
            md.append("![%s](%s)\n\n*%s*\n" % (alt_of(b), b[1], b[2]))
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
                      % (html.escape(b[1]), html.escape(alt_of(b)), inline(b[2])))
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
