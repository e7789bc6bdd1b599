#include "ikb/runner/sweep.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>

#include "ikb/core/error.hpp"
#include "ikb/runner/output.hpp"
#include "ikb/runner/metrics.hpp"
#include "ikb/sim/model_cache.hpp"
#include "yaml_fields.hpp"
#include "scenario_yaml.hpp"
#include "yaml_load.hpp"

namespace ikb {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxCases = 100000;

std::string where(const std::string& file, const YAML::Node& n) {
  return n.Mark().line >= 0 ? file + ":" + std::to_string(n.Mark().line + 1) : file;
}

// A grid value as YAML text (for the loader) and as a CSV field (as written, flow style).
std::string yaml_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

void append(std::string& out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

void append_field(std::string& out, const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) {
    out += v;
    return;
  }
  out += '"';
  for (char c : v) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

// A swept value in the CSV: numbers in shortest round-trip form, anything else as written.
void append_value(std::string& out, const std::string& v) {
  double d = 0;
  const auto res = std::from_chars(v.data(), v.data() + v.size(), d);
  if (res.ec == std::errc() && res.ptr == v.data() + v.size() && std::isfinite(d))
    append(out, d);
  else
    append_field(out, v);
}

class Progress {
 public:
  Progress(std::size_t total, bool enabled)
      : total_(total), enabled_(enabled && total > 0), tty_(isatty(STDERR_FILENO) == 1),
        start_(std::chrono::steady_clock::now()) {}

  void done(std::size_t n) {
    if (!enabled_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = elapsed / static_cast<double>(n) * static_cast<double>(total_ - n);
    if (tty_) {
      constexpr int kWidth = 30;
      const int fill = static_cast<int>(kWidth * n / total_);
      std::fprintf(stderr, "\r[%s%s] %zu/%zu cases, %.1f s, ETA %.1f s ", std::string(fill, '#').c_str(),
                   std::string(kWidth - fill, '.').c_str(), n, total_, elapsed, eta);
      if (n == total_) std::fputc('\n', stderr);
    } else {
      const std::size_t tenth = n * 10 / total_;
      if (tenth > last_tenth_) {
        last_tenth_ = tenth;
        std::fprintf(stderr, "sweep: %zu/%zu cases (%zu %%), %.1f s, ETA %.1f s\n", n, total_, n * 100 / total_,
                     elapsed, eta);
      }
    }
    std::fflush(stderr);
  }

 private:
  std::size_t total_;
  bool enabled_, tty_;
  std::size_t last_tenth_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

Sweep load_sweep(const std::string& path) {
  const YAML::Node root = load_yaml_file(path, "sweep");
  Sweep sw;
  sw.file = path;
  sw.name = fs::path(path).stem().string();
  YamlFields f(root, path, "");
  std::string scenario;
  f.string("scenario", scenario);
  if (scenario.empty()) f.fail(root, "scenario", "required: the scenario file, relative to this file");
  sw.scenario_file = (fs::path(path).parent_path() / scenario).lexically_normal().string();
  ScenarioOverrides base;
  if (f.has("duration")) {
    double d = 0;
    f.number("duration", d, [](double v) { return v > 0; }, "a finite number > 0 (s)");
    base.emplace_back("duration", yaml_text(f.child("duration")));
  }
  if (!f.has("grid")) f.fail(root, "grid", "required: a mapping of dotted scenario keys to lists of values");
  const YAML::Node grid = f.child("grid");
  f.finish();
  if (!grid.IsMap() || grid.size() == 0)
    f.fail(grid, "grid", "must be a non-empty mapping of dotted scenario keys (trajectory.k, solver, "
                         "solver_params.qp-pdnn.gamma, ...) to lists of values");

  std::vector<std::vector<std::string>> values;
  std::vector<YAML::Node> key_nodes;
  for (const auto& kv : grid) {
    const std::string key = kv.first.Scalar();
    const std::string at = where(path, kv.first) + ": grid: " + key;
    if (key == "solvers") throw InputError(at + ": sweep `solver` (one solver per case), not `solvers`");
    if (std::find(sw.keys.begin(), sw.keys.end(), key) != sw.keys.end())
      throw InputError(at + ": given twice");
    if (!kv.second.IsSequence()) throw InputError(at + ": must be a list of values, e.g. [0.1, 0.2]");
    if (kv.second.size() == 0) throw InputError(at + ": empty list: give at least one value");
    std::vector<std::string> vs;
    for (const auto& item : kv.second) {
      if (!item.IsDefined() || item.IsNull()) throw InputError(where(path, item) + ": grid: " + key + ": empty value");
      vs.push_back(yaml_text(item));
    }
    sw.keys.push_back(key);
    values.push_back(std::move(vs));
    key_nodes.push_back(kv.first);
  }
  // The scenario file, read anew for every case: its nodes cannot be shared between the cases,
  // because yaml-cpp merges the node sets of trees that share a node, and the set of a shared
  // root would grow with every case (quadratic in the number of cases).
  auto scenario_root = [&] {
    try {
      return load_scenario_yaml(sw.scenario_file);
    } catch (const InputError& e) {
      throw InputError(path + ": scenario: " + e.what());
    }
  };
  scenario_root();  // its own errors first
  if (std::find(sw.keys.begin(), sw.keys.end(), "solver") == sw.keys.end()) {
    // the scenario's own solvers, as the last dimension
    Scenario s;
    try {
      s = load_scenario_over(sw.scenario_file, scenario_root(), base);
    } catch (const InputError& e) {
      throw InputError(path + ": scenario: " + e.what());
    }
    sw.keys.push_back("solver");
    values.push_back(s.solvers);
    key_nodes.push_back(YAML::Node());
  }

  std::size_t total = 1;
  for (const auto& v : values) {
    if (total > kMaxCases / v.size())
      throw InputError(path + ": grid: more than " + std::to_string(kMaxCases) + " cases");
    total *= v.size();
  }
  const std::size_t solver_dim =
      static_cast<std::size_t>(std::find(sw.keys.begin(), sw.keys.end(), "solver") - sw.keys.begin());
  sw.cases.reserve(total);
  std::vector<std::size_t> idx(values.size(), 0);
  for (std::size_t c = 0; c < total; ++c) {
    SweepCase sc;
    ScenarioOverrides ov = base;
    for (std::size_t d = 0; d < values.size(); ++d) {
      sc.values.push_back(values[d][idx[d]]);
      ov.emplace_back(sw.keys[d], values[d][idx[d]]);
    }
    try {
      sc.scenario = load_scenario_over(sw.scenario_file, scenario_root(), ov);
    } catch (const InputError& e) {
      // name the grid key the message is about (the first one it mentions), else the case
      std::string culprit;
      for (std::size_t d = 0; d < values.size() && culprit.empty(); ++d) {
        const std::string& k = sw.keys[d];
        const std::string what = e.what();
        const std::string field = k == "solver" ? "solvers" : k;
        if (what.find(": " + field + ":") != std::string::npos || what.find(": " + field + "[") != std::string::npos)
          culprit = where(path, key_nodes[d]) + ": grid: " + k + " = " + sc.values[d];
      }
      if (culprit.empty()) {
        culprit = path + ": case " + std::to_string(c) + " (";
        for (std::size_t d = 0; d < values.size(); ++d)
          culprit += (d ? ", " : "") + sw.keys[d] + " = " + sc.values[d];
        culprit += ")";
      }
      throw InputError(culprit + ": " + e.what());
    }
    sc.solver = sc.values[solver_dim];
    sw.cases.push_back(std::move(sc));
    for (std::size_t d = values.size(); d-- > 0;) {  // the last key varies fastest
      if (++idx[d] < values[d].size()) break;
      idx[d] = 0;
    }
  }
  return sw;
}

std::vector<Summary> run_sweep(const Sweep& sweep, unsigned jobs, bool progress) {
  const std::size_t n = sweep.cases.size();
  std::map<std::string, std::shared_ptr<const RobotModel>> models;  // each compiled once
  for (const auto& c : sweep.cases) {
    auto& m = models[c.scenario.model];
    if (!m) m = shared_model(c.scenario.model);
    m->site_id(c.scenario.site);  // unknown site: fail before running anything
  }
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(n, 1)));

  std::vector<Summary> rows(n);
  std::atomic<std::size_t> next{0};
  std::mutex done_mutex;  // only the progress count, once per case
  std::size_t done = 0;
  Progress bar(n, progress);
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= n) return;
      try {
        const SweepCase& c = sweep.cases[i];
        rows[i] = run(c.scenario, *models.at(c.scenario.model), c.solver).summary;  // trace dropped here
      } catch (...) {
        std::lock_guard lock(done_mutex);
        if (!error) error = std::current_exception();
        next.store(n);
        return;
      }
      std::lock_guard lock(done_mutex);
      bar.done(++done);
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return rows;
}

namespace {

// The descriptors of a summary, as in summary.json (solver, scenario, trajectory, k, period_s,
// dt, duration, status, diverged_reason).
void append_descriptors(std::string& out, const Summary& s) {
  append_field(out, s.solver), out += ',';
  append_field(out, s.scenario), out += ',';
  append_field(out, s.trajectory), out += ',';
  append(out, s.k), out += ',';
  append(out, s.period_s), out += ',';
  append(out, s.dt), out += ',';
  append(out, s.duration), out += ',';
  append_field(out, s.status), out += ',';
  append_field(out, s.diverged_reason);
}

// The metrics of the table whose machine_dependent flag is `timing`, as CSV (",v1,v2...").
void append_metrics(std::string& out, const Summary& s, bool timing) {
  const auto table = metric_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].machine_dependent != timing) continue;
    out += ',';
    if (table[i].kind == MetricKind::count && std::isfinite(s.values.at(i))) out += std::to_string(static_cast<long long>(s.values.at(i)));
    else append(out, s.values.at(i));
  }
}

