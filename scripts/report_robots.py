"""The report's robot sections (called by report.py): "Every solver on every robot" (the
figure-eight of scenarios/<robot>/figure8.yaml) and "Robust to singularities?" (scenarios/<robot>/
reach.yaml: 5 cm beyond the stretched reach and back; wrist.yaml: through the wrist alignment), from
the sweeps `ikbench report` wrote to DATA/robot_<robot>/, DATA/solvers/ (the LWR),
DATA/<path>_<robot>/, the same paths from seeded start postures in DATA/<path>_postures_<robot>/, and
the traces in DATA/<path>/<robot>/<solver>/; and
"Pose reaching" (scenarios/<robot>/pose_reaching.yaml, 1000 queries) from DATA/pose_reaching_<robot>/
beside TRAC-IK's published figures."""
import csv
import json
import math
import os

from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

from plot_figures import InputError, color_of
from pose_reaching_table import PUBLISHED

ROBOTS = []        # (robot, title), from DATA/robots.json (ikbench report: the robots of models/)
ARMS = {}          # robot -> its robots.json entry (velocity limits, reach)
FIGURE8 = {}       # robot -> the sweep folder of its figure-eight row ("solvers" for the paper's robot)
REF = "pinv"                       # the unbounded pseudo-inverse the paper's claim is against
CANDIDATES = ["qp-exact", "qp-pdnn", "dls"]
# The rule "robust on a singular path" (robust_on, written beside each verdict); each threshold
# with its reason (RULE_REASONS, printed in the report).
ROBUST_FACTOR = 0.5   # peak |θ̇ᵢ|/θ̇maxᵢ ≤ this × pinv's
TRACK_FACTOR = 3.0    # Δr while reachable ≤ this × the best solver's on that robot and path ...
TRACK_FLOOR_M = 1e-3  # ... or this, whichever is larger
TRACK_FLOOR_RAD = 1e-3  # the same for the wrist path's rotation error
STALL_MAX_S = 0.5     # longest_stall_s ≤ this
RULE_REASONS = [
    ("within its bounds", "no row beyond a position or velocity limit: a solver that buys its calm by leaving the "
     "limits is not robust, it is unsafe"),
    ("tracks: Δr (reach: while reachable; wrist: and the rotation error) ≤ %g × the best of the solvers that "
     "stay within their bounds, or %g mm (%g mrad)" % (TRACK_FACTOR, 1e3 * TRACK_FLOOR_M, 1e3 * TRACK_FLOOR_RAD),
     "near a singularity a bounded solver must give up some accuracy, so it is held to the best bounded solver "
     "on the same robot and path, not to pinv; %g× that leaves room for damping, and below %g mm every solver "
     "passes (the exact solvers track the wrist path to 0.005-0.09 mm); a solver far above both is lagging or "
     "lost, and calm joints then prove nothing" % (TRACK_FACTOR, 1e3 * TRACK_FLOOR_M)),
    ("no stall longer than %g s" % STALL_MAX_S,
     "standing still (‖θ̇‖ ≤ 1e-3 rad/s) while the target moves within the reach is being stuck, not lagging "
     "(beyond the reach standing at its edge is the best there is); the paths last 8 s, "
     "and %g s is longer than any turn-around of the paths" % STALL_MAX_S),
    ("peak |θ̇ᵢ|/θ̇maxᵢ ≤ %g × pinv's (reach: while the target is reachable), where pinv exceeds a velocity limit"
     % ROBUST_FACTOR,
     "the claim is against the pseudo-inverse; at least halving its peak makes the difference the method's, "
     "not the posture's (one posture's pinv peak moved about 2× with last-digit changes of the kinematics); "
     "where pinv stays within its limits the path does not stress it and the clause is not judged; beyond the "
     "reach no solver can follow, so that part of the path is shown, not judged"),
]
TRACE_SOLVERS = ["pinv", "dls", "qp-exact", "qp-pdnn"]
RULE_METRICS = ["mean_error_reachable_m", "mean_error_m", "mean_rotation_error_rad", "longest_stall_s",
                "position_limit_violations", "velocity_limit_violations", "peak_joint_speed_ratio",
                "peak_joint_speed_ratio_reachable", "time_infeasible_s"]
