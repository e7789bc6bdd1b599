#include "ikb/runner/sweep.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <iterator>
#include <system_error>

#include "ikb/core/error.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/core/version.hpp"
#include "ikb/runner/case_id.hpp"
#include "ikb/runner/output.hpp"
#include "ikb/runner/progress.hpp"
#include "ikb/runner/run_checks.hpp"
#include "ikb/runner/sweep_dir.hpp"
#include "ikb/runner/scenario_keys.hpp"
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

// The sweep's line after its n-th case of `total` (`before` more done already, counted in the
// totals shown): on a terminal a bar redrawn in place, else a line at every tenth of the cases.
void case_progress(const Progress& clock, std::size_t n, std::size_t total, std::size_t before, bool tty,
                   std::size_t& last_tenth) {
  const double elapsed = clock.elapsed();
  const double rate = elapsed > 0 ? static_cast<double>(n) / elapsed : 0.0;
  const double eta = Progress::eta(elapsed, static_cast<double>(n) / static_cast<double>(total));
  const std::size_t all = before + total, shown = before + n;
  if (tty) {
    constexpr int kWidth = 30;
    const int fill = static_cast<int>(kWidth * shown / all);
    std::fprintf(stderr, "\r[%s%s] %zu/%zu cases, %.2f cases/s, %.1f s, ETA %.1f s ", std::string(fill, '#').c_str(),
                 std::string(kWidth - fill, '.').c_str(), shown, all, rate, elapsed, eta);
    if (n == total) std::fputc('\n', stderr);
  } else {
    const std::size_t tenth = n * 10 / total;
    if (tenth > last_tenth) {
      last_tenth = tenth;
      std::fprintf(stderr, "sweep: %zu/%zu cases (%zu %%), %.2f cases/s, %.1f s, ETA %.1f s\n", shown, all,
                   shown * 100 / all, rate, elapsed, eta);
    }
  }
  std::fflush(stderr);
}

}  // namespace

namespace {

// The grid's dimensions: per swept key its values (as YAML text), the node that named it (for
// messages; null for the dimension the sweep adds itself) and, for a joint dimension, per value
// the scenario keys it sets together (else empty).
struct GridDims {
  std::vector<std::vector<std::string>> values;
  std::vector<YAML::Node> key_nodes;
  std::vector<std::vector<ScenarioOverrides>> joint;
};

// Whether `key`'s first part is a top-level scenario key (or `solver`).
bool is_scenario_key(const std::string& key) {
  const std::string top = key.substr(0, key.find('.'));
  if (top == "solver") return true;
  return std::any_of(scenario_keys().begin(), scenario_keys().end(), [&](const ScenarioKey& k) {
    return std::string_view(k.key).substr(0, std::string_view(k.key).find('.')) == top;
  });
}

// A joint dimension's values: each a mapping of scenario keys to values, set together in a case.
std::vector<ScenarioOverrides> joint_values(const YAML::Node& list, const std::string& path, const std::string& key) {
  std::vector<ScenarioOverrides> out;
  for (const auto& item : list) {
    const std::string at = where(path, item) + ": grid: " + key;
    if (!item.IsMap() || item.size() == 0)
      throw InputError(at + ": '" + key + "' is not a scenario key, so it is a joint dimension: every value must be "
                       "a non-empty mapping of scenario keys set together, e.g. {initial_posture: [...], "
                       "trajectory.from: [...]}");
    ScenarioOverrides ov;
    for (const auto& kv : item) {
      if (!kv.first.IsScalar()) throw InputError(at + ": keys must be plain names");
      const std::string k = kv.first.Scalar();
      if (k == "solver" || k == "solvers")
        throw InputError(at + ": " + k + ": the solver is its own dimension (grid key `solver`), not part of a joint one");
      ov.emplace_back(k, yaml_text(kv.second));
    }
    out.push_back(std::move(ov));
  }
  return out;
}

GridDims read_grid(const YAML::Node& grid, const std::string& path, Sweep& sw) {
  GridDims g;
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
    // a key that is no scenario key, its first value a mapping: a joint dimension
    const bool joint = !is_scenario_key(key) && kv.second[0].IsMap();
    g.joint.push_back(joint ? joint_values(kv.second, path, key) : std::vector<ScenarioOverrides>{});
    sw.keys.push_back(key);
    g.values.push_back(std::move(vs));
    g.key_nodes.push_back(kv.first);
  }
  return g;
}

