#!/usr/bin/python3
"""Figures 4-7 and 9 of the paper from `ikbench run` output folders.

    plot_figures.py --kinematic DIR [--dynamic DIR2] [--limit DIR3] --out FIGDIR
                    [--limits-deg 170,120,170,120,170,120,170]
                    [--qp-solver qp-pdnn] [--dls-solver dls]

DIR and DIR2 are run folders (DIR/<solver>/trace.csv and summary.json, docs/getting-started.md "What a run writes").
With --limit, Fig. 9 is drawn from DIR3's runs (a scenario whose joints reach their limits)
instead of DIR's. Importable: scripts/report.py calls main() and load_run() (cached per trace).
Writes FIGDIR/fig{4,5,6,7,9}_*.{png,svg} and FIGDIR/figures.json (each file and the traces it
was drawn from). Every file is written under a temporary name and renamed. Bad input (missing
folder or file, wrong header, non-numeric data) prints one line naming the file on stderr and
exits with status 2 before any figure is written.

Runs with Debian's python3 (numpy, matplotlib 3.6), not the pyenv one.
"""

import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figure_check  # noqa: E402

REQUIRED_COLUMNS = (["t"] + ["q%d" % i for i in range(1, 8)] + ["dq%d" % i for i in range(1, 8)]
                    + ["x", "y", "z", "xd", "yd", "zd", "err", "ke"])

# One colour per solver, shared by every figure (and by the report). "robot" runs (dynamic
# mode) use their solver's colour with a dashed line.
SOLVER_COLORS = {
    "qp-pdnn": "#d62728",       # red
    "qp-exact": "#ff7f0e",      # orange
    "dls": "#1f77b4",           # blue
    "pinv": "#17becf",          # cyan
    "transpose": "#8c564b",     # brown
    "rtk": "#9467bd",           # purple
    "nullspace-ke": "#2ca02c",  # green
    "kdl-pinv": "#e377c2",      # pink
    "kdl-wdls": "#7f7f7f",      # grey
    "kdl-nso": "#bcbd22",       # olive
}
DESIRED_COLOR = "#000000"
ROBOT_STYLE = "--"
MAX_POINTS = 6000   # per plotted line (SVG size); 62 000-row traces are strided


class InputError(Exception):
    pass


def color_of(solver):
    return SOLVER_COLORS.get(solver, "#444444")


def label_of(solver, robot=False):
    names = {"qp-pdnn": "QP (qp-pdnn)", "qp-exact": "QP (qp-exact)", "dls": "DLS (dls)",
             "rtk": "DLS (rtk)"}
    name = names.get(solver, solver)
    if robot:
        return name + " " + (robot if isinstance(robot, str) else "robot (dynamic)")
    return name + " kinematic"


_RUN_CACHE = {}


def load_run(run_dir, solver):
    """Returns dict with columns (numpy arrays), summary and the trace path (cached)."""
    key = (os.path.abspath(run_dir), solver)
    if key not in _RUN_CACHE:
        _RUN_CACHE[key] = _load_run(run_dir, solver)
    return _RUN_CACHE[key]


