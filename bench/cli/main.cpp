// ikbench: the command-line front end. Set-up errors (bad scenario, unknown solver, missing
// model) print one message naming the file and field and exit with status 2.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "ikb/core/error.hpp"
#include "ikb/core/version.hpp"
#include "ikb/sim/model_cache.hpp"
#include "ikb/render/render.hpp"
#include "ikb/runner/isolation.hpp"
#include "ikb/runner/metrics.hpp"
#include "ikb/runner/output.hpp"
#include "ikb/runner/progress.hpp"
#include "ikb/runner/publish.hpp"
#include "ikb/runner/run_checks.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/runner/table.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/runner/registry.hpp"
#include "bench_command.hpp"
#include "case_limits.hpp"
#include "check_solver_command.hpp"
#include "list_command.hpp"
#include "plugin_option.hpp"
#include "report_command.hpp"
#include "sweep_command.hpp"

namespace {

struct RunOptions {
  std::string scenario;
  std::vector<std::string> solvers;
  std::string out;
  ikb::cli::CaseLimits limits;
};

int run_command(const RunOptions& o) {
  ikb::Scenario sc = ikb::load_scenario(o.scenario);
  if (!o.solvers.empty()) {
    for (const auto& s : o.solvers)
      if (sc.task == ikb::Task::pose_reaching ? !ikb::is_pose_reaching_solver(s) : !ikb::is_solver(s))
        throw ikb::InputError("--solver: unknown solver '" + s + "'; valid: " +
                              (sc.task == ikb::Task::pose_reaching ? ikb::pose_reaching_solver_names() : ikb::solver_names()));
    sc.solvers = o.solvers;
    sc.validate();
  }
  const ikb::RobotModel& model = *ikb::shared_model(sc.model);  // compiled once, by the loader
  model.site_id(sc.site);  // unknown site: fail before running anything
  const std::filesystem::path out =
      o.out.empty() ? std::filesystem::path("out") / sc.name : std::filesystem::path(o.out);

  ikb::PublishedDir pub(out, "run");  // every solver's folder replaced together, or none
  // each solver in a worker process, one after the other (ikb/runner/isolation.hpp): one that
  // crashes, exits or hangs is reported and the others are published
  std::vector<ikb::Summary> rows(sc.solvers.size());
  std::size_t failures = 0;
  ikb::run_isolated(
      sc.solvers.size(), ikb::IsolationOptions{1, o.limits.case_timeout_s, o.limits.step_timeout_s},
      [&](std::size_t i) {
        const std::string& name = sc.solvers[i];
        const ikb::RunResult r = ikb::run(sc, model, name, ikb::progress_hook(sc, name));
        ikb::write_run(pub.path(), r);  // one trace in memory at a time
        if (!r.summary.diverged_reason.empty())
          std::fprintf(stderr, "ikbench: %s: diverged: %s\n", name.c_str(), r.summary.diverged_reason.c_str());
        return ikb::encode_summary(r.summary);
      },
      [&](std::size_t i, const std::string& reason) {
        ++failures;
        std::fprintf(stderr, "ikbench: %s: %s; no results for it\n", sc.solvers[i].c_str(), reason.c_str());
        std::error_code ec;
        std::filesystem::remove_all(pub.path() / sc.solvers[i], ec);  // what it half wrote
        ikb::Summary& s = rows[i];
        s.solver = sc.solvers[i];
        s.trajectory = sc.task == ikb::Task::pose_reaching ? std::string(ikb::kPoseReaching) : sc.trajectory_type;
        s.status = "failed";
        s.values.assign(ikb::metric_table().size(), NAN);
      },
      [&](std::size_t i, const std::string& bytes) {
        if (!bytes.empty()) rows[i] = ikb::decode_summary(bytes);
      });
  pub.commit();
  if (failures)
    std::fprintf(stderr, "ikbench: warning: %zu of %zu solver(s) failed (status failed below); the others are in "
                 "%s/\n", failures, sc.solvers.size(), out.string().c_str());
  if (sc.task == ikb::Task::pose_reaching) {
    const ikb::PoseReachingSettings& p = sc.pose_reaching;
    std::printf("scenario %s (%s): pose reaching, %d queries (seed %llu), tolerance %g m, %g rad (%s), time limit "
                "%g s -> %s/\n", sc.name.c_str(), sc.file.c_str(), p.samples, static_cast<unsigned long long>(p.seed),
                p.tolerance.position, p.tolerance.orientation, p.tolerance.per_axis ? "per axis" : "norm",
                p.time_limit_s, out.string().c_str());
  } else {
    const std::string orientation = sc.orientation ? " + orientation (" + sc.orientation_params.describe() + ")" : "";
    std::printf("scenario %s (%s): %s (%s)%s, period %g s, T = %g s, dt = %g s -> %s/\n", sc.name.c_str(),
                sc.file.c_str(), sc.trajectory_type.c_str(), sc.trajectory_params.describe().c_str(),
                orientation.c_str(), sc.trajectory->period(), sc.duration, sc.dt, out.string().c_str());
  }
  std::fputs(ikb::comparison_table(rows).c_str(), stdout);
  return 0;
}

struct RenderCliOptions {
  std::string scenario, solver, out;
  ikb::render::RenderOptions render;
};

// Runs the scenario (cut to its first figure-eight period) with one solver and renders it.
int render_command(const RenderCliOptions& o) {
  if (!ikb::is_solver(o.solver))
    throw ikb::InputError("--solver: unknown solver '" + o.solver + "'; valid: " + ikb::solver_names());
  ikb::render::validate(o.render);
  if (o.render.video && ikb::render::find_ffmpeg().empty())
    throw ikb::InputError("render: ffmpeg not found on PATH (apt-get install ffmpeg), or pass --no-video");
  ikb::Scenario sc = ikb::load_scenario(o.scenario);
  if (sc.task == ikb::Task::pose_reaching)
    throw ikb::InputError(o.scenario + ": task: pose_reaching follows no path, so there is nothing to render; "
                          "its answers are in DIR/<solver>/queries.csv of `ikbench run`");
  sc.solvers = {o.solver};
  sc.duration = std::min(sc.duration, sc.trajectory->period());  // the first period
  sc.validate();
  const ikb::RobotModel& model = *ikb::shared_model(sc.model);  // compiled once, by the loader
  model.site_id(sc.site);
  const auto start = std::chrono::steady_clock::now();
  const ikb::RunResult run = ikb::run_kinematic(sc, model, o.solver);
  const auto r = ikb::render::render_run(sc, model, run, o.solver, o.out, o.render);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("render %s with %s: %d frames of %dx%d, t = 0..%.3g s at %.3gx speed (%g fps) -> %s/ "
              "(frames/, still.png%s) in %.1f s\n",
              sc.name.c_str(), o.solver.c_str(), r.frames, o.render.width, o.render.height, r.simulated_s,
              r.speedup, o.render.fps, o.out.c_str(),
              r.video.empty() ? "" : (", " + r.video.filename().string()).c_str(), wall);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ikbench: benchmarks of inverse kinematics for redundant arms on MuJoCo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("ikbench ") + ikb::kVersion);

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
  ikb::cli::add_case_limit_options(*run_cmd, run.limits);

