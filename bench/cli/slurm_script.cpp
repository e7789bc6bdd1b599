// `ikbench sweep FILE --slurm`: a Slurm job array, one task per shard, and a merge job that
// depends on it (Slurm's own sbatch; nothing else is needed on the cluster).
//   DIR/slurm/array.sbatch   task I runs `ikbench sweep FILE --shard I/N --out DIR/shards/I`
//   DIR/slurm/merge.sbatch   `ikbench merge DIR/shards/0 ... --out DIR` (afterok on the array)
//   DIR/slurm/logs/          the jobs' stdout and stderr
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "ikb/core/error.hpp"
#include "ikb/runner/output.hpp"
#include "ikb/runner/sweep_dir.hpp"
#include "sweep_command.hpp"

namespace ikb::cli {
namespace {

namespace fs = std::filesystem;

// A word for bash, single-quoted.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs `sbatch --parsable ARGS` and returns the job id it prints; throws InputError on failure.
std::string sbatch(const std::string& args) {
  const std::string cmd = "sbatch --parsable " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw InputError("--submit: cannot run sbatch");
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (status != 0 || out.empty())
    throw InputError("--submit: sbatch failed" + (out.empty() ? std::string(" (is Slurm installed? sbatch on PATH?)")
                                                             : ": " + out));
  const auto semi = out.find(';');  // "ID;cluster"
  return out.substr(0, semi);
}

}  // namespace

int slurm_command(const SweepCliOptions& o, const std::string& name, std::size_t cases) {
  if (o.time.find_first_of(" \t\n'\"") != std::string::npos || o.partition.find_first_of(" \t\n'\"") != std::string::npos)
    throw InputError("--partition, --time: must be one word without quotes");
  const std::size_t n = o.array_size ? o.array_size : std::min<std::size_t>(10, std::max<std::size_t>(cases, 1));
  std::error_code ec;
  const fs::path dir = fs::absolute(o.out.empty() ? fs::path("out") / name : fs::path(o.out)).lexically_normal();
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("--slurm: cannot find this ikbench binary's path: " + ec.message());
  const fs::path file = fs::absolute(o.file).lexically_normal();
  { SweepDir checked(dir, false); }  // DIR: a sweep folder (marker), not another writer's
  fs::create_directories(dir / "slurm" / "logs", ec);
  if (ec) throw InputError((dir / "slurm").string() + ": cannot create: " + ec.message());
  const std::string jobs = o.jobs ? std::to_string(o.jobs) : "1";
  std::string plugin_args;  // the array tasks load the same plug-ins
  for (const auto& p : o.plugins) plugin_args += " --plugin " + quoted(fs::absolute(p).lexically_normal().string());
  std::string head = "#!/bin/bash\n";
  if (!o.partition.empty()) head += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) head += "#SBATCH --time=" + o.time + "\n";

  std::string array = head + "#SBATCH --job-name=ikb-" + name + "\n#SBATCH --array=0-" + std::to_string(n - 1) +
                      "\n#SBATCH --cpus-per-task=" + jobs + "\n#SBATCH --output=" + (dir / "slurm/logs/shard-%a.out").string() +
                      "\n# Written by ikbench sweep --slurm: task I runs shard I of " + std::to_string(n) +
                      "; rerunning a task resumes its shard.\nset -euo pipefail\nexec " + quoted(self.string()) +
                      plugin_args + " sweep " + quoted(file.string()) + " --shard \"${SLURM_ARRAY_TASK_ID}/" + std::to_string(n) +
                      "\" --jobs \"${SLURM_CPUS_PER_TASK:-" + jobs + "}\" --out " + quoted((dir / "shards").string()) +
                      "/\"${SLURM_ARRAY_TASK_ID}\"\n";
  std::string merge = head + "#SBATCH --job-name=ikb-" + name + "-merge\n#SBATCH --output=" +
                      (dir / "slurm/logs/merge.out").string() +
                      "\n# Written by ikbench sweep --slurm: submit with --dependency=afterok:<array job id>.\n"
                      "set -euo pipefail\nexec " + quoted(self.string()) + " merge";
  for (std::size_t i = 0; i < n; ++i) merge += " " + quoted((dir / "shards" / std::to_string(i)).string());
  merge += " --out " + quoted(dir.string()) + "\n";
  const fs::path a = dir / "slurm" / "array.sbatch", m = dir / "slurm" / "merge.sbatch";
  write_file_atomic(a, array);
  write_file_atomic(m, merge);
  std::printf("slurm: %zu array tasks for %zu grid points -> %s, %s\n", n, cases, a.c_str(), m.c_str());
  if (!o.submit) {
    std::printf("submit: id=$(sbatch --parsable %s) && sbatch --dependency=afterok:${id%%%%;*} %s\n", a.c_str(), m.c_str());
    return 0;
  }
  const std::string array_id = sbatch(quoted(a.string()));
  const std::string merge_id = sbatch("--dependency=afterok:" + array_id + " " + quoted(m.string()));
  std::printf("submitted: array job %s (%zu tasks), merge job %s -> %s/sweep.csv\n", array_id.c_str(), n,
              merge_id.c_str(), dir.c_str());
  return 0;
}

}  // namespace ikb::cli