def _load_run(run_dir, solver):
    import numpy as np
    if not os.path.isdir(run_dir):
        raise InputError("%s: no such run folder" % run_dir)
    sdir = os.path.join(run_dir, solver)
    trace = os.path.join(sdir, "trace.csv")
    summary_path = os.path.join(sdir, "summary.json")
    if not os.path.isfile(trace):
        raise InputError("%s: missing (run `ikbench run ... --solver %s --out %s`)"
                         % (trace, solver, run_dir))
    try:
        with open(trace, "r", encoding="utf-8") as f:
            header = f.readline().strip().split(",")
    except OSError as e:
        raise InputError("%s: cannot read: %s" % (trace, e.strerror))
    if header[:len(REQUIRED_COLUMNS)] != REQUIRED_COLUMNS:
        raise InputError("%s: wrong header %r, expected it to start with %s"
                         % (trace, ",".join(header)[:80], ",".join(REQUIRED_COLUMNS)))
    try:
        data = np.loadtxt(trace, delimiter=",", skiprows=1, ndmin=2)
    except (ValueError, OSError) as e:
        raise InputError("%s: unreadable data: %s" % (trace, str(e).splitlines()[0][:120]))
    if data.shape[0] < 2 or data.shape[1] != len(header):
        raise InputError("%s: %d data rows of %d columns, expected >= 2 rows of %d columns"
                         % (trace, data.shape[0], data.shape[1] if data.ndim == 2 else 0,
                            len(header)))
    if not np.all(np.isfinite(data)):
        raise InputError("%s: non-finite values" % trace)
    cols = {name: data[:, i] for i, name in enumerate(header)}
    try:
        with open(summary_path, "r", encoding="utf-8") as f:
            summary = json.load(f)
    except OSError:
        raise InputError("%s: missing" % summary_path)
    except ValueError as e:
        raise InputError("%s: not JSON: %s" % (summary_path, e))
    k = summary.get("k") if isinstance(summary, dict) else None
    if not isinstance(k, (int, float)) or not (k > 0) or math.isinf(k):
        raise InputError("%s: field k missing or not a positive number" % summary_path)
    return {"solver": solver, "cols": cols, "summary": summary, "trace": trace,
            "q": data[:, 1:8]}


ZOOM_S = 0.3   # half-width of Fig. 9's zooms, s


def limit_approach(run, limits_deg, tol_deg=0.01):
    """The joint that comes closest to its limit, the first step (t >= 0 if any) within tol_deg of
    that closest approach, its margin, the limit's sign, and brake_s: from the strongest
    deceleration of that joint in the ZOOM_S before that step, the time its speed (joint_speed)
    takes to fall to 10 % of the speed there."""
    import numpy as np
    q, c = run["q"], run["cols"]
    lim = np.radians(np.array(limits_deg))
    margin = lim[None, :] - np.abs(q)
    j = int(np.unravel_index(np.argmin(margin), margin.shape)[1])
    closest = margin[:, j].min()
    near = np.nonzero((margin[:, j] <= closest + np.radians(tol_deg)) & (c["t"] >= 0))[0]
    if not len(near):
        near = np.nonzero(margin[:, j] <= closest + np.radians(tol_deg))[0]
    i = int(near[0])
    t = c["t"]
    v = joint_speed(run, j)
    # braking starts at the strongest deceleration in the ZOOM_S before the reach time
    i0 = int(np.searchsorted(t, t[i] - ZOOM_S))
    dv = np.diff(v[i0:i + 2]) if i + 2 > i0 + 1 else np.array([0.0])
    ib = i0 + int(np.argmin(dv)) if len(dv) else i
    brake = float("nan")
    if abs(v[ib]) > 0:
        low = np.nonzero(np.abs(v[ib:]) <= 0.1 * abs(v[ib]))[0]
        if len(low):
            brake = float(t[ib + low[0]] - t[ib])
    return {"joint": j + 1, "index": i, "t": float(t[i]),
            "margin_deg": float(np.degrees(margin[i, j])),
            "limit_deg": float(np.sign(q[i, j]) or 1.0) * float(limits_deg[j]), "brake_s": brake}


def joint_speed(run, j):
    """θ̇_j as the robot moved: the difference of θ_j between rows over Δt (the trace's dq is the
    solver's output, which a clamp may override), in deg/s; the last row repeats."""
    import numpy as np
    q = np.degrees(run["q"][:, j])
    v = np.diff(q) / np.diff(run["cols"]["t"])
    return np.append(v, v[-1])


def stride_of(n):
    return max(1, int(math.ceil(n / MAX_POINTS)))


def save(fig, out_dir, stem, written, sources, title):
    """Checks the figure (figure_check.problems; a fault raises InputError naming it), then
    writes stem.png and stem.svg."""
    found = figure_check.problems(fig)
    if found:
        raise InputError("%s: figure %s: %s" % (os.path.join(out_dir, stem + ".png"), title,
                                                "; ".join(found)))
    for ext in ("png", "svg"):
        final = os.path.join(out_dir, "%s.%s" % (stem, ext))
        tmp = os.path.join(out_dir, ".%s.tmp.%d.%s" % (stem, os.getpid(), ext))
        try:
            fig.savefig(tmp, dpi=120, format=ext, metadata={"Date": None} if ext == "svg" else None)  # no date: same data, same bytes
            os.replace(tmp, final)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
        written.append({"file": os.path.basename(final), "figure": title,
                        "sources": [os.path.relpath(s, out_dir) for s in sources]})