NOT_OK_TIMES = ["time_degraded_s", "time_max_iter_s", "time_infeasible_s", "time_diverged_s"]
# The singular paths (scenarios/<robot>/<path>.yaml, sweeps DATA/<path>_<robot>/, traces
# DATA/<path>/<robot>/): a title and the path's error columns (header, metric, scale, format).
SINGULAR_PATHS = {
    "reach": ("reach: 5 cm beyond the stretched reach and back",
              [("peak θ̇ᵢ/θ̇maxᵢ reachable", "peak_joint_speed_ratio_reachable", 1, "%.2f"),
               ("unreachable", "peak_joint_speed_ratio_unreachable", 1, "%.2f"),
               ("Δr reachable [mm]", "mean_error_reachable_m", 1e3, "%.2f"),
               ("Δr unreachable [mm]", "mean_error_unreachable_m", 1e3, "%.2f")]),
    "elbow": ("elbow: to 0.1 mm inside the stretched reach and back (through the stretched elbow)",
              [("Δr [mm]", "mean_error_m", 1e3, "%.2f"),
               ("peak [mm]", "max_error_m", 1e3, "%.2f")]),
    "wrist": ("wrist: through the wrist alignment and back (pose task)",
              [("Δr [mm]", "mean_error_m", 1e3, "%.3f"),
               ("rotation error mean [mrad]", "mean_rotation_error_rad", 1e3, "%.3f"),
               ("max [mrad]", "max_rotation_error_rad", 1e3, "%.3f")]),
}


def _in_bounds(m):
    return m["position_limit_violations"] == 0 and m["velocity_limit_violations"] == 0


def robust_on(path, rows, candidates=None):
    """The rule on one robot and path. rows: {solver: {metric: value}} of every solver there.
    Returns {solver: [failed clause, ...]} for the candidates (CANDIDATES by default; empty list:
    robust)."""
    speed, tracked = _judged(path)

    def track(m):
        return m[tracked]

    def least(key):  # the best of the solvers that stay within their bounds
        vals = [key(m) for m in rows.values() if _in_bounds(m) and math.isfinite(key(m))]
        return min(vals) if vals else float("nan")
    best, best_rot = least(track), least(lambda m: m.get("mean_rotation_error_rad", float("nan")))
    ref = rows.get(REF, {}).get(speed, float("nan"))
    out = {}
    for c in candidates or CANDIDATES:
        if c not in rows:
            continue
        m, why = rows[c], []
        if not _in_bounds(m):
            why.append("left its bounds (%d position, %d velocity rows)" %
                       (m["position_limit_violations"], m["velocity_limit_violations"]))
        limit = max(TRACK_FACTOR * best, TRACK_FLOOR_M) if math.isfinite(best) else TRACK_FLOOR_M
        if not track(m) <= limit:
            why.append("Δr %.3g mm > %.3g mm" % (1e3 * track(m), 1e3 * limit))
        if path == "wrist" and math.isfinite(best_rot):
            rot_limit = max(TRACK_FACTOR * best_rot, TRACK_FLOOR_RAD)
            if not m["mean_rotation_error_rad"] <= rot_limit:
                why.append("rotation error %.3g mrad > %.3g mrad" % (1e3 * m["mean_rotation_error_rad"], 1e3 * rot_limit))
        if not m["longest_stall_s"] <= STALL_MAX_S:
            why.append("stood still %.2f s while the target moved" % m["longest_stall_s"])
        if ref > 1 and not m[speed] <= ROBUST_FACTOR * ref:  # where pinv exceeds a velocity limit only
            why.append("peak speed %.3g × pinv's" % (m[speed] / ref))
        out[c] = why
    return out