Scenario base_scenario(const std::string& path, const Sweep& sw, const YAML::Node& scenario_root,
                       const ScenarioOverrides& base) {
  try {
    return load_scenario_over(sw.scenario_file, scenario_root, base);
  } catch (const InputError& e) {
    throw InputError(path + ": scenario: " + e.what());
  }
}

// `solver: [all]` becomes every solver of the catalog (plug-ins included; for pose reaching the
// position solvers first; other names beside it stay, once each); without a `solver` key, the
// scenario's own solvers are the last dimension.
void solver_dimension(const std::string& path, Sweep& sw, GridDims& g, const YAML::Node& scenario_root,
                      const ScenarioOverrides& base) {
  const auto solver_key = std::find(sw.keys.begin(), sw.keys.end(), "solver");
  if (solver_key == sw.keys.end()) {
    sw.keys.push_back("solver");
    g.values.push_back(base_scenario(path, sw, scenario_root, base).solvers);
    g.key_nodes.push_back(YAML::Node());
    g.joint.emplace_back();
    return;
  }
  auto& names = g.values[static_cast<std::size_t>(solver_key - sw.keys.begin())];
  if (std::find(names.begin(), names.end(), "all") != names.end())
    names = expand_all_solvers(names, base_scenario(path, sw, scenario_root, base).task == Task::pose_reaching);
}

// A bad case named by the grid key its message is about (the first one it mentions), else by all
// of its values.
std::string grid_culprit(const std::string& path, const Sweep& sw, const GridDims& g, std::size_t c,
                         const SweepCase& sc, const std::string& what) {
  auto mentions = [&](const std::string& field) {
    return what.find(": " + field + ":") != std::string::npos || what.find(": " + field + "[") != std::string::npos;
  };
  for (std::size_t d = 0; d < g.values.size(); ++d) {
    const std::string& k = sw.keys[d];
    bool named = mentions(k == "solver" ? "solvers" : k);
    if (!g.joint[d].empty()) {  // a joint dimension: by the keys of its value
      const auto v = std::find(g.values[d].begin(), g.values[d].end(), sc.values[d]) - g.values[d].begin();
      for (const auto& kv : g.joint[d][static_cast<std::size_t>(v)]) named = named || mentions(kv.first);
    }
    if (named) return where(path, g.key_nodes[d]) + ": grid: " + k + " = " + sc.values[d];
  }
  std::string culprit = path + ": case " + std::to_string(c) + " (";
  for (std::size_t d = 0; d < g.values.size(); ++d) culprit += (d ? ", " : "") + sw.keys[d] + " = " + sc.values[d];
  return culprit + ")";
}