def main(argv):
    args = _arguments(argv)
    try:
        limits = [float(v) for v in args.limits_deg.split(",")]
        if len(limits) != 7 or not all(0 < v < 1e6 for v in limits):
            raise ValueError
    except ValueError:
        print("--limits-deg: %r: expected 7 positive numbers, e.g. 170,120,170,120,170,120,170"
              % args.limits_deg, file=sys.stderr)
        return 2

    try:
        qp, dls, exact, robot, lim_qp, lim_dls = _runs(args)
    except InputError as e:
        print(str(e), file=sys.stderr)
        return 2

    out_dir = args.out
    try:
        os.makedirs(out_dir, exist_ok=True)
        probe = os.path.join(out_dir, ".plot_figures.probe.%d" % os.getpid())
        with open(probe, "w"):
            pass
        os.unlink(probe)
    except OSError as e:
        print("%s: cannot write figures here: %s" % (out_dir, e.strerror), file=sys.stderr)
        return 2

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"font.size": 10, "axes.grid": True, "grid.alpha": 0.3,
                         "svg.hashsalt": "ikbench", "legend.fontsize": 9})

    written = []
    fig4_desired(out_dir, written, qp)
    period = math.pi / float(qp["summary"]["k"])
    fig5_kinetic_energy(out_dir, written, [qp, dls] + ([exact] if exact is not None else []), period)
    fig6_first_period(out_dir, written, qp, dls, period)
    fig7_error(out_dir, written, qp, dls, robot, args.robot_label)
    picked = fig9_joint_limit(out_dir, written, lim_qp, lim_dls, limits)

    index = {"figures": written, "fig9_joints": picked, "limits_deg": limits}
    final = os.path.join(out_dir, "figures.json")
    tmp = os.path.join(out_dir, ".figures.json.tmp.%d" % os.getpid())
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(index, f, indent=2)
        f.write("\n")
    os.replace(tmp, final)
    return 0


def _arguments(argv):
    """The command line (the module docstring's usage)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--kinematic", required=True, help="run folder of the kinematic scenario")
    ap.add_argument("--dynamic", help="run folder of the dynamic (\"robot\") scenario")
    ap.add_argument("--limit", help="run folder drawn in Fig. 9 (default: --kinematic)")
    ap.add_argument("--out", required=True, help="folder for the figures")
    ap.add_argument("--limits-deg", default="170,120,170,120,170,120,170",
                    help="joint position limits |q_i| <= L_i, degrees, 7 values")
    ap.add_argument("--qp-solver", default="qp-pdnn")
    ap.add_argument("--dls-solver", default="dls")
    ap.add_argument("--exact-solver", default="qp-exact",
                    help="drawn in Fig. 5 too when the kinematic folder has it")
    ap.add_argument("--robot-label", default="robot (dynamic)",
                    help="what the dynamic run is called in Fig. 7")
    return ap.parse_args(argv)


def _runs(args):
    """The kinematic QP, DLS and (if its folder exists) exact QP runs, the dynamic QP run (or
    None) and the two runs of Fig. 9 (--limit's, else the kinematic ones)."""
    qp = load_run(args.kinematic, args.qp_solver)
    dls = load_run(args.kinematic, args.dls_solver)
    exact = (load_run(args.kinematic, args.exact_solver)
             if os.path.isdir(os.path.join(args.kinematic, args.exact_solver)) else None)
    robot = load_run(args.dynamic, args.qp_solver) if args.dynamic else None
    if args.limit:
        lim_qp, lim_dls = load_run(args.limit, args.qp_solver), load_run(args.limit, args.dls_solver)
    else:
        lim_qp, lim_dls = qp, dls
    return qp, dls, exact, robot, lim_qp, lim_dls


def line(ax, run, x, y, robot_run=False, **kw):
    """A run's line, strided to MAX_POINTS, in its solver's colour (dashed: a robot run)."""
    s = stride_of(len(x))
    kw.setdefault("color", color_of(run["solver"]))
    kw.setdefault("linestyle", ROBOT_STYLE if robot_run else "-")
    kw.setdefault("label", label_of(run["solver"], robot_run))
    kw.setdefault("linewidth", 1.2)
    ax.plot(x[::s], y[::s], **kw)


def _plane(ax, a, b):
    """An equal-aspect a-b projection: its labels and title."""
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("%s [m]" % a)
    ax.set_ylabel("%s [m]" % b)
    ax.set_title("%s%s plane" % (a.upper(), b.upper()))


def _legend_below(fig, ax):
    """The legend of ax under the whole figure, in one row."""
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), frameon=False)


