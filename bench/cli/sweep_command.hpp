#pragma once
// `ikbench sweep` and `ikbench merge` (bench/cli/sweep_command.cpp; `sweep --slurm` through
// slurm_script.hpp). main.cpp adds them and dispatches to them.
#include <CLI/CLI.hpp>

#include "case_limits.hpp"
#include "slurm_script.hpp"

#include <memory>
#include <string>
#include <vector>

namespace ikb::cli {

struct SweepCliOptions {
  std::string file, out, shard = "0/1";
  unsigned jobs = 0;
  bool fresh = false, retry_failed = false;
  CaseLimits limits;
  SlurmOptions slurm;
  std::vector<std::string> plugins;  // --plugin PATH of the command, passed on to the Slurm tasks
};

struct MergeCliOptions {
  std::vector<std::string> dirs;
  std::string out;
};

struct SweepCommands {
  CLI::App* sweep = nullptr;
  CLI::App* merge = nullptr;
  std::shared_ptr<SweepCliOptions> sweep_options = std::make_shared<SweepCliOptions>();
  std::shared_ptr<MergeCliOptions> merge_options = std::make_shared<MergeCliOptions>();
};

SweepCommands add_sweep_commands(CLI::App& app);
// The exit status of the command given, or -1 if it was neither sweep nor merge. Throws
// InputError for bad input.
int run_sweep_commands(const SweepCommands& commands, const std::vector<std::string>& plugins);

}  // namespace ikb::cli
