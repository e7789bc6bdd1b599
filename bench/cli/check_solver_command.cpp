#include "check_solver_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "data_dir.hpp"
#include "ikb/contract/contract.hpp"
#include "ikb/contract/position_contract.hpp"
#include "ikb/core/error.hpp"
#include "ikb/runner/byte_codec.hpp"
#include "ikb/runner/isolation.hpp"
#include "ikb/runner/plugins.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/model_cache.hpp"

namespace ikb::cli {

namespace {

// The rows of a part, as bytes from its worker: per row the outcome and three texts.
std::string encode_checks(const std::vector<contract::Check>& checks) {
  ByteWriter w;
  for (const auto& c : checks) {
    w.value(c.outcome);
    w.text(c.name), w.text(c.figure), w.text(c.threshold);
  }
  return w.take();
}

std::vector<contract::Check> decode_checks(const std::string& bytes) {
  std::vector<contract::Check> out;
  ByteReader r(bytes, "check-solver: a part's result");
  while (!r.done()) {
    contract::Check c;
    c.outcome = r.value<contract::Outcome>();
    c.name = r.text(), c.figure = r.text(), c.threshold = r.text();
    out.push_back(std::move(c));
  }
  return out;
}

// Prints the table and the verdict line, with the task tolerance the solver's declared kind
// gets and what it measured; 0 pass, 1 fail.
int verdict(const std::string& name, const std::vector<contract::Check>& checks, std::chrono::steady_clock::time_point t0) {
  std::fputs(contract::contract_table(checks).c_str(), stdout);
  std::string failed, tolerance;
  for (const auto& c : checks) {
    if (c.outcome == contract::Outcome::fail) failed += (failed.empty() ? "" : ", ") + c.name;
    if (c.name.rfind("task (", 0) == 0 && c.outcome != contract::Outcome::skip)
      tolerance += "; " + c.name + " " + c.figure + " against " + c.threshold;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (failed.empty()) std::printf("%s: pass (%.1f s%s)\n", name.c_str(), s, tolerance.c_str());
  else std::printf("%s: FAIL: %s (%.1f s%s)\n", name.c_str(), failed.c_str(), s, tolerance.c_str());
  return failed.empty() ? 0 : 1;
}

// The contract's parts, each in a worker process (ikb/runner/isolation.hpp): a part whose solver
// crashes, exits or hangs fails with the reason, and the other parts still run.
std::vector<contract::Check> isolated_contract(const contract::Subject& subject, contract::RobotProblems& robot,
                                               double period_s, const CaseLimits& limits) {
  const std::vector<contract::NamedCheck> parts = contract::contract_checks(period_s);
  std::vector<std::vector<contract::Check>> rows(parts.size());
  run_isolated(
      parts.size(), IsolationOptions{1, limits.case_timeout_s, limits.step_timeout_s},
      [&](std::size_t i) { return encode_checks(parts[i].run(subject, robot)); },
      [&](std::size_t i, const std::string& reason) {
        rows[i] = {{parts[i].name, contract::Outcome::fail, reason, "no crash, exit or time-out"}};
      },
      [&](std::size_t i, const std::string& bytes) {
        if (!bytes.empty()) rows[i] = decode_checks(bytes);
      });
  std::vector<contract::Check> out;
  for (auto& r : rows) out.insert(out.end(), r.begin(), r.end());
  return out;
}

bool is_plugin(const std::string& name) {
  const auto& plugged = plugin_solver_names();
  return std::find(plugged.begin(), plugged.end(), name) != plugged.end();
}

// A position solver (pose reaching): the position contract on the LWR, or on --scenario's robot.
int check_position_solver(const CheckSolverOptions& o, const PositionSolverEntry& entry) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto models = data_dir() / "models" / "kuka_lwr";
  std::string scene = (models / "scene.xml").string(), site = "ee", shown = scene;
  contract::PositionSubject subject =
      contract::default_subject(entry, {7, (models / "kuka_lwr.urdf").string()});
  if (!o.scenario.empty()) {
    const Scenario sc = load_scenario(o.scenario);
    scene = sc.model;
    shown = sc.ee_link.empty() ? sc.model : sc.urdf + " (ee_link " + sc.ee_link + ")";
    site = sc.site;
    subject.params = sc.params_for(entry.section_name());
    subject.context = SolverContext{sc.dof, sc.urdf, sc.ee_offset};
  }
  const RobotModel& model = *shared_model(scene);
  std::printf("check-solver %s (%s position solver): %s\n  %s; robot %s\n", entry.name.c_str(),
              is_plugin(entry.name) ? "plug-in" : "built-in", entry.description.c_str(),
              subject.params.describe().empty() ? "no parameters" : subject.params.describe().c_str(), shown.c_str());
  std::vector<contract::Check> checks;
  run_isolated(
      1, IsolationOptions{1, o.limits.case_timeout_s, o.limits.step_timeout_s},
      [&](std::size_t) { return encode_checks(contract::run_position_contract(subject, model, site)); },
      [&](std::size_t, const std::string& reason) {
        checks = {{"position contract", contract::Outcome::fail, reason, "no crash, exit or time-out"}};
      },
      [&](std::size_t, const std::string& bytes) {
        if (!bytes.empty()) checks = decode_checks(bytes);
      });
  return verdict(entry.name, checks, t0);
}

}  // namespace

int check_solver_command(const CheckSolverOptions& o) {
  if (const PositionSolverEntry* position = find_position_solver(o.solver)) return check_position_solver(o, *position);
  if (!is_solver(o.solver))
    throw InputError("check-solver: unknown solver '" + o.solver + "'; valid: " + pose_reaching_solver_names());
  const SolverEntry& entry = solver_entry(o.solver);
  const auto t0 = std::chrono::steady_clock::now();
  const auto models = data_dir() / "models" / "kuka_lwr";
  std::string scene = (models / "scene.xml").string();
  contract::Subject subject = contract::default_subject(entry, {7, (models / "kuka_lwr.urdf").string()});
  std::string shown = scene;
  double period = 1e-3;  // the paper scenario's control period
  if (!o.scenario.empty()) {
    const Scenario sc = load_scenario(o.scenario);
    period = sc.dt;
    scene = sc.model;  // an MJCF path, or a URDF robot's model-cache key
    shown = sc.ee_link.empty() ? sc.model : sc.urdf + " (ee_link " + sc.ee_link + ")";
    subject.params = sc.params_for(entry);
    subject.context = SolverContext{sc.dof, sc.urdf, sc.ee_offset};
  }
  contract::RobotProblems robot(scene);
  const bool plugin = is_plugin(o.solver);
  std::printf("check-solver %s (%s): %s\n  task %s, %s%s; %s; robot %s\n", entry.name.c_str(), plugin ? "plug-in" : "built-in",
              entry.description.c_str(),
              entry.kind == SolverKind::exact ? "exact" : entry.kind == SolverKind::damped ? "damped" : "descent",
              entry.takes_bounds ? "honours xi+-" : "ignores xi+-", entry.solves_qp ? ", solves the QP" : "",
              subject.params.describe().empty() ? "no parameters" : subject.params.describe().c_str(),
              shown.c_str());
  return verdict(entry.name, isolated_contract(subject, robot, period, o.limits), t0);
}

}  // namespace ikb::cli
