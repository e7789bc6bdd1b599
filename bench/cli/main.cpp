// ikbench: the command-line front end. Set-up errors (bad scenario, unknown solver, missing
// model) print one message naming the file and field and exit with status 2.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "ikb/error.hpp"
#include "ikb/runner/output.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/runner/table.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/runner/registry.hpp"

namespace {

struct RunOptions {
  std::string scenario;
  std::vector<std::string> solvers;
  std::string out;
};

int run_command(const RunOptions& o) {
  ikb::Scenario sc = ikb::load_scenario(o.scenario);
  if (!o.solvers.empty()) {
    for (const auto& s : o.solvers)
      if (!ikb::is_solver(s))
        throw ikb::InputError("--solver: unknown solver '" + s + "'; valid: " + ikb::solver_names());
    sc.solvers = o.solvers;
    sc.validate();
  }
  const ikb::RobotModel model(sc.model);
  model.site_id(sc.site);  // unknown site: fail before running anything
  const std::filesystem::path out =
      o.out.empty() ? std::filesystem::path("out") / sc.name : std::filesystem::path(o.out);

  std::vector<ikb::RunResult> runs;
  for (const auto& name : sc.solvers) runs.push_back(ikb::run_kinematic(sc, model, name));
  std::vector<ikb::Summary> rows;
  for (const auto& r : runs) {
    ikb::write_run(out, r);
    rows.push_back(r.summary);
  }
  std::printf("scenario %s (%s): k = %g 1/s, T = %g s, dt = %g s -> %s/\n", sc.name.c_str(),
              sc.file.c_str(), sc.trajectory.k, sc.duration, sc.dt, out.string().c_str());
  std::fputs(ikb::comparison_table(rows).c_str(), stdout);
  return 0;
}

int list_command() {
  for (const auto& s : ikb::solver_catalog())
    std::printf("%-13s %s\n", std::string(s.name).c_str(), std::string(s.description).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ikbench: benchmarks of inverse kinematics for redundant arms on MuJoCo"};
  app.require_subcommand(1);

  RunOptions run;
  auto* run_cmd = app.add_subcommand(
      "run", "Run a scenario with one or more solvers; write DIR/<solver>/trace.csv and "
             "summary.json and print a comparison table");
  run_cmd->add_option("scenario", run.scenario, "Scenario YAML file (e.g. scenarios/figure8.yaml)")
      ->required();
  run_cmd->add_option("--solver", run.solvers,
                      "Solver to run (repeatable); default: the scenario's `solvers` list. "
                      "See `ikbench list`");
  run_cmd->add_option("--out", run.out, "Output folder (default: out/<scenario name>)");

  auto* list_cmd = app.add_subcommand("list", "List the solvers with a one-line description");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*run_cmd) return run_command(run);
    if (*list_cmd) return list_command();
  } catch (const ikb::InputError& e) {
    std::fprintf(stderr, "ikbench: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ikbench: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
