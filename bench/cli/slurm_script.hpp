#pragma once
// Slurm job arrays (bench/cli/slurm_script.cpp), for `ikbench sweep --slurm` and `ikbench bench
// --slurm`: a job array whose task I runs shard I of N into DIR/shards/I, and a job that depends on
// it (afterok) and joins the shards. Written to DIR/slurm/array.sbatch and merge.sbatch, logs in
// DIR/slurm/logs/; every path single-quoted for bash.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ikb::cli {

struct SlurmOptions {
  bool slurm = false, submit = false;
  unsigned array_size = 0;  // 0: min(10, cases)
  std::string partition, time;
};
// --slurm, --array-size, --partition, --time, --submit on a subcommand; `what` names its work.
void add_slurm_options(CLI::App& command, SlurmOptions& options, const std::string& what);
// InputError unless the options go together (the others need --slurm) and are single words.
void check_slurm_options(const SlurmOptions& options);

struct SlurmPlan {
  std::string name;            // the job name: ikb-<name>
  std::filesystem::path dir;   // the output folder (absolute)
  std::size_t cases = 0;       // for the default array size and the message
  unsigned jobs = 0;           // threads per task (0: 1)
  std::vector<std::string> plugins;
  // The ikbench arguments of array task I, given the shell words of its shard ("I/N"), its thread
  // count and its output folder (DIR/shards/I).
  std::function<std::string(const std::string& shard, const std::string& jobs, const std::string& out)> task;
  // The ikbench argument lists the final job runs in order, given N and DIR/shards/0 ... N−1.
  std::function<std::vector<std::string>(std::size_t n, const std::vector<std::string>& shard_dirs)> final;
};
// Writes both scripts; with options.submit, submits them (sbatch --parsable) and prints the ids.
int write_slurm_jobs(const SlurmPlan& plan, const SlurmOptions& options);

// A word for bash, single-quoted.
std::string shell_quoted(const std::string& s);

}  // namespace ikb::cli
