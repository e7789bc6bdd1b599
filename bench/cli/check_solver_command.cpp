#include "check_solver_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "data_dir.hpp"
#include "ikb/contract/contract.hpp"
#include "ikb/core/error.hpp"
#include "ikb/runner/plugins.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/scenario.hpp"

namespace ikb::cli {

int check_solver_command(const CheckSolverOptions& o) {
  if (!is_solver(o.solver))
    throw InputError("check-solver: unknown solver '" + o.solver + "'; valid: " + solver_names());
  const SolverEntry& entry = solver_entry(o.solver);
  const auto t0 = std::chrono::steady_clock::now();
  const auto models = data_dir() / "models" / "kuka_lwr";
  std::string scene = (models / "scene.xml").string();
  contract::Subject subject = contract::default_subject(entry, {7, (models / "kuka_lwr.urdf").string()});
  if (!o.scenario.empty()) {
    const Scenario sc = load_scenario(o.scenario);
    scene = sc.model;
    subject.params = sc.params_for(entry);
    subject.context = SolverContext{sc.dof, sc.urdf};
  }
  contract::RobotProblems robot(scene);
  const auto& plugged = plugin_solver_names();
  const bool plugin = std::find(plugged.begin(), plugged.end(), o.solver) != plugged.end();
  std::printf("check-solver %s (%s): %s\n  task %s, %s%s; %s; robot %s\n", entry.name.c_str(), plugin ? "plug-in" : "built-in",
              entry.description.c_str(),
              entry.kind == SolverKind::exact ? "exact" : entry.kind == SolverKind::damped ? "damped" : "descent",
              entry.takes_bounds ? "honours xi+-" : "ignores xi+-", entry.solves_qp ? ", solves the QP" : "",
              subject.params.describe().empty() ? "no parameters" : subject.params.describe().c_str(),
              scene.c_str());
  const auto checks = contract::run_contract(subject, robot);
  std::fputs(contract::contract_table(checks).c_str(), stdout);
  std::string failed;
  for (const auto& c : checks)
    if (c.outcome == contract::Outcome::fail) failed += (failed.empty() ? "" : ", ") + c.name;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (failed.empty()) std::printf("%s: pass (%.1f s)\n", entry.name.c_str(), s);
  else std::printf("%s: FAIL: %s (%.1f s)\n", entry.name.c_str(), failed.c_str(), s);
  return failed.empty() ? 0 : 1;
}

}  // namespace ikb::cli
