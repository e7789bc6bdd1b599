// `ikbench sweep --slurm` and `ikbench bench --slurm` (slurm_script.hpp): a Slurm job array, one
// task per shard, and a final job that depends on it (Slurm's own sbatch; nothing else is needed
// on the cluster).
//   DIR/slurm/array.sbatch   task I runs shard I of N, into DIR/shards/I
//   DIR/slurm/merge.sbatch   joins the shards (afterok on the array)
//   DIR/slurm/logs/          the jobs' stdout and stderr
#include "slurm_script.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "ikb/core/error.hpp"
#include "ikb/core/atomic_file.hpp"
#include "ikb/runner/output.hpp"
#include "ikb/runner/sweep_dir.hpp"

namespace ikb::cli {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

namespace {

// Runs `sbatch --parsable ARGS` and returns the job id it prints on stdout (its stderr goes to
// `errors`, and into the message when it fails); throws InputError on failure.
std::string sbatch(const std::string& args, const fs::path& errors) {
  const std::string cmd = "sbatch --parsable " + args + " 2>" + shell_quoted(errors.string());
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw InputError("--submit: cannot run sbatch");
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (status != 0 || out.empty()) {
    std::string err = read_file_text(errors);
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    throw InputError("--submit: sbatch failed" + (err.empty() ? std::string(" (is Slurm installed? sbatch on PATH?)")
                                                             : ": " + err));
  }
  const auto semi = out.find(';');  // "ID;cluster"
  return out.substr(0, semi);
}


}  // namespace

void add_slurm_options(CLI::App& c, SlurmOptions& o, const std::string& what) {
  c.add_flag("--slurm", o.slurm,
             "Write a Slurm job array (one task per shard of the " + what + ") and a dependent job that joins the "
             "shards into DIR/slurm/ instead of running");
  c.add_option("--array-size", o.array_size, "With --slurm: array tasks = shards (default: min(10, cases))")
      ->check(CLI::Range(1u, 100000u));
  c.add_option("--partition", o.partition, "With --slurm: sbatch --partition");
  c.add_option("--time", o.time, "With --slurm: sbatch --time per array task (e.g. 1:00:00)");
  c.add_flag("--submit", o.submit, "With --slurm: submit both jobs with sbatch and print their ids");
}

void check_slurm_options(const SlurmOptions& o) {
  if (!o.slurm && (o.submit || o.array_size || !o.partition.empty() || !o.time.empty()))
    throw InputError("--submit, --array-size, --partition and --time go with --slurm");
  if (o.time.find_first_of(" \t\n'\"") != std::string::npos || o.partition.find_first_of(" \t\n'\"") != std::string::npos)
    throw InputError("--partition, --time: must be one word without quotes");
}

int write_slurm_jobs(const SlurmPlan& plan, const SlurmOptions& o) {
  check_slurm_options(o);
  const std::size_t n = o.array_size ? o.array_size : std::min<std::size_t>(10, std::max<std::size_t>(plan.cases, 1));
  std::error_code ec;
  const fs::path& dir = plan.dir;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("--slurm: cannot find this ikbench binary's path: " + ec.message());
  fs::create_directories(dir / "slurm" / "logs", ec);
  if (ec) throw InputError((dir / "slurm").string() + ": cannot create: " + ec.message());
  const std::string jobs = plan.jobs ? std::to_string(plan.jobs) : "1";
  std::string ikbench = shell_quoted(self.string());  // the tasks load the same plug-ins
  for (const auto& p : plan.plugins) ikbench += " --plugin " + shell_quoted(fs::absolute(p).lexically_normal().string());
  std::string head = "#!/bin/bash\n";
  if (!o.partition.empty()) head += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) head += "#SBATCH --time=" + o.time + "\n";

  const std::string shard = "\"${SLURM_ARRAY_TASK_ID}/" + std::to_string(n) + "\"";
  const std::string task_jobs = "\"${SLURM_CPUS_PER_TASK:-" + jobs + "}\"";
  const std::string task_out = shell_quoted((dir / "shards").string()) + "/\"${SLURM_ARRAY_TASK_ID}\"";
  const std::string array = head + "#SBATCH --job-name=ikb-" + plan.name + "\n#SBATCH --array=0-" +
                            std::to_string(n - 1) + "\n#SBATCH --cpus-per-task=" + jobs + "\n#SBATCH --output=" +
                            shell_quoted((dir / "slurm/logs/shard-%a.out").string()) +
                            "\n# Written by ikbench --slurm: task I runs shard I of " + std::to_string(n) +
                            "; rerunning a task resumes its shard.\nset -euo pipefail\nexec " + ikbench + " " +
                            plan.task(shard, task_jobs, task_out) + "\n";
  std::vector<std::string> shard_dirs;
  for (std::size_t i = 0; i < n; ++i) shard_dirs.push_back((dir / "shards" / std::to_string(i)).string());
  std::string final = head + "#SBATCH --job-name=ikb-" + plan.name + "-merge\n#SBATCH --output=" +
                      shell_quoted((dir / "slurm/logs/merge.out").string()) +
                      "\n# Written by ikbench --slurm: submit with --dependency=afterok:<array job id>.\n"
                      "set -euo pipefail\n";
  for (const std::string& args : plan.final(n, shard_dirs)) final += ikbench + " " + args + "\n";
  const fs::path a = dir / "slurm" / "array.sbatch", m = dir / "slurm" / "merge.sbatch";
  write_file_atomic(a, array);
  write_file_atomic(m, final);
  std::printf("slurm: %zu array tasks for %zu cases -> %s, %s\n", n, plan.cases, a.c_str(), m.c_str());
  if (!o.submit) {
    std::printf("submit: id=$(sbatch --parsable %s) && sbatch --dependency=afterok:${id%%%%;*} %s\n",
                shell_quoted(a.string()).c_str(), shell_quoted(m.string()).c_str());
    return 0;
  }
  const fs::path errors = dir / "slurm" / "logs" / "sbatch.err";
  const std::string array_id = sbatch(shell_quoted(a.string()), errors);
  std::string final_id;
  try {
    final_id = sbatch("--dependency=afterok:" + array_id + " " + shell_quoted(m.string()), errors);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + "; the array job " + array_id + " was submitted: scancel " + array_id);
  }
  std::printf("submitted: array job %s (%zu tasks), merge job %s -> %s\n", array_id.c_str(), n, final_id.c_str(),
              dir.c_str());
  return 0;
}

}  // namespace ikb::cli