// Every grid point in grid order (the last key varies fastest), each loaded and checked.
void build_cases(const std::string& path, Sweep& sw, const GridDims& g, const YAML::Node& scenario_root,
                 const ScenarioOverrides& base) {
  std::size_t total = 1;
  for (const auto& v : g.values) {
    if (total > kMaxCases / v.size())
      throw InputError(path + ": grid: more than " + std::to_string(kMaxCases) + " cases");
    total *= v.size();
  }
  const std::size_t solver_dim =
      static_cast<std::size_t>(std::find(sw.keys.begin(), sw.keys.end(), "solver") - sw.keys.begin());
  sw.cases.reserve(total);
  std::vector<std::size_t> idx(g.values.size(), 0);
  for (std::size_t c = 0; c < total; ++c) {
    SweepCase sc;
    ScenarioOverrides ov = base;
    for (std::size_t d = 0; d < g.values.size(); ++d) {
      sc.values.push_back(g.values[d][idx[d]]);
      if (g.joint[d].empty()) ov.emplace_back(sw.keys[d], g.values[d][idx[d]]);
      else ov.insert(ov.end(), g.joint[d][idx[d]].begin(), g.joint[d][idx[d]].end());
    }
    try {
      sc.scenario = load_scenario_over(sw.scenario_file, scenario_root, ov);
    } catch (const InputError& e) {
      throw InputError(grid_culprit(path, sw, g, c, sc, e.what()) + ": " + e.what());
    }
    sc.solver = sc.values[solver_dim];
    sc.id = case_id(sc.scenario, sc.solver);
    sw.cases.push_back(std::move(sc));
    for (std::size_t d = g.values.size(); d-- > 0;) {
      if (++idx[d] < g.values[d].size()) break;
      idx[d] = 0;
    }
  }
}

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
  std::string trace = "none";
  f.string("trace", trace, {"none", "csv"});
  sw.traces = trace == "csv";
  sw.file_hash = file_hash(path);
  if (!f.has("grid")) f.fail(root, "grid", "required: a mapping of dotted scenario keys to lists of values");
  const YAML::Node grid = f.child("grid");
  f.finish();
  if (!grid.IsMap() || grid.size() == 0)
    f.fail(grid, "grid", "must be a non-empty mapping of dotted scenario keys (trajectory.k, solver, "
                         "solver_params.qp-pdnn.gamma, ...) to lists of values");
  GridDims g = read_grid(grid, path, sw);
  YAML::Node scenario_root;  // the scenario file, read once; each case overlays a clone of it
  try {
    scenario_root = load_scenario_yaml(sw.scenario_file);
  } catch (const InputError& e) {
    throw InputError(path + ": scenario: " + e.what());
  }
  solver_dimension(path, sw, g, scenario_root, base);
  build_cases(path, sw, g, scenario_root, base);
  return sw;
}

namespace {

// Each distinct model of the cases, compiled once (shared_model); an unknown site fails here,
// before anything runs (the loader has already refused a start outside the limits).
std::map<std::string, std::shared_ptr<const RobotModel>> case_models(const Sweep& sweep,
                                                                     const std::vector<std::size_t>& cases) {
  std::map<std::string, std::shared_ptr<const RobotModel>> models;
  for (const std::size_t i : cases) {
    const Scenario& sc = sweep.cases[i].scenario;
    auto& m = models[sc.model];
    if (!m) m = shared_model(sc.model);
    m->site_id(sc.site);
  }
  return models;
}

}  // namespace

std::string sweep_csv(const Sweep& sweep, const std::vector<Summary>& rows) {
  const SweepGrid grid = sweep_grid(sweep);
  std::map<std::string, CaseRecord> records;
  for (std::size_t i = 0; i < rows.size() && i < sweep.cases.size(); ++i)
    records.emplace(sweep.cases[i].id, record_of(sweep.cases[i].id, rows[i]));
  return sweep_tables(grid, records).csv;
}

SweepGrid sweep_grid(const Sweep& sweep) {
  SweepGrid g;
  g.keys = sweep.keys;
  g.points.reserve(sweep.cases.size());
  for (const auto& c : sweep.cases) {
    GridPoint p;
    p.id = c.id;
    for (std::size_t d = 0; d < c.values.size(); ++d) {
      if (d) p.values += ',';
      append_csv_value(p.values, c.values[d]);
    }
    g.points.push_back(std::move(p));
  }
  return g;
}

std::string grid_csv(const SweepGrid& g) {
  std::string out = "id," + keys_csv(g.keys) + "\n";
  for (const auto& p : g.points) out += p.id + "," + p.values + "\n";
  return out;
}

SweepGrid parse_grid_csv(const std::string& text, const std::string& file) {
  SweepGrid g;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind("id,", 0) != 0) throw InputError(file + ": not a grid.csv (no 'id,' header)");
  // the keys: split the header (keys never hold a quote: they are dotted scenario keys)
  std::string rest = line.substr(3);
  for (std::size_t start = 0;;) {
    const auto comma = rest.find(',', start);
    g.keys.push_back(rest.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    const auto comma = line.find(',');
    if (comma != 16) throw InputError(file + ":" + std::to_string(n) + ": expected a 16-digit case id, then the values");
    g.points.push_back({line.substr(0, 16), line.substr(17)});
  }
  return g;
}

