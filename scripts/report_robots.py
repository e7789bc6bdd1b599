"""The report's robot sections (called by report.py): "Every solver on every robot" (the
figure-eight of scenarios/<robot>/figure8.yaml) and "Robust to singularities?" (scenarios/<robot>/
reach.yaml: 5 cm beyond the stretched reach and back; wrist.yaml: through the wrist alignment), from
the sweeps `ikbench report` wrote to DATA/robot_<robot>/, DATA/solvers/ (the LWR),
DATA/reach_<robot>/ and DATA/wrist_<robot>/, and the traces in DATA/<path>/<robot>/<solver>/; and
"Pose reaching" (scenarios/<robot>/pose_reaching.yaml, 1000 queries) from DATA/pose_reaching_<robot>/
beside TRAC-IK's published figures."""
import csv
import json
import math
import os

from plot_figures import InputError, color_of
from pose_reaching_table import PUBLISHED

ROBOTS = []        # (robot, title), from DATA/robots.json (ikbench report: the robots of models/)
FIGURE8 = {}       # robot -> the sweep folder of its figure-eight row ("solvers" for the paper's robot)
REF = "pinv"                       # the unbounded pseudo-inverse the paper's claim is against
CANDIDATES = ["qp-exact", "qp-pdnn", "dls"]
ROBUST_FACTOR = 0.5                # "more robust": peak |θ̇ᵢ|/θ̇maxᵢ ≤ this × pinv's, on every robot
TRACE_SOLVERS = ["pinv", "dls", "qp-exact", "qp-pdnn"]
NOT_OK_TIMES = ["time_degraded_s", "time_max_iter_s", "time_infeasible_s", "time_diverged_s"]
# The singular paths (scenarios/<robot>/<path>.yaml, sweeps DATA/<path>_<robot>/, traces
# DATA/<path>/<robot>/): a title and the path's error columns (header, metric, scale, format).
SINGULAR_PATHS = {
    "reach": ("reach: 5 cm beyond the stretched reach and back",
              [("Δr reachable [mm]", "mean_error_reachable_m", 1e3, "%.2f"),
               ("Δr unreachable [mm]", "mean_error_unreachable_m", 1e3, "%.2f")]),
    "wrist": ("wrist: through the wrist alignment and back (pose task)",
              [("Δr [mm]", "mean_error_m", 1e3, "%.3f"),
               ("rotation error mean [mrad]", "mean_rotation_error_rad", 1e3, "%.3f"),
               ("max [mrad]", "max_rotation_error_rad", 1e3, "%.3f")]),
}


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
    with open(os.path.join(D, "robots.json"), encoding="utf-8") as f:
        robots = json.load(f)
    ROBOTS[:] = [(r["robot"], r["title"]) for r in robots]
    FIGURE8.clear()
    FIGURE8.update({r["robot"]: r["figure8_sweep"] for r in robots})
    if not ROBOTS:
        raise InputError(os.path.join(D, "robots.json") + ": no robot")
    _robot_sections(D, out, Sweep, load_timing, save, plt, np, H, P, IMG, TAB)
    _pose_reaching(D, H, P, TAB)


