"""The report's inputs (called by report.py): the summary / sweep columns it reads, the paper's
figures it compares against, the readers of DATA's files (Sweep, load_timing, load_json,
load_scenario_yaml), write_atomic, and load_inputs: every run, sweep and scenario the report
needs, read before any figure is drawn. A missing file or column raises InputError naming it."""

import csv
import json
import os
import types

import plot_figures
from plot_figures import InputError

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
ROBOT_LABEL = "robot (LWR joint impedance)"   # what the dynamic runs are called in the figures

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



def rows_of(sw, solver=None):
    return [r for r in sw.rows if solver is None or sw.get(r, COL["solver"]) == solver]


# The runs the report reads: name -> (run folder under DATA, solver).
RUNS = [("kq", "kinematic", QP), ("kd", "kinematic", DLS), ("ke", "kinematic", EXACT),
        ("dq", "dynamic", QP), ("dd", "dynamic", DLS), ("sq", "dynamic_stiff", QP),
        ("lq", "limit", QP), ("ld", "limit", DLS)]
# The sweeps it reads: name -> (sweep folder under DATA, the columns it needs), in reading order
# (the solvers sweep's timing is read after the solvers sweep).
SWEEPS = [("sk", "sweep_k", ("solver", "k", "err", "status")),
          ("so", "solvers", ("solver", "H", "err", "peak", "ke", "ke_true", "margin", "pos_viol",
                             "vel_viol", "status")),
          ("gm", "gamma_mu", ("gamma", "mu_p", "solver", "err", "peak", "status")),
          ("dts", "dt", ("integrator", "solver", "dt", "err", "peak", "status")),
          ("lag", "lag", ("gamma", "iterations", "err", "peak", "status")),
          ("sdt", "steps_dt", ("iterations", "dt", "err", "peak", "status")),
          ("pos", "posture", ("initial_posture", "err", "peak", "status")),
          ("rsv", "robot_servo", ("dynamic.stiffness_scale", "dynamic.delay_steps", "solver", "err",
                                  "status"))]


def load_inputs(D, root):
    """The runs, sweeps, manifest and scenarios under DATA D (root: the source tree the
    manifest's scenario files are relative to), as one namespace. A needed column is a role
    of COL or, if COL has no such role, the column's name."""
    v = types.SimpleNamespace(D=D)
    for name, folder, solver in RUNS:
        setattr(v, name, plot_figures.load_run(os.path.join(D, folder), solver))
    for name, folder, roles in SWEEPS:
        need = tuple(COL.get(r, r) for r in roles)
        setattr(v, name, Sweep(os.path.join(D, folder, "sweep.csv"), need))
        if name == "so":
            v.so_tkeys, v.so_timing = load_timing(os.path.join(D, "solvers", "sweep_timing.csv"))
    manifest_path = os.path.join(D, "manifest.json")
    v.manifest = load_json(manifest_path)
    v.scen_files = v.manifest.get("scenarios", {})
    if not isinstance(v.scen_files, dict) or "kinematic" not in v.scen_files:
        raise InputError("%s: field scenarios.kinematic missing" % manifest_path)
    v.scen = load_scenario_yaml(os.path.join(root, v.scen_files["kinematic"]))
    v.scen_robot = load_scenario_yaml(os.path.join(root, v.scen_files.get("dynamic", "")))
    return v