def speed_tested(path, rows):
    """Whether pinv exceeds a velocity limit there (the speed clause is judged only then)."""
    return rows.get(REF, {}).get(_judged(path)[0], 0) > 1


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
    """(t, θ̇ rows, r_d rows, θ rows) of a trace.csv."""
    import numpy as np
    if not os.path.isfile(path):
        raise InputError("%s: missing (ikbench report writes it)" % path)
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    dq = [i for i, h in enumerate(header) if h.startswith("dq")]
    q = [i for i, h in enumerate(header) if h.startswith("q")]
    if not dq or data.shape[1] != len(header) or "xd" not in header:
        raise InputError("%s: no dq or xd columns, or ragged rows" % path)
    xd = header.index("xd")
    return data[:, 0], data[:, dq], data[:, xd:xd + 3], data[:, q]


def _longest_stall(t, dq, xd, reach, np):
    """(rows, first row) of the longest stall, by the rule of the runner's longest_stall_s: rows of
    t ≥ 0 with ‖θ̇‖ ≤ 1e-3 rad/s while r_d moved ≥ 1e-3 m/s since the row before and is within the
    reach."""
    dt = t[1] - t[0]
    moved = np.r_[False, np.linalg.norm(np.diff(xd, axis=0), axis=1) >= 1e-3 * dt]
    still = (np.linalg.norm(dq, axis=1) <= 1e-3) & (t >= 0) & moved & (beyond_reach(xd, reach, np) <= 0)
    best, start = (0, 0), None
    for i, s_ in enumerate(list(still) + [False]):
        if s_ and start is None:
            start = i
        elif not s_ and start is not None:
            best = max(best, (i - start, start))
            start = None
    return best


def beyond_reach(xd, reach, np):
    """d(r_d) − R per row: the distance to the shoulder's arc about joint 1's axis, less R (the
    runner's ArmReach::beyond, without joint 1's range: these arms turn joint 1 all round)."""
    shoulder, point, axis = (np.array(reach[k]) for k in ("shoulder", "axis_point", "axis"))
    axis = axis / np.linalg.norm(axis)
    if not reach["revolute_base"]:
        return np.linalg.norm(xd - shoulder, axis=1) - reach["radius"]
    s_rel = shoulder - point
    s_ax = s_rel @ axis
    s_rad = np.linalg.norm(s_rel - s_ax * axis)
    p_rel = xd - point
    p_ax = p_rel @ axis
    p_rad = np.linalg.norm(p_rel - np.outer(p_ax, axis), axis=1)
    return np.hypot(p_rad - s_rad, p_ax - s_ax) - reach["radius"]


def sections(D, out, Sweep, load_timing, save, plt, np, H, P, IMG, TAB):
    with open(os.path.join(D, "robots.json"), encoding="utf-8") as f:
        robots = json.load(f)
    ROBOTS[:] = [(r["robot"], r["title"]) for r in robots]
    ARMS.clear()
    ARMS.update({r["robot"]: r for r in robots})
    FIGURE8.clear()
    FIGURE8.update({r["robot"]: r["figure8_sweep"] for r in robots})
    if not ROBOTS:
        raise InputError(os.path.join(D, "robots.json") + ": no robot")
    _robot_sections(D, out, Sweep, load_timing, save, plt, np, H, P, IMG, TAB)
    _pose_reaching(D, H, P, TAB)


def _robot_sections(D, out, Sweep, load_timing, save, plt, np, H, P, IMG, TAB):
    fig_rows = _every_robot(D, Sweep, load_timing, H, P, TAB)
    _robots_figure(D, fig_rows, save, plt, np, IMG)
    metrics = _singular_paths(D, Sweep, load_timing, H, P, TAB)
    postures = _postures(D, Sweep, metrics)
    _verdicts(postures, P, TAB)
    _posture_variation(postures, P, TAB, np)
    _stalls(D, metrics, P, np)
    _speed_figure(D, "reach", "fig16_reach_speed", "out to 5 cm beyond the reach and back", save, plt, np, IMG)
    _speed_figure(D, "wrist", "fig17_wrist_speed", "through the wrist alignment and back", save, plt, np, IMG)
    _speed_figure(D, "elbow", "fig18_elbow_speed", "to 0.1 mm inside the reach and back (through the stretched "
                  "elbow)", save, plt, np, IMG)