def _robot_sections(D, out, Sweep, load_timing, save, plt, np, H, P, IMG, TAB):
    fig_rows = {}
    H(2, "Every solver on every robot")
    P("Every solver of `ikbench list` on each robot's figure-eight (`scenarios/<robot>/figure8.yaml`, "
      "60 s; the paper's robot's row is the paper's scenario from the solvers sweep, H = paper). Δr and peak: "
      "eq. 31's error; KE: ½θ̇ᵀHθ̇ with the scenario's H; margin: the closest any joint came to a "
      "position limit; solve time: wall clock, shared machine.")
    table = []
    for robot, name in ROBOTS:
        folder = FIGURE8[robot]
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
    solvers = list(fig_rows[ROBOTS[0][0]][1].keys())  # the paper's robot's, first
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
      "methods, on two singular paths per robot. `scenarios/<robot>/reach.yaml` drives the flange along "
      "a ray from the shoulder to 5 cm beyond the arm's stretched reach R and back (8 s; R from the "
      "kinematics: the largest distance from the shoulder, joint 2's anchor, to the flange within the "
      "ranges of joints 2..n; a target is reachable within R of the shoulder's arc about joint 1's axis, "
      "which for these arms, their shoulder on that axis, is the shoulder itself). `scenarios/<robot>/wrist.yaml` (pose task) holds the flange in place and turns "
      "it about the wrist joint's axis and back (8 s), so the exact solution crosses the wrist alignment "
      "twice: KUKA θ6 = 0 and UR5e θ5 = 0 (two wrist axes on one line), Panda θ6 = π (joints 5 and 7 "
      "parallel, 0.088 m apart). On the 6-joint UR5e that is a true singularity (the 6×6 Jacobian "
      "loses rank); the 7-joint arms keep rank 6 through their redundancy, near-singular only "
      "(`tests/singular_paths_test.cpp` prints σ_min of the Jacobian along qp-exact's run). Per solver and robot: peak max θ̇ᵢ/θ̇maxᵢ (absolute values) (1 = at a "
      "velocity limit), peak ‖θ̈‖, rows beyond a velocity limit, time with a status other than ok, and "
      "the tracking error: on reach Δr while the target is reachable and while it is not (no solver can "
      "do better outside than the overshoot, ≤ 5 cm); on wrist Δr and the rotation error.")
    singular = {}
    for path, (title, cols) in SINGULAR_PATHS.items():
        H(3, title)
        singular[path] = {}
        table = []
        for robot, name in ROBOTS:
            sw = Sweep(os.path.join(D, path + "_" + robot, "sweep.csv"))
            rows = _rows(sw, load_timing(os.path.join(D, path + "_" + robot, "sweep_timing.csv")))
            singular[path][robot] = {sn: sw.get(r, "peak_joint_speed_ratio", float) for sn, (r, _) in rows.items()}
            for sn, (r, _) in rows.items():
                not_ok = sum(sw.get(r, k, float) for k in NOT_OK_TIMES)
                table.append([name, sn, "%.2f" % sw.get(r, "peak_joint_speed_ratio", float),
                              "%.3g" % sw.get(r, "peak_joint_acceleration", float)] +
                             [fmt % (sw.get(r, key, float) * scale) for _, key, scale, fmt in cols] +
                             ["%d" % sw.get(r, "velocity_limit_violations", int), "%.3f" % not_ok,
                              sw.get(r, "status")])
        TAB(["robot", "solver", "peak max θ̇ᵢ/θ̇maxᵢ", "peak ‖θ̈‖ [rad/s²]"] + [c[0] for c in cols] +
            ["vel viol rows", "not ok [s]", "status"], table)
    P("**Verdict per path** (rule: a solver is more robust to a path's singularity than `pinv` if its "
      "peak max θ̇ᵢ/θ̇maxᵢ there is ≤ %g × pinv's on every robot; the ratios per robot, the robots "
      "where the rule holds, and the same rule over only the robots on which pinv exceeds a velocity "
      "limit, peak max θ̇ᵢ/θ̇maxᵢ > 1: where pinv stays within its limits the path does not test the "
      "claim):" % ROBUST_FACTOR)
    verdicts = []
    for path in SINGULAR_PATHS:
        stressed = [name for r, name in ROBOTS if singular[path][r].get(REF, 0) > 1]
        for c in CANDIDATES:
            ratios = [(name, singular[path][r][c] / singular[path][r][REF]) for r, name in ROBOTS
                      if c in singular[path][r] and REF in singular[path][r] and singular[path][r][REF] > 0]
            yes = bool(ratios) and all(x <= ROBUST_FACTOR for _, x in ratios)
            where = [x <= ROBUST_FACTOR for n, x in ratios if n in stressed]
            verdicts.append([path, c, ", ".join("%s %.3g" % (n, x) for n, x in ratios),
                             ", ".join(n for n, x in ratios if x <= ROBUST_FACTOR) or "none",
                             "**yes**" if yes else "**no**",
                             ("**yes**" if all(where) else "**no**") + " (%s)" % ", ".join(stressed)
                             if where else "untested (pinv within its limits everywhere)"])
    TAB(["path", "solver", "peak speed ratio / pinv's, per robot", "rule holds on",
         "more robust than pinv (every robot)?", "where pinv exceeds a velocity limit"], verdicts)

    _speed_figure(D, "reach", "fig16_reach_speed", "‖θ̇‖ on reach (out to 5 cm beyond the reach at t = 4 s, and back)",
                  "‖θ̇‖ over time on reach, one panel per robot: the target leaves the reach around t = 4 s.",
                  save, plt, np, IMG)
    _speed_figure(D, "wrist", "fig17_wrist_speed", "‖θ̇‖ on wrist (through the wrist alignment and back)",
                  "‖θ̇‖ over time on wrist, one panel per robot: the wrist joint crosses its alignment "
                  "once on the way out and once on the way back.", save, plt, np, IMG)