std::string metric_header(bool timing) {
  std::string out;
  for (const auto& m : metric_table())
    if (m.machine_dependent == timing) out += "," + m.key;
  return out;
}

}  // namespace

std::string sweep_csv(const Sweep& sweep, const std::vector<Summary>& rows) {
  std::string out;
  for (const auto& k : sweep.keys) append_field(out, k), out += ',';
  out += "solver,scenario,trajectory,k,period_s,dt,duration,status,diverged_reason" + metric_header(false) + "\n";
  for (std::size_t i = 0; i < rows.size() && i < sweep.cases.size(); ++i) {
    for (const auto& v : sweep.cases[i].values) append_value(out, v), out += ',';
    append_descriptors(out, rows[i]);
    append_metrics(out, rows[i], false);
    out += '\n';
  }
  return out;
}

std::string sweep_timing_csv(const Sweep& sweep, const std::vector<Summary>& rows) {
  std::string out = "case,";
  for (const auto& k : sweep.keys) append_field(out, k), out += ',';
  out += "solver" + metric_header(true) + "\n";
  for (std::size_t i = 0; i < rows.size() && i < sweep.cases.size(); ++i) {
    out += std::to_string(i) + ',';
    for (const auto& v : sweep.cases[i].values) append_value(out, v), out += ',';
    append_field(out, rows[i].solver);
    append_metrics(out, rows[i], true);
    out += '\n';
  }
  return out;
}

void prepare_sweep_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(dir.string() + ": cannot create output folder" + (ec ? ": " + ec.message() : ""));
  const fs::path probe = dir / ".ikb_sweep_probe.tmp";
  { std::ofstream(probe, std::ios::binary | std::ios::trunc) << ""; }
  const bool ok = fs::exists(probe, ec);
  fs::remove(probe, ec);
  if (!ok) throw InputError(dir.string() + ": output folder is not writable");
}

void write_sweep(const fs::path& dir, const Sweep& sweep, const std::vector<Summary>& rows) {
  write_file_atomic(dir / "sweep.csv", sweep_csv(sweep, rows));
  write_file_atomic(dir / "sweep_timing.csv", sweep_timing_csv(sweep, rows));
}

}  // namespace ikb
