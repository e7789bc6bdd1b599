// `ikbench place ROBOT` and `ikbench bench ROBOT` (bench_command.hpp).
#include "bench_command.hpp"

#include "case_limits.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "data_dir.hpp"
#include "ikb/core/error.hpp"
#include "ikb/core/atomic_file.hpp"
#include "ikb/runner/output.hpp"
#include "ikb/runner/publish.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/robots.hpp"
#include "ikb/runner/shard.hpp"
#include "ikb/runner/sweep_dir.hpp"
#include "ikb/suite/bench.hpp"

namespace ikb::cli {
namespace {

namespace fs = std::filesystem;

// A YAML double-quoted scalar (a path may hold spaces, quotes, colons or a leading '#').
std::string yaml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

struct RobotSource {
  std::string label;     // the built-in's name or the URDF's stem
  std::string fragment;  // YAML of the robot's scenario keys, for DIR/scenarios/robot.yaml
};

// A built-in robot (models/<name>/robot.yaml) or a URDF file, as a scenario fragment written
// into `scenarios` (paths relative to it where they can be).
RobotSource resolve_robot(const BenchCliOptions& o, const fs::path& scenarios) {
  const fs::path builtin = data_dir() / "models" / o.robot / "robot.yaml";
  std::error_code ec;
  const auto rel = [&](const fs::path& p) {
    const fs::path a = fs::absolute(p);
    const fs::path r = fs::relative(a, fs::absolute(scenarios), ec);
    return (ec || r.empty() ? a : r).generic_string();
  };
  if (o.robot.find('/') == std::string::npos && fs::is_regular_file(builtin, ec)) {
    if (!o.ee_link.empty() || !o.base_link.empty())
      throw InputError("--ee-link/--base-link: for a URDF; " + o.robot + " is a built-in robot (models/" + o.robot + "/)");
    return {o.robot, "extends: " + yaml_quoted(rel(builtin)) + "\n"};
  }
  const fs::path urdf(o.robot);
  if (urdf.extension() != ".urdf" || !fs::is_regular_file(urdf, ec)) {
    std::string names;
    for (const RobotFolder& r : robot_folders(data_dir() / "models")) names += (names.empty() ? "" : ", ") + r.name;
    throw InputError("ROBOT '" + o.robot + "': neither a built-in robot (" + names + ") nor a .urdf file");
  }
  if (o.ee_link.empty()) throw InputError("--ee-link: required with a URDF (the link whose frame is the flange)");
  std::string f = "robot: " + yaml_quoted(rel(urdf)) + "\nee_link: " + yaml_quoted(o.ee_link) + "\n";
  if (!o.base_link.empty()) f += "base_link: " + yaml_quoted(o.base_link) + "\n";
  f += "H: identity   # eq. 5 with H = I: the URDF's arm has no weights of its own\n";
  return {urdf.stem().string(), f};
}

PlaceOptions place_options(const BenchCliOptions& o) {
  PlaceOptions po;
  po.postures = o.postures;
  po.samples = o.samples;
  return po;
}

int place_command(const BenchCliOptions& o) {
  const fs::path dir = o.out.empty() ? fs::path("out") / "place" : fs::path(o.out);
  const RobotSource src = resolve_robot(o, dir / "scenarios");
  check_robot_fragment(src.fragment, dir, o.robot);
  claim_output_folder(dir, "place");  // after the robot is checked: a bad ROBOT creates nothing
  const Placement p = place_in(src.label, src.fragment, dir, place_options(o));
  std::fputs(placement_summary(p).c_str(), stdout);
  std::printf("-> %s (reach, region, and per path its trajectory block and start postures)\n",
              (dir / "place.yaml").c_str());
  return 0;
}

// The bench's own arguments (robot, links, solvers, sizes) for the Slurm tasks, paths absolute.
std::string bench_args(const BenchCliOptions& o) {
  const fs::path robot(o.robot);
  std::string a = "bench " + shell_quoted(robot.extension() == ".urdf" ? fs::absolute(robot).lexically_normal().string() : o.robot);
  if (!o.ee_link.empty()) a += " --ee-link " + shell_quoted(o.ee_link);
  if (!o.base_link.empty()) a += " --base-link " + shell_quoted(o.base_link);
  for (const auto& s : o.solvers) a += " --solver " + shell_quoted(s);
  return a + " --postures " + std::to_string(o.postures) + " --samples " + std::to_string(o.samples) +
         " --pose-samples " + std::to_string(o.pose_samples) + case_limit_arguments(o.limits);
}

// Task I: `bench ROBOT --shard I/N --out DIR/shards/I --no-figures`; then `merge` of the shards'
// sweep folders into DIR/sweep and `bench ROBOT --out DIR`, which finds every case done and scores.
int slurm_bench(const BenchCliOptions& o, const fs::path& dir, std::size_t cases) {
  SlurmPlan plan;
  plan.name = "bench";
  plan.dir = fs::absolute(dir).lexically_normal();
  plan.cases = cases;
  plan.jobs = o.jobs;
  plan.plugins = o.plugins;
  const std::string args = bench_args(o);
  plan.task = [args](const std::string& shard, const std::string& jobs, const std::string& out) {
    return args + " --shard " + shard + " --jobs " + jobs + " --no-figures --out " + out;
  };
  plan.final = [args, root = plan.dir, figures = !o.no_figures](std::size_t, const std::vector<std::string>& shards) {
    std::string merge = "merge";
    for (const auto& s : shards) merge += " " + shell_quoted((fs::path(s) / "sweep").string());
    return std::vector<std::string>{merge + " --out " + shell_quoted((root / "sweep").string()),
                                    args + (figures ? "" : " --no-figures") + " --out " + shell_quoted(root.string())};
  };
  return write_slurm_jobs(plan, o.slurm);
}

int bench_command(const BenchCliOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const Shard shard = parse_shard(o.shard);
  if (o.slurm.slurm && !shard.whole()) throw InputError("--slurm: runs every shard itself; leave out --shard");
  check_slurm_options(o.slurm);
  fs::path dir = o.out;
  if (dir.empty()) {
    const fs::path urdf(o.robot);
    dir = fs::path("out") / "bench" / (urdf.extension() == ".urdf" ? urdf.stem() : urdf);
  }
  const RobotSource src = resolve_robot(o, dir / "scenarios");
  std::vector<std::string> solvers, position;
  if (o.solvers.empty()) {
    for (const auto* e : solver_catalog()) solvers.push_back(e->name);
    for (const auto* e : position_solver_catalog()) position.push_back(e->name);
  } else {
    for (const auto& s : o.solvers) {
      if (is_solver(s)) solvers.push_back(s);
      else if (is_pose_reaching_solver(s)) position.push_back(s);
      else throw InputError("--solver: unknown solver '" + s + "'; valid: " + solver_names() + "; position: " +
                            pose_reaching_solver_names());
    }
  }
  check_robot_fragment(src.fragment, dir, o.robot);
  claim_output_folder(dir, "bench");  // after the robot and solvers are checked: bad input creates nothing
  const BenchPlan plan = plan_bench(src.label, src.fragment, dir, place_options(o), solvers, position, o.pose_samples);
  std::fputs(placement_summary(plan.placement).c_str(), stdout);
  if (o.slurm.slurm) return slurm_bench(o, dir, plan.sweep.cases.size());
  SweepRunOptions ro;
  ro.jobs = o.jobs;
  ro.shard = shard;
  ro.fresh = o.fresh;
  ro.retry_failed = o.retry_failed;
  ro.case_timeout_s = o.limits.case_timeout_s;
  ro.step_timeout_s = o.limits.step_timeout_s;
  const SweepReport rep = run_sweep_in(plan.sweep, dir / "sweep", ro);
  if (!shard.whole()) {
    std::printf("bench %s: shard %s: ran %zu of %zu cases -> %s/sweep/cases/; merge the shards' sweep folders "
                "with `ikbench merge`, then rerun `ikbench bench` on the merged folder's parent\n",
                src.label.c_str(), shard.text().c_str(), rep.ran, rep.in_shard, dir.c_str());
    return 0;
  }
  const std::vector<BenchResult> results = bench_results(plan, read_case_files(dir / "sweep"));
  const std::vector<FamilyRanking> ranking = score_bench(results);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomic(dir / "bench.json", bench_json(plan, results, ranking, wall));
  write_file_atomic(dir / "bench.md", bench_markdown(plan, ranking, wall));
  if (!o.no_figures) {
    const std::string script = (data_dir() / "scripts" / "bench_report.py").string();
    const std::string cmd = "/usr/bin/python3 '" + script + "' '" + dir.string() + "'";
    if (std::system(cmd.c_str()) != 0)
      std::fprintf(stderr, "ikbench: warning: %s failed: no figures/ or bench.html (bench.json and bench.md are "
                           "written)\n", script.c_str());
  }
  for (const FamilyRanking& f : ranking) std::printf("%-13s pick %s\n", f.family.c_str(), f.pick.c_str());
  std::printf("bench %s: %zu cases (ran %zu, %zu already done) in %.1f s -> %s/bench.md, bench.json, bench.html\n",
              src.label.c_str(), plan.sweep.cases.size(), rep.ran, rep.skipped_done + rep.skipped_failed, wall,
              dir.c_str());
  return 0;
}

void add_robot_options(CLI::App& c, BenchCliOptions& o) {
  c.add_option("robot", o.robot, "A built-in robot (a folder of models/ with robot.yaml) or a URDF file")->required();
  c.add_option("--ee-link", o.ee_link, "With a URDF: the link whose frame is the flange");
  c.add_option("--base-link", o.base_link, "With a URDF: the link the chain starts from (default: the root)");
  c.add_option("--postures", o.postures, "Start postures per path")->check(CLI::Range(1, 64))->capture_default_str();
  c.add_option("--samples", o.samples, "Postures sampled for the dexterous region")
      ->check(CLI::Range(100, 1000000))->capture_default_str();
}

}  // namespace

BenchCommands add_bench_commands(CLI::App& app) {
  BenchCommands c;
  BenchCliOptions& p = *c.place_options;
  c.place = app.add_subcommand(
      "place", "Place the standard paths in a robot's workspace: print and write DIR/place.yaml (the reach from "
               "the shoulder's arc, a dexterous region, per path a center, scale and rotation, and start postures)");
  add_robot_options(*c.place, p);
  c.place->add_option("--out", p.out, "Output folder (default: out/place)");

  BenchCliOptions& b = *c.bench_options;
  c.bench = app.add_subcommand(
      "bench", "Benchmark every solver on a robot: the standard paths placed (ikbench place), each from "
               "--postures start postures, and the pose-reaching set, as one resumable sweep; scored by the rule of "
               "docs/benchmark.md into DIR/bench.json, bench.md, bench.html and figures/");
  add_robot_options(*c.bench, b);
  c.bench->add_option("--solver", b.solvers, "Solver to run (repeatable; default: every solver and position solver)");
  c.bench->add_option("--pose-samples", b.pose_samples, "Queries of the pose-reaching set (0: none)")
      ->check(CLI::Range(0, 1000000))->capture_default_str();
  c.bench->add_option("--jobs", b.jobs, "Worker processes (default: the number of cores)")->check(CLI::Range(1u, 1024u));
  c.bench->add_option("--out", b.out, "Output folder (default: out/bench/<robot>)");
  c.bench->add_option("--shard", b.shard, "Run only shard I of N of the cases (I/N), into DIR/sweep/cases");
  c.bench->add_flag("--fresh", b.fresh, "Start over: remove the case files of an earlier run first");
  c.bench->add_flag("--retry-failed", b.retry_failed,
                    "Run the cases that failed in an earlier run again (crashes and time-outs included)");
  add_case_limit_options(*c.bench, b.limits);
  c.bench->add_flag("--no-figures", b.no_figures, "Write bench.json and bench.md only (no figures/, bench.html)");
  add_slurm_options(*c.bench, b.slurm, "bench's cases");
  return c;
}

int run_bench_commands(const BenchCommands& c, const std::vector<std::string>& plugins) {
  c.bench_options->plugins = plugins;
  if (*c.place) return place_command(*c.place_options);
  if (*c.bench) return bench_command(*c.bench_options);
  return -1;
}

}  // namespace ikb::cli