def _every_robot(D, Sweep, load_timing, H, P, TAB):
    """"Every solver on every robot": the table of each robot's figure-eight sweep. Returns
    {robot: (sweep, _rows)} for the figure."""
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
    return fig_rows


def _robots_figure(D, fig_rows, save, plt, np, IMG):
    """fig15: Δr and mean KE per solver, one column per robot."""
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
                ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
                ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: "%g" % v))
                ax.yaxis.set_minor_formatter(NullFormatter())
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


def _singular_paths(D, Sweep, load_timing, H, P, TAB):
    """"Robust to singularities?": the paths and one table a path (SINGULAR_PATHS). Returns
    {path: {robot: {solver: {metric: value}}}} of RULE_METRICS, for the verdicts."""
    H(2, "Robust to singularities?")
    P("The paper's title claim: the QP \"is more robust to singularities\" than pseudo-inverse "
      "methods, on three singular paths per robot. `scenarios/<robot>/reach.yaml` drives the flange along "
      "a ray from the shoulder to 5 cm beyond the arm's stretched reach R and back (8 s; R from the "
      "kinematics: the largest distance from the shoulder, joint 2's anchor, to the flange within the "
      "ranges of joints 2..n; a target is reachable within R of the shoulder's arc about joint 1's axis, "
      "which for these arms, their shoulder on that axis, is the shoulder itself); `scenarios/<robot>/elbow.yaml` follows the same ray to 0.1 mm inside R and back, so the target stays reachable while the arm passes its fully stretched elbow. `scenarios/<robot>/wrist.yaml` (pose task) holds the flange in place and turns "
      "it about the wrist joint's axis and back (8 s), so the exact solution crosses the wrist alignment "
      "twice: KUKA θ6 = 0 and UR5e θ5 = 0 (two wrist axes on one line), Panda θ6 = π (joints 5 and 7 "
      "parallel, 0.088 m apart). On the 6-joint UR5e that is a true singularity (the 6×6 Jacobian "
      "loses rank); the 7-joint arms keep rank 6 through their redundancy, near-singular only "
      "(`tests/singular_paths_test.cpp` prints σ_min of the Jacobian along qp-exact's run). Per solver and robot: peak max θ̇ᵢ/θ̇maxᵢ (absolute values) (1 = at a "
      "velocity limit), peak ‖θ̈‖, rows beyond a velocity limit, time with a status other than ok, and "
      "the tracking error: on reach Δr while the target is reachable and while it is not (no solver can "
      "do better outside than the overshoot, ≤ 5 cm); on wrist Δr and the rotation error.")
    singular, metrics = {}, {}
    for path, (title, cols) in SINGULAR_PATHS.items():
        H(3, title)
        singular[path], metrics[path] = {}, {}
        table = []
        for robot, name in ROBOTS:
            sw = Sweep(os.path.join(D, path + "_" + robot, "sweep.csv"))
            rows = _rows(sw, load_timing(os.path.join(D, path + "_" + robot, "sweep_timing.csv")))
            singular[path][robot] = {sn: sw.get(r, "peak_joint_speed_ratio", float) for sn, (r, _) in rows.items()}
            metrics[path][robot] = {sn: {k: sw.get(r, k, float) for k in RULE_METRICS if sw.has(k)}
                                    for sn, (r, _) in rows.items()}
            for sn, (r, _) in rows.items():
                not_ok = sum(sw.get(r, k, float) for k in NOT_OK_TIMES)
                table.append([name, sn, "%.2f" % sw.get(r, "peak_joint_speed_ratio", float),
                              "%.3g" % sw.get(r, "peak_joint_acceleration", float)] +
                             [fmt % (sw.get(r, key, float) * scale) for _, key, scale, fmt in cols] +
                             ["%d" % sw.get(r, "velocity_limit_violations", int),
                              "%.3f" % sw.get(r, "longest_stall_s", float), "%.3f" % not_ok, sw.get(r, "status")])
        TAB(["robot", "solver", "peak max θ̇ᵢ/θ̇maxᵢ", "peak ‖θ̈‖ [rad/s²]"] + [c[0] for c in cols] +
            ["vel viol rows", "longest stall [s]", "not ok [s]", "status"], table)
    return metrics