SweepManifest sweep_manifest(const Sweep& sweep, const SweepGrid& grid, const Shard& shard) {
  SweepManifest m;
  m.version = kVersion;
  m.name = sweep.name;
  m.file = sweep.file;
  m.file_hash = sweep.file_hash;
  m.grid_hash = hex16(fnv1a64(grid_csv(grid)));
  m.cases = grid.points.size();
  std::set<std::string> ids;
  for (const auto& p : grid.points) ids.insert(p.id);
  m.unique = ids.size();
  m.shard = shard;
  return m;
}

std::string manifest_text(const SweepManifest& m) {
  return "ikbench-sweep 1\nversion " + m.version + "\nname " + m.name + "\nfile " + m.file + "\nfile_hash " +
         m.file_hash + "\ngrid_hash " + m.grid_hash + "\ncases " + std::to_string(m.cases) + "\nunique " +
         std::to_string(m.unique) + "\nshard " + m.shard.text() + "\n";
}

SweepManifest parse_manifest(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != "ikbench-sweep 1")
    throw InputError(file + ": not a sweep manifest (first line is not 'ikbench-sweep 1')");
  SweepManifest m;
  std::set<std::string> seen;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    const std::string key = line.substr(0, sp), v = sp == std::string::npos ? "" : line.substr(sp + 1);
    seen.insert(key);
    if (key == "version") m.version = v;
    else if (key == "name") m.name = v;
    else if (key == "file") m.file = v;
    else if (key == "file_hash") m.file_hash = v;
    else if (key == "grid_hash") m.grid_hash = v;
    else if (key == "cases") m.cases = std::strtoull(v.c_str(), nullptr, 10);
    else if (key == "unique") m.unique = std::strtoull(v.c_str(), nullptr, 10);
    else if (key == "shard") m.shard = parse_shard(v, file + ": shard");
    else throw InputError(file + ": unknown line '" + key + "'");
  }
  for (const char* k : {"version", "name", "file_hash", "grid_hash", "shard"})
    if (!seen.count(k)) throw InputError(file + ": " + k + ": missing");
  return m;
}

SweepTables sweep_tables(const SweepGrid& grid, const std::map<std::string, CaseRecord>& records) {
  SweepTables t;
  const std::string keys = keys_csv(grid.keys);
  t.csv = keys + "," + result_columns() + "\n";
  t.timing = "case," + keys + ",solver" + timing_columns() + "\n";
  std::string failed;
  for (std::size_t i = 0; i < grid.points.size(); ++i) {
    const GridPoint& p = grid.points[i];
    const auto it = records.find(p.id);
    if (it == records.end()) throw InputError("case " + p.id + " (" + p.values + "): no result (internal)");
    const CaseRecord& r = it->second;
    t.csv += p.values + "," + r.row + "\n";
    t.timing += std::to_string(i) + "," + p.values + "," + r.timing + "\n";
    if (r.failed) {
      ++t.failed_cases;
      failed += p.id + "," + p.values + ",";
      append_csv_field(failed, r.error);
      failed += "\n";
    }
  }
  if (t.failed_cases) t.failed = "id," + keys + ",error\n" + failed;
  return t;
}

std::string keys_csv(const std::vector<std::string>& keys) {
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i) out += ',';
    append_csv_field(out, keys[i]);
  }
  return out;
}

void write_tables(const SweepDir& dir, const SweepTables& t) {
  dir.write_file("sweep.csv", t.csv);
  dir.write_file("sweep_timing.csv", t.timing);
  if (t.failed_cases) dir.write_file("failed.csv", t.failed);
  else dir.remove_file("failed.csv");
}

