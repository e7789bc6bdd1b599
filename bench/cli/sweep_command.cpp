// `ikbench sweep FILE [--shard I/N] [--fresh] [--retry-failed] [--slurm ...]` and
// `ikbench merge DIR... [--out OUT]` (docs/design.md, "Sweeps").
#include "sweep_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "ikb/core/error.hpp"
#include "ikb/runner/shard.hpp"
#include "ikb/runner/sweep.hpp"
#include "ikb/runner/sweep_dir.hpp"

namespace ikb::cli {
namespace {

namespace fs = std::filesystem;

void warn_failed(const SweepReport& r, const fs::path& out) {
  if (r.failed_now || r.failed_cases)
    std::fprintf(stderr, "ikbench: warning: %zu case(s) failed (status failed in sweep.csv, errors in %s); "
                         "fix the cause and rerun with --retry-failed\n",
                 std::max(r.failed_now, r.failed_cases),
                 r.wrote_tables ? (out / "failed.csv").c_str() : (out / "cases").c_str());
}

// Task I: `sweep FILE --shard I/N --out DIR/shards/I`; then `merge DIR/shards/* --out DIR`.
int slurm_sweep(const SweepCliOptions& o, const Sweep& sweep) {
  SlurmPlan plan;
  plan.name = sweep.name;
  plan.dir = fs::absolute(o.out.empty() ? fs::path("out") / sweep.name : fs::path(o.out)).lexically_normal();
  { SweepDir checked(plan.dir, false); }  // DIR: a sweep folder (marker), not another writer's
  plan.cases = sweep.cases.size();
  plan.jobs = o.jobs;
  plan.plugins = o.plugins;
  const std::string file = shell_quoted(fs::absolute(o.file).lexically_normal().string());
  plan.task = [file, limits = case_limit_arguments(o.limits)](const std::string& shard, const std::string& jobs,
                                                            const std::string& out) {
    return "sweep " + file + " --shard " + shard + " --jobs " + jobs + " --out " + out + limits;
  };
  plan.final = [dir = plan.dir](std::size_t, const std::vector<std::string>& shards) {
    std::string merge = "merge";
    for (const auto& s : shards) merge += " " + shell_quoted(s);
    return std::vector<std::string>{merge + " --out " + shell_quoted(dir.string())};
  };
  return write_slurm_jobs(plan, o.slurm);
}

int sweep_command(const SweepCliOptions& o) {
  const Shard shard = parse_shard(o.shard);
  if (o.slurm.slurm && !shard.whole()) throw InputError("--slurm: runs every shard itself; leave out --shard");
  check_slurm_options(o.slurm);
  const Sweep sweep = load_sweep(o.file);
  if (o.slurm.slurm) return slurm_sweep(o, sweep);
  fs::path out = o.out.empty() ? fs::path("out") / sweep.name : fs::path(o.out);
  const auto start = std::chrono::steady_clock::now();
  SweepRunOptions ro;
  ro.jobs = o.jobs;
  ro.shard = shard;
  ro.fresh = o.fresh;
  ro.retry_failed = o.retry_failed;
  ro.case_timeout_s = o.limits.case_timeout_s;
  ro.step_timeout_s = o.limits.step_timeout_s;
  const SweepReport r = run_sweep_in(sweep, out, ro);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("sweep %s (%s): %zu grid points, %zu distinct cases", sweep.name.c_str(), sweep.scenario_file.c_str(),
              r.grid_points, r.unique_cases);
  if (!shard.whole()) std::printf(", shard %s: %zu", shard.text().c_str(), r.in_shard);
  std::printf("; ran %zu, skipped %zu already done -> %s/%s in %.1f s\n", r.ran, r.skipped_done + r.skipped_failed,
              out.string().c_str(), r.wrote_tables ? "sweep.csv, sweep_timing.csv" : "cases/", wall);
  if (!shard.whole())
    std::printf("when every shard is done: ikbench merge DIR_0 ... DIR_%zu --out OUT\n", shard.count - 1);
  warn_failed(r, out);
  return 0;
}

int merge_command(const MergeCliOptions& o) {
  std::vector<fs::path> dirs(o.dirs.begin(), o.dirs.end());
  std::string name;
  if (o.out.empty()) throw InputError("merge: --out OUT is required (the folder of the merged sweep)");
  const SweepReport r = merge_sweeps(dirs, o.out);
  std::printf("merge: %zu shard folder(s), %zu distinct cases, %zu grid points -> %s/sweep.csv, sweep_timing.csv\n",
              dirs.size(), r.unique_cases, r.grid_points, o.out.c_str());
  warn_failed(r, o.out);
  return 0;
}

}  // namespace

SweepCommands add_sweep_commands(CLI::App& app) {
  SweepCommands c;
  SweepCliOptions& s = *c.sweep_options;
  c.sweep = app.add_subcommand(
      "sweep", "Run a scenario over the Cartesian product of parameter grids (a sweep file) in several "
               "worker processes (a case that crashes, exits or hangs fails alone, with the reason); each case is written to DIR/cases/<id>.case as it finishes, a rerun skips the cases "
               "already there, and DIR/sweep.csv (identical for any --jobs, shards or interruptions) and "
               "DIR/sweep_timing.csv are assembled at the end");
  c.sweep->add_option("file", s.file, "Sweep YAML file (e.g. scenarios/sweep_k.yaml)")->required();
  c.sweep->add_option("--jobs", s.jobs, "Worker processes (default: the number of cores)")->check(CLI::Range(1u, 1024u));
  c.sweep->add_option("--out", s.out, "Output folder (default: out/<sweep name>)");
  c.sweep->add_option("--shard", s.shard,
                      "Run only shard I of N (I/N, 0 <= I < N; a deterministic split balanced by expected "
                      "cost); merge the shards' folders with `ikbench merge`");
  c.sweep->add_flag("--fresh", s.fresh, "Start over: remove the folder's case files first (default: resume)");
  c.sweep->add_flag("--retry-failed", s.retry_failed,
                    "Run the cases that failed in an earlier run again (crashes and time-outs included)");
  add_case_limit_options(*c.sweep, s.limits);
  add_slurm_options(*c.sweep, s.slurm, "sweep");

  MergeCliOptions& m = *c.merge_options;
  c.merge = app.add_subcommand(
      "merge", "Check that sweep folders are the shards of one sweep (same sweep file, version and grid) "
               "holding every case exactly once, and write OUT/sweep.csv as one unsharded run would");
  c.merge->add_option("dirs", m.dirs, "The shards' output folders")->required();
  c.merge->add_option("--out", m.out, "Folder of the merged sweep (may be one of the inputs)")->required();
  return c;
}

int run_sweep_commands(const SweepCommands& c, const std::vector<std::string>& plugins) {
  c.sweep_options->plugins = plugins;
  if (*c.sweep) return sweep_command(*c.sweep_options);
  if (*c.merge) return merge_command(*c.merge_options);
  return -1;
}

}  // namespace ikb::cli
