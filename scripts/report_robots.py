"""The report's robot sections (called by report.py): "Every solver on every robot" (the
figure-eight of scenarios/<robot>/figure8.yaml) and "Robust to singularities?" (scenarios/<robot>/
reach.yaml: 5 cm beyond the stretched reach and back), from the sweeps `ikbench report` wrote to
DATA/robot_<robot>/, DATA/solvers/ (the LWR) and DATA/reach_<robot>/, and the reach traces in
DATA/reach/<robot>/<solver>/trace.csv."""
import math
import os

from plot_figures import InputError, color_of

ROBOTS = [("kuka_lwr", "KUKA LWR"), ("kuka_iiwa14", "KUKA iiwa 14"), ("franka_panda", "Franka Panda"),
          ("ur5e", "UR5e")]
REF = "pinv"                       # the unbounded pseudo-inverse the paper's claim is against
CANDIDATES = ["qp-exact", "qp-pdnn", "dls"]
ROBUST_FACTOR = 0.5                # "more robust": peak |θ̇ᵢ|/θ̇maxᵢ ≤ this × pinv's, on every robot
TRACE_SOLVERS = ["pinv", "dls", "qp-exact", "qp-pdnn"]


def _rows(sweep, timing, solver_filter=None):
    """{solver: (row, (mean ns, p99 ns))} of a sweep (rows with H other than 'paper' skipped)."""
    out = {}
    tkeys, tmap = timing
    for r in sweep.rows:
        if sweep.has("H") and sweep.get(r, "H") not in ("paper", ""):
            continue
        sn = sweep.get(r, "solver")
        key = tuple(r[sweep.col(k)] if sweep.has(k) else "" for k in tkeys)
        out[sn] = (r, tmap.get(key, (float("nan"), float("nan"))))
    return out


def _trace(path):
    import numpy as np
    if not os.path.isfile(path):
        raise InputError("%s: missing (ikbench report writes it)" % path)
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    dq = [i for i, h in enumerate(header) if h.startswith("dq")]
    if not dq or data.shape[1] != len(header):
        raise InputError("%s: no dq columns or ragged rows" % path)
    return data[:, 0], np.linalg.norm(data[:, dq], axis=1)