SweepReport run_sweep_in(const Sweep& sweep, const fs::path& out, const SweepRunOptions& o) {
  SweepReport rep;
  const SweepGrid grid = sweep_grid(sweep);
  rep.grid_points = grid.points.size();
  // the distinct cases (first grid point of each id), their costs and this shard's share
  std::vector<std::size_t> unique;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < sweep.cases.size(); ++i)
    if (seen.insert(sweep.cases[i].id).second) unique.push_back(i);
  rep.unique_cases = unique.size();
  std::vector<double> costs;
  for (const std::size_t i : unique) costs.push_back(case_cost(sweep.cases[i].scenario, sweep.cases[i].solver));
  const std::vector<std::size_t> shard_of = split_cases(costs, o.shard.count);
  std::vector<std::size_t> mine;
  for (std::size_t u = 0; u < unique.size(); ++u)
    if (shard_of[u] == o.shard.index) mine.push_back(unique[u]);
  rep.in_shard = mine.size();
  const auto models = case_models(sweep, mine);  // set-up errors before the folder is touched

  SweepDir dir(out, o.fresh);
  dir.write_file("grid.csv", grid_csv(grid));
  dir.write_file("sweep.manifest", manifest_text(sweep_manifest(sweep, grid, o.shard)));
  std::map<std::string, CaseRecord> records = dir.read_cases();
  std::vector<std::size_t> todo;
  for (const std::size_t i : mine) {
    const auto it = records.find(sweep.cases[i].id);
    if (it == records.end()) todo.push_back(i);
    else if (!it->second.failed) ++rep.skipped_done;
    else if (o.retry_failed) todo.push_back(i);
    else ++rep.skipped_failed;
  }
  if (rep.skipped_done || rep.skipped_failed)
    std::fprintf(stderr, "sweep: %zu of %zu cases already in %s/cases (skipped)%s\n",
                 rep.skipped_done + rep.skipped_failed, mine.size(), dir.path().c_str(),
                 rep.skipped_failed ? (", " + std::to_string(rep.skipped_failed) +
                                       " of them failed before: --retry-failed runs them again").c_str()
                                    : "");
  const Progress clock;  // (the lines come per case, not per interval)
  const bool tty = isatty(STDERR_FILENO) == 1;
  std::size_t done = 0, last_tenth = 0;
  // each case in a worker process (isolation.hpp): it writes its own case file; a crash, exit or
  // time-out is written here, as the case's failure
  run_isolated(
      todo.size(), IsolationOptions{o.jobs, o.case_timeout_s, o.step_timeout_s},
      [&](std::size_t k) {
        const SweepCase& c = sweep.cases[todo[k]];
        CaseRecord record;
        try {
          const RunResult r = run(c.scenario, *models.at(c.scenario.model), c.solver, {},
                                  sweep.traces ? TraceMode::keep : TraceMode::none);
          if (sweep.traces) dir.write_trace(c.id, r);
          record = record_of(c.id, r.summary);
        } catch (const OutputError&) {
          throw;  // the folder, not the case: the sweep stops (a resume reruns the case)
        } catch (const std::exception& e) {
          record = failed_record(c.id, c.scenario, c.solver, e.what());
        }
        dir.write_case(record);
        return std::string();
      },
      [&](std::size_t k, const std::string& reason) {
        const SweepCase& c = sweep.cases[todo[k]];
        dir.write_case(failed_record(c.id, c.scenario, c.solver, reason));
        std::fprintf(stderr, "sweep: case %s (%s): %s\n", c.id.c_str(), c.solver.c_str(), reason.c_str());
      },
      [&](std::size_t, const std::string&) {
        rep.ran += 1;
        ++done;
        if (o.progress) case_progress(clock, done, todo.size(), mine.size() - todo.size(), tty, last_tenth);
      });
  records = dir.read_cases();
  for (const std::size_t i : todo) {
    const auto it = records.find(sweep.cases[i].id);
    rep.failed_now += it == records.end() || it->second.failed;
  }
  if (o.shard.whole()) {
    const SweepTables t = sweep_tables(grid, records);
    write_tables(dir, t);
    rep.failed_cases = t.failed_cases;
    rep.wrote_tables = true;
  }
  return rep;
}

}  // namespace ikb