def _judged(path):
    """The speed and tracking metrics the rule judges on `path` (reach: while reachable)."""
    if path == "reach":
        return "peak_joint_speed_ratio_reachable", "mean_error_reachable_m"
    return "peak_joint_speed_ratio", "mean_error_m"


POSTURE_SOLVERS = ["pinv", "dls", "rtk", "qp-exact", "qp-pdnn"]  # posture_sweep_files' five


def _postures(D, Sweep, metrics):
    """{path: {robot: [{solver: {metric: value}}, ...]}}: per start posture the rows of the five
    solvers the posture sweeps run (DATA/<path>_postures_<robot>/), the scenario's own posture first
    (from its every-solver sweep, those five solvers' rows)."""
    out = {}
    for path in SINGULAR_PATHS:
        out[path] = {}
        for robot, _ in ROBOTS:
            own = {s: m for s, m in metrics[path][robot].items() if s in POSTURE_SOLVERS}
            sw = Sweep(os.path.join(D, "%s_postures_%s" % (path, robot), "sweep.csv"))
            key = "start" if sw.has("start") else "initial_posture"  # wrist: posture and path together
            by_posture = {}
            for r in sw.rows:
                by_posture.setdefault(sw.get(r, key), {})[sw.get(r, "solver")] = {
                    k: sw.get(r, k, float) for k in RULE_METRICS if sw.has(k)}
            out[path][robot] = [own] + list(by_posture.values())
    return out


def _clause_counts(verdicts, c):
    """"clause (count), ..." for candidate c: each failed clause with the number of postures it
    failed in, most first ("-" if none; verdicts: robust_on per posture)."""
    counts = {}
    for v in verdicts:
        for w in v.get(c, []):
            key = next(v_ for k_, v_ in CLAUSE_NAMES if w.startswith(k_))
            counts[key] = counts.get(key, 0) + 1
    return ", ".join("%s (%d)" % kv for kv in sorted(counts.items(), key=lambda kv: -kv[1])) or "-"


def _verdicts(postures, P, TAB):
    """The rule (RULE_REASONS) and its verdict per path and candidate over every robot and start
    posture."""
    P("**Verdict per path.** A solver is robust on a singular path, on a robot, from a start posture, "
      "when all four hold (each threshold with its reason):")
    TAB(["clause", "why this threshold"], [[c, r] for c, r in RULE_REASONS])
    n = len(postures["reach"][ROBOTS[0][0]])
    P("Each path runs on each robot from %d start postures: the scenario's own (`scenarios/<robot>/<path>.yaml`) "
      "and %d seeded ones (below), with pinv, dls, rtk, qp-exact and qp-pdnn; the tracking clause's reference "
      "is the best of these that stays within its bounds in that posture. A solver is more robust than `pinv` "
      "on the path when the rule holds from every start posture on every robot: a method's robustness must "
      "not depend on where the arm happens to start, since a user meets the singularity from whatever posture "
      "the task leaves. The counts say how close a \"no\" is; the clauses column counts, per robot, the "
      "postures each clause failed in." % (n, n - 1))
    table = []
    for path in SINGULAR_PATHS:
        per_robot = {r: [robust_on(path, rows) for rows in postures[path][r]] for r, _ in ROBOTS}
        for c in CANDIDATES:
            holds = {r: sum(1 for v in per_robot[r] if c in v and not v[c]) for r, _ in ROBOTS}
            runs = {r: sum(1 for v in per_robot[r] if c in v) for r, _ in ROBOTS}
            every = all(runs[r] and holds[r] == runs[r] for r, _ in ROBOTS)
            tested = {r: sum(1 for rows in postures[path][r] if speed_tested(path, rows)) for r, _ in ROBOTS}
            table.append([path, c, ", ".join("%s %d/%d" % (name, holds[r], runs[r]) for r, name in ROBOTS),
                          "**yes**" if every else "**no**",
                          "; ".join("%s: %s" % (name, _clause_counts(per_robot[r], c)) for r, name in ROBOTS
                                    if holds[r] < runs[r]) or "-",
                          ", ".join("%s %d/%d" % (name, tested[r], len(postures[path][r])) for r, name in ROBOTS)])
    TAB(["path", "solver", "rule holds (start postures, per robot)", "more robust than pinv (every robot and "
         "posture)?", "failed clauses (postures)", "speed clause judged (postures where pinv exceeds a limit)"], table)