def fig4_desired(out_dir, written, qp):
    """Fig. 4: desired trajectory, XY and XZ projections."""
    import matplotlib.pyplot as plt
    c = qp["cols"]
    m = c["t"] >= 0
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    for ax, (a, b) in zip(axes, (("x", "y"), ("x", "z"))):
        s = stride_of(m.sum())
        ax.plot(c[a + "d"][m][::s], c[b + "d"][m][::s], color=DESIRED_COLOR, linewidth=1.4,
                label="desired $r_d(t)$, eq. 29")
        ax.plot(c[a + "d"][m][0], c[b + "d"][m][0], "o", color=DESIRED_COLOR, markersize=5,
                label="$r_d(0)$")
        _plane(ax, a, b)
    _legend_below(fig, axes[0])
    fig.suptitle("Paper Fig. 4: projections of the desired trajectory on the XY and XZ planes"
                 " (k = %g 1/s)" % qp["summary"]["k"])
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    save(fig, out_dir, "fig4_desired", written, [qp["trace"]], "Fig. 4")
    plt.close(fig)


def fig5_kinetic_energy(out_dir, written, runs, period):
    """Fig. 5: kinetic energy over the first period, with each run's mean over [0, T]."""
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(10, 4.8))
    for run in runs:
        c = run["cols"]
        m = (c["t"] >= 0) & (c["t"] <= period + 1e-9)
        mean = run["summary"].get("mean_kinetic_energy", float("nan"))
        line(ax, run, c["t"][m], c["ke"][m],
             label=label_of(run["solver"]) + u", mean over T = %.4f J" % mean)
        ax.axhline(mean, color=color_of(run["solver"]), linestyle=":", linewidth=1.0)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"kinetic energy $\frac{1}{2}\dot\theta^T H \dot\theta$ [J] (scenario H)")
    ax.set_xlim(0, period)
    ax.set_ylim(0, 1.3 * ax.get_ylim()[1])
    ax.legend(loc="upper center", ncol=2)
    ax.set_title(u"Paper Fig. 5: kinetic energy over the first period t ∈ [0, π/k]; dotted: "
                 u"mean over [0, T]")
    fig.tight_layout()
    save(fig, out_dir, "fig5_kinetic_energy", written, [r["trace"] for r in runs], "Fig. 5")
    plt.close(fig)


def fig6_first_period(out_dir, written, qp, dls, period):
    """Fig. 6: first period, XY and XZ."""
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.8))
    for ax, (a, b) in zip(axes, (("x", "y"), ("x", "z"))):
        c = qp["cols"]
        m = (c["t"] >= 0) & (c["t"] <= period + 1e-9)
        ax.plot(c[a + "d"][m], c[b + "d"][m], color=DESIRED_COLOR, linewidth=5, alpha=0.25,
                label="desired", solid_capstyle="round")
        for run in (qp, dls):
            c = run["cols"]
            m = (c["t"] >= 0) & (c["t"] <= period + 1e-9)
            line(ax, run, c[a][m], c[b][m])
        _plane(ax, a, b)
    _legend_below(fig, axes[0])
    fig.suptitle(u"Paper Fig. 6: first period of the end-effector path, t ∈ [0, π/k] = "
                 "[0, %.2f s]" % period)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    save(fig, out_dir, "fig6_first_period", written, [qp["trace"], dls["trace"]], "Fig. 6")
    plt.close(fig)


