#include "list_command.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "data_dir.hpp"
#include "ikb/core/version.hpp"
#include "ikb/runner/metrics.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/robots.hpp"
#include "ikb/runner/scenario_keys.hpp"
#include "ikb/trajectories/orientation.hpp"
#include "ikb/trajectories/trajectory.hpp"

namespace ikb::cli {
namespace {

using nlohmann::ordered_json;

const char* kind_name(ParamKind k) {
  switch (k) {
    case ParamKind::number: return "number";
    case ParamKind::integer: return "integer";
    case ParamKind::boolean: return "boolean";
    case ParamKind::choice: return "choice";
    case ParamKind::text: return "text";
    case ParamKind::vector: return "vector";
    case ParamKind::points: return "points";
  }
  return "?";
}

const char* task_kind(SolverKind k) {
  return k == SolverKind::exact ? "exact" : k == SolverKind::damped ? "damped" : "descent";
}

ordered_json params_json(const std::vector<ParamSpec>& specs) {
  ordered_json out = ordered_json::array();
  for (const auto& p : specs)
    out.push_back({{"key", p.key}, {"kind", kind_name(p.kind)}, {"unit", p.unit}, {"default", p.default_text()},
                   {"required", p.required}, {"allowed", p.allowed()}, {"description", p.description}});
  return out;
}

std::string list_json() {
  ordered_json doc;
  doc["version"] = kVersion;
  ordered_json& solvers = doc["solvers"] = ordered_json::array();
  for (const auto* s : solver_catalog())
    solvers.push_back({{"name", s->name}, {"description", s->description}, {"takes_bounds", s->takes_bounds},
                       {"task", task_kind(s->kind)}, {"solves_qp", s->solves_qp}, {"section", s->section_name()},
                       {"params", params_json(s->params)}});
  ordered_json& position = doc["position_solvers"] = ordered_json::array();
  for (const auto* s : position_solver_catalog())
    position.push_back({{"name", s->name}, {"description", s->description}, {"section", s->section_name()},
                        {"params", params_json(s->params)}});
  ordered_json& trajectories = doc["trajectories"] = ordered_json::array();
  for (const auto* t : trajectory_catalog())
    trajectories.push_back({{"type", t->type}, {"description", t->description}, {"params", params_json(t->params)}});
  doc["orientation"] = {{"params", params_json(orientation_params())}};
  ordered_json& robots = doc["robots"] = ordered_json::array();
  for (const auto& r : robot_folders(data_dir() / "models"))
    robots.push_back({{"name", r.name}, {"title", r.title}, {"folder", "models/" + r.name}});
  ordered_json& metrics = doc["metrics"] = ordered_json::array();
  for (const auto& m : metric_table())
    metrics.push_back({{"key", m.key}, {"unit", m.unit}, {"kind", m.kind == MetricKind::count ? "count" : "real"},
                       {"scope", m.scope == MetricScope::tracking ? "tracking" : "pose_reaching"},
                       {"machine_dependent", m.machine_dependent}, {"description", m.description}});
  ordered_json& keys = doc["scenario_keys"] = ordered_json::array();
  for (const auto& k : scenario_keys())
    keys.push_back({{"key", k.key}, {"unit", k.unit}, {"default", k.def}, {"allowed", k.allowed}, {"meaning", k.meaning}});
  return doc.dump(2) + "\n";
}

void print_params(const std::vector<ParamSpec>& specs) {
  for (const auto& p : specs)
    std::printf("    %-12s %s; %s%s\n", p.key.c_str(), p.description.c_str(), p.allowed().c_str(),
                p.required                  ? ", required"
                : p.default_text().empty() ? ", optional"
                                           : (", default " + p.default_text()).c_str());
}

void list_trajectories(bool params) {
  for (const auto* t : trajectory_catalog()) {
    std::printf("%-13s %s\n", t->type.c_str(), t->description.c_str());
    if (params) print_params(t->params);
  }
  std::printf("%-13s %s\n", "orientation", "any type's optional block trajectory.orientation (task: pose): the flange "
              "turned about one axis and back, R_d = Rot(a, phi(t)) R_start (docs/trajectories.md)");
  if (params) print_params(orientation_params());
}

void list_position(bool params) {
  for (const auto* s : position_solver_catalog()) {
    std::printf("%-13s %s\n", s->name.c_str(), s->description.c_str());
    if (params) {
      std::printf("    solver_params.%s:\n", s->section_name().c_str());
      print_params(s->params);
    }
  }
  std::printf("%-13s %s\n", "(velocity)", "every solver of `ikbench list`, iterated on the fixed target "
              "(pose_reaching.driver: dt, gain, step_cap)");
}

void list_solvers(bool params) {
  for (const auto* s : solver_catalog()) {
    std::printf("%-13s %s\n", s->name.c_str(), s->description.c_str());
    if (params) {
      std::printf("    bounds: %s; task: %s%s; solver_params.%s:\n",
                  s->takes_bounds ? "honours xi+-" : "ignores xi+- (theta clamped at the limits)", task_kind(s->kind),
                  s->solves_qp ? ", solves the QP" : "", s->section_name().c_str());
      print_params(s->params);
    }
  }
}

}  // namespace

int list_command(const ListOptions& o) {
  if (o.json) return std::fputs(list_json().c_str(), stdout) < 0 ? 1 : 0;
  if (o.trajectories) list_trajectories(o.params);
  else if (o.position) list_position(o.params);
  else list_solvers(o.params);
  return 0;
}

}  // namespace ikb::cli