CLAUSE_NAMES = [("left", "bounds"), ("Δr", "tracking"), ("rotation", "rotation"), ("stood", "stall"),
                ("peak", "speed")]  # robust_on's reasons by their first word


def _posture_variation(postures, P, TAB, np):
    """What the rule judges, over the start postures: per path, robot and candidate, the median and
    range of the tracking error and the peak speed, pinv's peak and the longest stall."""
    P("**Over start postures.** One posture per robot and path decides little: pinv's peak moves with "
      "where its steps land near the singular posture. The seeded postures are found by inverse kinematics "
      "(`ikb::place`, the same as `ikbench bench`): for reach and elbow a few cm from r_d(0) on the "
      "scenario's path; for wrist each posture gets its own wrist path, built as the scenario's is (the wrist "
      "joint moved to 0.5 rad from its alignment, the flange held where it then is and turned about that "
      "joint's axis by 1 rad and back), so every posture crosses the alignment twice. Median (min-max) over "
      "the start postures (the scenario's included):")

    def spread(vals, fmt):
        vals = [v for v in vals if math.isfinite(v)]
        return (fmt % np.median(vals) + " (" + fmt % min(vals) + "-" + fmt % max(vals) + ")") if vals else "-"
    table = []
    for path in SINGULAR_PATHS:
        speed, track = _judged(path)
        for robot, name in ROBOTS:
            runs = postures[path][robot]
            pinv = [rows[REF][speed] for rows in runs if REF in rows]
            for c in CANDIDATES:
                rows = [p[c] for p in runs if c in p]
                table.append([path, name, c, spread([1e3 * m[track] for m in rows], "%.2f"),
                              spread([m[speed] for m in rows], "%.2f"), spread(pinv, "%.2f"),
                              "%.2f" % max(m["longest_stall_s"] for m in rows)])
    TAB(["path", "robot", "solver", "Δr [mm]", "peak θ̇ᵢ/θ̇maxᵢ", "pinv's peak", "longest stall [s]"], table)