  RenderCliOptions render;
  auto* render_cmd = app.add_subcommand(
      "render", "Run one period of a scenario's trajectory with one solver and render it "
                "off-screen (OSMesa): DIR/frames/frame_00000.png..., DIR/still.png and DIR/<solver>.mp4");
  render_cmd->add_option("scenario", render.scenario, "Scenario YAML file (e.g. scenarios/figure8.yaml)")
      ->required();
  render_cmd->add_option("--solver", render.solver, "Solver to run (see `ikbench list`)")->required();
  render_cmd->add_option("--out", render.out, "Output folder")->required();
  render_cmd->add_option("--width", render.render.width, "Image width, pixels")->capture_default_str();
  render_cmd->add_option("--height", render.render.height, "Image height, pixels")->capture_default_str();
  render_cmd->add_option("--fps", render.render.fps, "Video frame rate, frames per second")
      ->capture_default_str();
  render_cmd->add_option("--every-s", render.render.every_s,
                         "Simulated seconds between frames (default 1/15: at 30 fps the video plays "
                         "at 2x speed, about 3.9 s for the paper's k = 0.4)");
  render_cmd->add_flag("--no-video", [&render](std::int64_t) { render.render.video = false; },
                       "Write only the PNG frames and the still (no ffmpeg needed)");

  const ikb::cli::SweepCommands sweeps = ikb::cli::add_sweep_commands(app);
  const ikb::cli::BenchCommands benches = ikb::cli::add_bench_commands(app);

