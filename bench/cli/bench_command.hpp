#pragma once
// `ikbench place ROBOT` and `ikbench bench ROBOT` (bench/cli/bench_command.cpp; docs/benchmark.md).
// ROBOT is a built-in robot (a folder models/<name>/ with robot.yaml) or a URDF file.
#include <CLI/CLI.hpp>

#include "case_limits.hpp"
#include "slurm_script.hpp"

#include <memory>
#include <string>

namespace ikb::cli {

struct BenchCliOptions {
  std::string robot, ee_link, base_link, out;
  std::vector<std::string> solvers;
  int postures = 8, samples = 20000, pose_samples = 1000;
  unsigned jobs = 0;
  std::string shard = "0/1";
  bool fresh = false, no_figures = false, retry_failed = false;
  CaseLimits limits;
  SlurmOptions slurm;
  std::vector<std::string> plugins;  // --plugin PATH of the command, passed on to the Slurm tasks
};

struct BenchCommands {
  CLI::App* place = nullptr;
  CLI::App* bench = nullptr;
  std::shared_ptr<BenchCliOptions> place_options = std::make_shared<BenchCliOptions>();
  std::shared_ptr<BenchCliOptions> bench_options = std::make_shared<BenchCliOptions>();
};

BenchCommands add_bench_commands(CLI::App& app);
// The exit status of the command given, or -1 if it was neither place nor bench.
int run_bench_commands(const BenchCommands& commands, const std::vector<std::string>& plugins);

}  // namespace ikb::cli