def fig7_error(out_dir, written, qp, dls, robot, robot_label):
    """Fig. 7: error norm against time (and, with a dynamic run, robot − kinematic below)."""
    import matplotlib.pyplot as plt
    import numpy as np
    sources = [qp["trace"], dls["trace"]]
    runs = [(qp, False), (dls, False)]
    if robot is not None:
        runs.append((robot, True))
        sources.append(robot["trace"])
        fig, (ax, axd) = plt.subplots(2, 1, figsize=(10, 6.2), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 1.3]})
    else:
        fig, ax = plt.subplots(figsize=(10, 4.6))
        axd = None
    lows = []
    for run, is_robot in runs:
        c = run["cols"]
        m = c["t"] >= 0
        err_mm = np.maximum(c["err"][m] * 1e3, 1e-6)
        lows.append(np.percentile(err_mm, 1))
        # The robot run lies on top of its kinematic twin: thin dashes over a wide pale line.
        style = {"linewidth": 1.0} if is_robot else {"linewidth": 2.2, "alpha": 0.55}
        line(ax, run, c["t"][m], err_mm, robot_run=is_robot,
             label=label_of(run["solver"], robot_label if is_robot else False) + u", Δr = %.2f mm"
             % (run["summary"].get("mean_error_m", float("nan")) * 1e3), **style)
    ax.set_yscale("log")
    ax.set_ylim(bottom=10 ** math.floor(math.log10(max(min(lows), 1e-6))))
    ax.set_ylabel(u"‖r − r_d‖ [mm] (log)")
    ax.set_xlim(left=0)
    ax.legend(loc="best")
    ax.set_title("Paper Fig. 7: end-effector position error against time"
                 + ("" if robot is not None else " (no dynamic run given)"))
    if axd is not None:
        _robot_difference(axd, qp, robot)
        axd.set_xlabel("t [s]")
    else:
        ax.set_xlabel("t [s]")
    fig.tight_layout()
    save(fig, out_dir, "fig7_error", written, sources, "Fig. 7")
    plt.close(fig)


def _robot_difference(axd, qp, robot):
    """Fig. 7's lower panel: the robot run's error minus the kinematic run's, where their times
    match."""
    import numpy as np
    ck, cr = qp["cols"], robot["cols"]
    mk, mr = ck["t"] >= 0, cr["t"] >= 0
    n = min(mk.sum(), mr.sum())
    if np.allclose(ck["t"][mk][:n], cr["t"][mr][:n]):
        d = (cr["err"][mr][:n] - ck["err"][mk][:n]) * 1e3
        line(axd, robot, cr["t"][mr][:n], d, robot_run=True,
             label=u"%s: robot − kinematic" % label_of(robot["solver"], False).split(" kin")[0])
        axd.axhline(0, color="0.3", linewidth=0.8)
        lim_d = np.percentile(np.abs(d), 99.5) * 1.6   # the first steps' transient clipped
        if lim_d > 0:
            axd.set_ylim(-lim_d, lim_d)
        axd.set_ylabel(u"Δ error [mm]")
        axd.legend(loc="upper right")


def fig9_joint_limit(out_dir, written, lim_qp, lim_dls, limits):
    """Fig. 9: the joint closest to its limit, per solver: the whole run, then ±ZOOM_S around the
    time it reaches its closest approach (θ and θ̇), with that time marked in every panel. Returns
    each solver's joint, limit, closest margin, time and braking time (figures.json)."""
    import matplotlib.pyplot as plt
    fig, grid = plt.subplots(3, 2, figsize=(12, 10), gridspec_kw={"height_ratios": [1, 1, 1]})
    picked = []
    for col, run in enumerate((lim_qp, lim_dls)):
        picked.append(_fig9_column(grid[0, col], grid[1, col], grid[2, col], run, limits))
    fig.suptitle("Paper Fig. 9: the joint closest to its limit, QP (joint %d) vs DLS (joint %d); "
                 "dotted: the time it reaches the limit" % (picked[0]["joint"], picked[1]["joint"]))
    fig.tight_layout()
    save(fig, out_dir, "fig9_joint_limit", written, [lim_qp["trace"], lim_dls["trace"]], "Fig. 9")
    plt.close(fig)
    return picked