def _stalls(D, metrics, P, np):
    """A paragraph per candidate run that fails the stall clause: where it stood still, which
    joints were at a limit, how much of it was infeasible, from its trace and row."""
    for path in SINGULAR_PATHS:
        for robot, name in ROBOTS:
            for c in CANDIDATES:
                m = metrics[path][robot].get(c)
                if not m or not m["longest_stall_s"] > STALL_MAX_S or c not in TRACE_SOLVERS:
                    continue
                t, dq, xd, q = _trace(os.path.join(D, path, robot, c, "trace.csv"))
                n, a = _longest_stall(t, dq, xd, ARMS[robot]["reach"], np)
                lo, hi = np.array(ARMS[robot]["lower_limits"]), np.array(ARMS[robot]["upper_limits"])
                at = ["%d (%s limit, %.4g rad)" % (j + 1, "lower" if q[a, j] - lo[j] < 1e-3 else "upper", q[a, j])
                      for j in range(q.shape[1]) if q[a, j] - lo[j] < 1e-3 or hi[j] - q[a, j] < 1e-3]
                infeasible = m.get("time_infeasible_s", float("nan"))
                why = ("the task is infeasible within the bounds for %.2f s of the run (`time_infeasible_s`), so each "
                       "of those steps is the bounded least squares of the fallback (checked against a brute-force "
                       "fit by tests/qp_exact_test.cpp): θ̇ ≈ 0 is then the best velocity within the bounds, i.e. no "
                       "joint velocity the bounds allow reduces the linearised error. That is a property of the "
                       "velocity-level problem at that posture (joints pinned at their limits near the stretched "
                       "arm's singularity), not a defect of the solver: getting out needs a motion that first moves "
                       "away from the target, which a velocity-level step that minimises the error cannot take."
                       % infeasible) if infeasible > 0 else (
                       "the task was feasible at every step (`time_infeasible_s` 0), so standing still was the "
                       "solver's own step, not forced by the bounds.")
                P("**Why %s stalls on %s's %s path.** It stands still for %.2f s (t = %.2f-%.2f s) while the target "
                  "moves on within the reach%s; %s"
                  % (c, name, path, m["longest_stall_s"], t[a], t[min(a + n, len(t) - 1)],
                     (", with joints " + ", ".join(at) + " pinned") if at else "", why))


SPEED_LABEL = r"$\max_i\ |\dot\theta_i| / \dot\theta_{\max,i}$"


def _speed_figure(D, path, fig_name, what, save, plt, np, IMG):
    """The quantity the verdict judges, max_i |θ̇ᵢ|/θ̇maxᵢ, over time for TRACE_SOLVERS on one
    singular path, one panel per robot (log scale), the velocity limit drawn, the time the target
    is beyond the reach shaded (from the trace's r_d and the arm's reach)."""
    fig, axes = plt.subplots(1, len(ROBOTS), figsize=(13, 4.2), sharey=True)
    srcs, outside = [], []
    for ax, (robot, name) in zip(axes, ROBOTS):
        ax.set_yscale("log")
        vmax = np.array(ARMS[robot]["velocity_limits"])
        shaded = False
        for s in TRACE_SOLVERS:
            trace = os.path.join(D, path, robot, s, "trace.csv")
            srcs.append(trace)
            t, dq, xd, _ = _trace(trace)
            keep = t >= 0
            ratio = np.max(np.abs(dq[keep]) / vmax, axis=1)
            ax.plot(t[keep], np.maximum(ratio, 1e-4), color=color_of(s), linewidth=1, label=s)
            if not shaded:
                far = beyond_reach(xd[keep], ARMS[robot]["reach"], np) > 0
                if far.any():
                    tt = t[keep][far]
                    ax.axvspan(tt[0], tt[-1], color="0.85", zorder=0,
                               label="target beyond the reach" if not outside else None)
                    outside.append("%s %.2f-%.2f s" % (name, tt[0], tt[-1]))
                shaded = True
        ax.axhline(1, color="k", linestyle="--", linewidth=0.8, label="velocity limit" if ax is axes[0] else None)
        ax.set_title(name)
        ax.set_xlabel("t [s]")
        ax.set_xlim(0, 8)
    axes[0].set_ylabel(SPEED_LABEL + " (log, floor 1e-4)")
    axes[0].legend(loc="upper left", fontsize=7)
    fig.suptitle("Robust to singularities? The largest joint speed over its limit on %s, per robot" % path)
    save(fig, fig_name, srcs, path + " speed")
    where = ("; the target is beyond the reach (shaded) " + ", ".join(outside)) if outside else ""
    IMG("figures/%s.png" % fig_name, "max over the joints of |θ̇ᵢ|/θ̇maxᵢ (the verdict's speed clause) over time "
        "on %s, one panel per robot, the dashed line at 1 the velocity limit%s." % (what, where))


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