  ikb::cli::ListOptions list;
  auto* list_cmd = app.add_subcommand("list", "List the solvers with a one-line description");
  list_cmd->add_flag("--params", list.params, "Also list each one's declared parameters (defaults, ranges, units)");
  list_cmd->add_flag("--trajectories", list.trajectories, "List the trajectory types instead of the solvers");
  list_cmd->add_flag("--position", list.position,
                     "List the position solvers of pose reaching (task: pose_reaching) instead");
  list_cmd->add_flag("--json", list.json,
                     "Print everything as one JSON document: solvers and position solvers with their parameters, "
                     "trajectory types, robots, metrics (key, unit, kind) and scenario keys");

  auto* schema_cmd = app.add_subcommand(
      "schema", "Print the summary schema as JSON: run descriptors, statuses and every metric "
                "(key, unit, kind, description) of summary.json and sweep.csv");

  ikb::cli::ReportOptions report;
  auto* report_cmd = app.add_subcommand(
      "report", "Rerun the paper's experiments (runs, sweeps, renders) into DIR/data/ and write "
                "DIR/report.md and its figures with scripts/report.py (IKB_REPORT_SCRIPT overrides it)");
  report_cmd->add_option("--out", report.out, "Output folder")->capture_default_str();
  report_cmd->add_option("--jobs", report.jobs, "Worker threads (default: the number of cores)")
      ->check(CLI::Range(1u, 1024u));
  report_cmd->add_flag("--video", report.video, "Also render an MP4 per solver (needs ffmpeg)");

  ikb::cli::CheckSolverOptions check;
  auto* check_cmd = app.add_subcommand(
      "check-solver", "Run the solver contract (task met, bounds, singular J, determinism, heap "
                      "allocations, KKT vs qp-exact; then a timed loop whose every call is checked for its "
                      "output, allocations, the FP environment and the control period) on one solver, each "
                      "part in a worker process (a crash, exit or hang fails that part), and print the "
                      "table; exit 0 if every check passes, 1 if one fails");
  check_cmd->add_option("solver", check.solver, "Solver name (see `ikbench list`)")->required();
  check_cmd->add_option("--scenario", check.scenario,
                        "Take the solver's parameters (solver_params:) and the 7-joint arm from this scenario "
                        "(default: declared defaults, the KUKA LWR)");
  ikb::cli::add_case_limit_options(*check_cmd, check.limits);

  // each command's help names the page of docs/ that explains it (installed in share/ikbench/docs)
  app.footer("Documentation: docs/getting-started.md (start here); every page is listed in README.md.");
  const std::pair<CLI::App*, const char*> pages[] = {
      {run_cmd, "docs/getting-started.md (outputs), docs/scenarios.md (the scenario keys)"},
      {render_cmd, "docs/getting-started.md (Renders)"},
      {sweeps.sweep, "docs/studies.md"},
      {sweeps.merge, "docs/studies.md (Shards and merging)"},
      {benches.place, "docs/robots.md, docs/benchmark.md (Placement)"},
      {benches.bench, "docs/benchmark.md, docs/robots.md"},
      {list_cmd, "docs/solvers.md, docs/trajectories.md"},
      {schema_cmd, "docs/getting-started.md (What a run writes)"},
      {report_cmd, "docs/paper.md, docs/reference-report.md"},
      {check_cmd, "docs/solvers.md (check-solver: the contract)"},
  };
  for (const auto& [sub, page] : pages) sub->footer(std::string("Documentation: ") + page);

  std::vector<std::string> plugins;
  for (auto* sub : {run_cmd, sweeps.sweep, report_cmd, render_cmd, list_cmd, check_cmd, benches.bench, benches.place})
    ikb::cli::add_plugin_option(*sub, plugins);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // bad command line: one line, exit 2 like any bad input
    std::fprintf(stderr, "ikbench: error: %s (see ikbench --help)\n", e.what());
    return 2;
  }
  try {
    ikb::cli::load_plugins(plugins);
    if (*run_cmd) return run_command(run);
    if (*list_cmd) return ikb::cli::list_command(list);
    if (*schema_cmd) return std::fputs(ikb::metrics_schema_json().c_str(), stdout) < 0 ? 1 : 0;
    if (const int code = ikb::cli::run_sweep_commands(sweeps, plugins); code >= 0) return code;
    if (const int code = ikb::cli::run_bench_commands(benches, plugins); code >= 0) return code;
    if (*render_cmd) return render_command(render);
    if (*report_cmd) return ikb::cli::report_command(report);
    if (*check_cmd) return ikb::cli::check_solver_command(check);
  } catch (const ikb::InputError& e) {
    std::fprintf(stderr, "ikbench: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ikbench: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