def _speed_figure(D, path, fig_name, title, caption, save, plt, np, IMG):
    """‖θ̇‖ over time of TRACE_SOLVERS on one singular path, one panel per robot (log scale)."""
    fig, axes = plt.subplots(1, len(ROBOTS), figsize=(13, 4.2), sharey=True)
    srcs = []
    for ax, (robot, name) in zip(axes, ROBOTS):
        ax.set_yscale("log")
        for s in TRACE_SOLVERS:
            trace = os.path.join(D, path, robot, s, "trace.csv")
            srcs.append(trace)
            t, speed = _trace(trace)
            keep = t >= 0
            ax.plot(t[keep], np.maximum(speed[keep], 1e-4), color=color_of(s), linewidth=1, label=s)
        ax.set_title(name)
        ax.set_xlabel("t [s]")
        ax.set_xlim(0, 8)
    axes[0].set_ylabel("‖θ̇‖ [rad/s] (log, floor 1e-4)")
    axes[0].legend(loc="upper left", fontsize=8)
    fig.suptitle("Robust to singularities? " + title)
    save(fig, fig_name, srcs, path + " speed")
    IMG("figures/%s.png" % fig_name, caption)


def _pose_reaching(D, H, P, TAB):
    """The pose-reaching table: per arm and solver, the solve rate and query times (wall clock,
    from sweep_timing.csv), beside TRAC-IK's published rates."""
    H(2, "Pose reaching (TRAC-IK's protocol)")
    P("Position IK of random reachable poses (`scenarios/<robot>/pose_reaching.yaml`): postures drawn "
      "uniformly within the joint limits, the flange pose there as the target, the full 6-D pose within "
      "1e-5 m and 1e-5 rad on every axis, at most 5 ms of wall time per query, every query seeded from the "
      "middle of the joint ranges; each answer checked by FK. The report runs 1000 of the 10 000 queries "
      "(`bash scripts/pose_reaching.sh` runs all of them with every solver). The published rates are "
      "TRAC-IK's own, on its machine, with its URDFs and samples (UR5 there, UR5e here); rates depend on "
      "the machine's speed since the limit is wall time.")
    table = []
    for robot, name in ROBOTS:
        path = os.path.join(D, "pose_reaching_" + robot, "sweep_timing.csv")
        if not os.path.isfile(path):
            raise InputError("%s: missing (ikbench report writes it)" % path)
        with open(path, encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        rows.sort(key=lambda r: (-float(r["solve_rate"]), float(r["mean_query_time_s"])))
        for r in rows:
            table.append([name, r["solver"], "%.1f" % (100 * float(r["solve_rate"])),
                          "%.1f" % (1e6 * float(r["mean_query_time_s"])),
                          "%.1f" % (1e6 * float(r["mean_time_per_solved_s"])), "%.1f" % float(r["mean_query_iterations"]),
                          "%.2f" % float(r["mean_query_restarts"])])
        if robot in PUBLISHED:
            _, kdl, trac = PUBLISHED[robot]
            table.append([name, "*published KDL NR_JL*", "*%.1f*" % kdl, "*1800-4200 (all arms)*", "", "", ""])
            table.append([name, "*published TRAC-IK*", "*%.2f*" % trac, "*230-370 (all arms)*", "", "", ""])
    TAB(["robot", "solver", "solved [%]", "mean over all queries [µs]", "total / solved [µs]", "iterations",
         "restarts"], table)