def sections(D, out, Sweep, load_timing, save, plt, np, H, P, IMG, TAB):
    fig_rows = {}
    H(2, "Every solver on every robot")
    P("Every solver of `ikbench list` on each robot's figure-eight (`scenarios/<robot>/figure8.yaml`, "
      "60 s; the LWR's row is the paper's scenario from the solvers sweep, H = paper). Δr and peak: "
      "eq. 31's error; KE: ½θ̇ᵀHθ̇ with the scenario's H; margin: the closest any joint came to a "
      "position limit; solve time: wall clock, shared machine.")
    table = []
    for robot, name in ROBOTS:
        folder = "solvers" if robot == "kuka_lwr" else "robot_" + robot
        sw = Sweep(os.path.join(D, folder, "sweep.csv"))
        rows = _rows(sw, load_timing(os.path.join(D, folder, "sweep_timing.csv")))
        fig_rows[robot] = (sw, rows)
        for sn, (r, tm) in rows.items():
            table.append([name, sn, "%.3f" % (sw.get(r, "mean_error_m", float) * 1e3),
                          "%.3f" % (sw.get(r, "max_error_m", float) * 1e3),
                          "%.4f" % sw.get(r, "mean_kinetic_energy", float),
                          "%.2f" % math.degrees(sw.get(r, "min_limit_margin_rad", float)),
                          "%.0f" % tm[0], sw.get(r, "status")])
    TAB(["robot", "solver", "Δr [mm]", "peak [mm]", "mean KE [J]", "margin [deg]", "solve ns mean",
         "status"], table)
    solvers = list(fig_rows["kuka_lwr"][1].keys())
    fig, axes = plt.subplots(2, len(ROBOTS), figsize=(13, 8.5), sharey="row")
    for col, (robot, name) in enumerate(ROBOTS):
        sw, rows = fig_rows[robot]
        xs = np.arange(len(solvers))
        for row_i, (key, scale, label) in enumerate([("mean_error_m", 1e3, "Δr [mm] (log)"),
                                                    ("mean_kinetic_energy", 1, "mean KE [J]")]):
            ax = axes[row_i][col]
            ys = [sw.get(rows[s][0], key, float) * scale if s in rows else float("nan") for s in solvers]
            if row_i == 0:
                ax.set_yscale("log")
            else:
                ax.set_ylim(0, 1.15 * max(sw_.get(rows_[s][0], key, float) for sw_, rows_ in fig_rows.values()
                                          for s in solvers if s in rows_))
            for x, s, y in zip(xs, solvers, ys):
                ax.plot([x], [y], "o", color=color_of(s), markersize=7)
            ax.set_xticks(xs)
            ax.set_xticklabels(solvers, rotation=60, ha="right", fontsize=7)
            ax.set_xlim(-0.6, len(solvers) - 0.4)
            if row_i == 0:
                ax.set_title(name)
            if col == 0:
                ax.set_ylabel(label)
    fig.suptitle("Every solver on every robot: Δr of eq. 31 and mean kinetic energy on each robot's figure-eight")
    save(fig, "fig15_robots", [os.path.join(D, "robot_ur5e", "sweep.csv")], "robots")
    IMG("figures/fig15_robots.png", "Δr (top, log) and mean ½θ̇ᵀHθ̇ (bottom) per solver, one column "
        "per robot (same solvers and colours in every panel).")

    H(2, "Robust to singularities?")
    P("The paper's title claim: the QP \"is more robust to singularities\" than pseudo-inverse "
      "methods. `scenarios/<robot>/reach.yaml` drives the flange along a ray from the shoulder to "
      "5 cm beyond the arm's stretched reach R and back (8 s; R from the kinematics: the largest "
      "shoulder-to-flange distance within the joint ranges, shoulder = joint 2's anchor at θ = 0). "
      "Per solver and robot: peak max θ̇ᵢ/θ̇maxᵢ (absolute values) (1 = at a velocity limit), peak ‖θ̈‖, Δr while the "
      "target is reachable and while it is not (no solver can do better outside than the "
      "overshoot, ≤ 5 cm), rows beyond a velocity limit.")
    reach = {}
    table = []
    for robot, name in ROBOTS:
        sw = Sweep(os.path.join(D, "reach_" + robot, "sweep.csv"))
        rows = _rows(sw, load_timing(os.path.join(D, "reach_" + robot, "sweep_timing.csv")))
        reach[robot] = {sn: (sw.get(r, "peak_joint_speed_ratio", float),
                             sw.get(r, "peak_joint_acceleration", float),
                             sw.get(r, "mean_error_reachable_m", float),
                             sw.get(r, "mean_error_unreachable_m", float),
                             sw.get(r, "velocity_limit_violations", int), sw.get(r, "status"))
                        for sn, (r, _) in rows.items()}
        for sn, v in reach[robot].items():
            table.append([name, sn, "%.2f" % v[0], "%.3g" % v[1], "%.2f" % (v[2] * 1e3),
                          "%.2f" % (v[3] * 1e3), "%d" % v[4], v[5]])
    TAB(["robot", "solver", "peak max θ̇ᵢ/θ̇maxᵢ", "peak ‖θ̈‖ [rad/s²]", "Δr reachable [mm]",
         "Δr unreachable [mm]", "vel viol rows", "status"], table)
    verdicts = []
    for c in CANDIDATES:
        ratios = [(name, reach[r][c][0] / reach[r][REF][0]) for r, name in ROBOTS
                  if c in reach[r] and REF in reach[r] and reach[r][REF][0] > 0]
        yes = bool(ratios) and all(x <= ROBUST_FACTOR for _, x in ratios)
        verdicts.append([c, ", ".join("%s %.3g" % (n, x) for n, x in ratios),
                         "**yes**" if yes else "**no**"])
    P("**Verdict** (rule: a solver is more robust to the stretched-arm singularity than `pinv` if "
      "its peak max θ̇ᵢ/θ̇maxᵢ on reach is ≤ %g × pinv's on every robot; the ratios per robot):"
      % ROBUST_FACTOR)
    TAB(["solver", "peak speed ratio / pinv's, per robot", "more robust than pinv?"], verdicts)

    fig, axes = plt.subplots(1, len(ROBOTS), figsize=(13, 4.2), sharey=True)
    srcs = []
    for ax, (robot, name) in zip(axes, ROBOTS):
        ax.set_yscale("log")
        for s in TRACE_SOLVERS:
            path = os.path.join(D, "reach", robot, s, "trace.csv")
            srcs.append(path)
            t, speed = _trace(path)
            keep = t >= 0
            ax.plot(t[keep], np.maximum(speed[keep], 1e-4), color=color_of(s), linewidth=1, label=s)
        ax.set_title(name)
        ax.set_xlabel("t [s]")
        ax.set_xlim(0, 8)
    axes[0].set_ylabel("‖θ̇‖ [rad/s] (log, floor 1e-4)")
    axes[0].legend(loc="upper left", fontsize=8)
    fig.suptitle("Robust to singularities? ‖θ̇‖ on reach (out to 5 cm beyond the reach at t = 4 s, and back)")
    save(fig, "fig16_reach_speed", srcs, "reach speed")
    IMG("figures/fig16_reach_speed.png", "‖θ̇‖ over time on reach, one panel per robot: the "
        "target leaves the reach around t = 4 s.")