def _fig9_column(ax, axz, axv, run, limits):
    """One solver's column of Fig. 9: the whole run (ax), the zoom on θ (axz) and on θ̇ (axv)."""
    import numpy as np
    lb = limit_approach(run, limits)
    j, t_reach, L, _ = _reach(run, lb)
    qj = np.degrees(run["q"][:, j])
    vj = joint_speed(run, j)
    _fig9_whole_run(ax, run, lb, qj)
    _fig9_zoom(axz, axv, run, lb, qj, vj)
    return {"solver": run["solver"], "joint": j + 1, "limit_deg": L,
            "min_margin_deg": lb["margin_deg"], "t_s": float(t_reach), "brake_s": lb["brake_s"]}


def _reach(run, lb):
    """limit_approach's joint (0-based), the time it reaches its closest approach, its limit and
    the limit's sign."""
    j, L = lb["joint"] - 1, lb["limit_deg"]
    return j, run["cols"]["t"][lb["index"]], L, 1.0 if L > 0 else -1.0


def _fig9_whole_run(ax, run, lb, qj):
    """Fig. 9's top panel: θ over the whole run, the limit and the time it is reached."""
    c = run["cols"]
    j, t_reach, L, sign = _reach(run, lb)
    line(ax, run, c["t"], qj, label=u"θ%d" % (j + 1))
    ax.axhline(L, color="k", linestyle="--", linewidth=1.2, label="limit %+g°" % L)
    ax.axvline(t_reach, color="k", linestyle=":", linewidth=1.0,
               label=u"reaches %.2f° from the limit at t = %.3f s" % (lb["margin_deg"], t_reach))
    lo, hi = min(qj.min(), L), max(qj.max(), L)
    pad = 0.08 * (hi - lo if hi > lo else 1.0)
    if sign > 0:   # room for the legend on the side of the limit
        ax.set_ylim(lo - pad, hi + 4 * pad)
    else:
        ax.set_ylim(lo - 4 * pad, hi + pad)
    ax.set_xlabel("t [s] (t < 0: approach)")
    ax.set_ylabel(u"θ%d [deg]" % (j + 1))
    ax.set_title(u"%s: joint %d, whole run" % (label_of(run["solver"]), j + 1))
    ax.legend(loc="upper left" if sign > 0 else "lower left", ncol=2, fontsize=8)


def _fig9_zoom(axz, axv, run, lb, qj, vj):
    """Fig. 9's zooms: θ (axz) and θ̇ (axv) within ZOOM_S of the time the limit is reached."""
    c = run["cols"]
    j, t_reach, L, sign = _reach(run, lb)
    w = (c["t"] >= t_reach - ZOOM_S) & (c["t"] <= t_reach + ZOOM_S)
    axz.plot(c["t"][w], qj[w], color=color_of(run["solver"]), linewidth=1.5,
             label=u"θ%d (every step)" % (j + 1))
    axz.axhline(L, color="k", linestyle="--", linewidth=1.2, label="limit %+g°" % L)
    zl, zh = min(qj[w].min(), L), max(qj[w].max(), L)
    zp = 0.08 * (zh - zl if zh > zl else 1.0)
    axz.set_ylim(zl - zp, zh + zp)
    axz.set_ylabel(u"θ%d [deg]" % (j + 1))
    axz.set_title(u"zoom: t = %.3f ± %g s" % (t_reach, ZOOM_S))
    axz.legend(loc="lower center" if sign > 0 else "upper center", fontsize=8)
    axv.plot(c["t"][w], vj[w], color=color_of(run["solver"]), linewidth=1.5,
             label=r"$\dot\theta_%d = \Delta\theta_%d/\Delta t$; falls to 10 %% in %.0f ms from "
             r"its strongest braking" % (j + 1, j + 1, lb["brake_s"] * 1e3))
    axv.axhline(0, color="0.3", linewidth=0.8)
    axv.set_ylabel(r"$\dot\theta_%d$ [deg/s]" % (j + 1))
    axv.set_xlabel("t [s]")
    axv.legend(loc="best", fontsize=8)
    for a_ in (axz, axv):
        a_.set_xlim(t_reach - ZOOM_S, t_reach + ZOOM_S)
        a_.axvline(t_reach, color="k", linestyle=":", linewidth=1.0)


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except InputError as e:
        print(str(e), file=sys.stderr)
        sys.exit(2)
