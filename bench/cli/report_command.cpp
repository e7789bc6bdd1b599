// `ikbench report`: runs the paper's experiments and writes what scripts/report.py reads:
//   DIR/data/kinematic/<solver>/{trace.csv,summary.json}   figure8.yaml, qp-pdnn, dls, qp-exact
//   DIR/data/dynamic/<solver>/{trace.csv,summary.json}     figure8_robot_lwr.yaml (published servo)
//   DIR/data/dynamic_stiff/qp-pdnn/{trace.csv,summary.json} figure8_robot.yaml (stiff ideal servo)
//   DIR/data/limit/<solver>/{trace.csv,summary.json}       figure8_limit.yaml, qp-pdnn and dls
//   DIR/data/{sweep_k,solvers,gamma_mu,dt,lag,steps_dt,posture,robot_servo}/{sweep.csv,sweep_timing.csv}
//                                                          scenarios/report/*.yaml (solvers/: plus
//                                                          the --plugin solvers, Figs. 10 and 13)
//   DIR/data/renders/<solver>/still.png (+ <solver>.mp4 with --video)
//   DIR/data/manifest.json                                 paths relative to the source tree
// Everything (the script's report.md and figures included) is built in a temporary folder beside
// DIR and renamed into place at the end, replacing DIR whole (ikb/runner/publish.hpp); on any
// failure or SIGINT/SIGTERM the temporary folder is removed, so an existing DIR is left as it was.
#include "report_command.hpp"

#include <nlohmann/json.hpp>
#include "report_robots.hpp"

#include "ikb/core/version.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "data_dir.hpp"
#include "ikb/sim/model_cache.hpp"
#include "ikb/core/error.hpp"
#include "ikb/render/render.hpp"
#include "ikb/core/atomic_file.hpp"
#include "ikb/runner/isolation.hpp"
#include "ikb/runner/output.hpp"
#include "ikb/runner/plugins.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/publish.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/runner/sweep.hpp"
#include "ikb/sim/robot_model.hpp"

extern char** environ;

namespace ikb::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kPython = "/usr/bin/python3";

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using Timings = std::vector<std::pair<std::string, double>>;

struct RunTask {
  const Scenario* scenario;
  const RobotModel* model;
  std::string solver;
  fs::path out;
};

// Runs the tasks in `jobs` worker processes, the engine of `ikbench run` and `sweep`; each writes
// DIR/<solver>/{trace.csv,summary.json}. A task that crashes or hangs fails the report, naming it.
void run_tasks(const std::vector<RunTask>& tasks, unsigned jobs) {
  IsolationOptions io;
  io.jobs = jobs;
  io.case_timeout_s = kDefaultCaseTimeout;
  io.step_timeout_s = kDefaultStepTimeout;
  std::string failures;
  run_isolated(
      tasks.size(), io,
      [&](std::size_t i) {
        const RunTask& t = tasks[i];
        write_run(t.out, run(*t.scenario, *t.model, t.solver));
        return std::string();
      },
      [&](std::size_t i, const std::string& reason) {
        failures += (failures.empty() ? "" : "; ") + tasks[i].solver + " on " + tasks[i].scenario->file + ": " + reason;
      },
      [](std::size_t, const std::string&) {});
  if (!failures.empty()) throw InputError("report: a traced run failed: " + failures);
}

// Runs `python3 script --data DATA --out OUT`, its output passing through; returns its status.
int run_script(const std::string& script, const fs::path& data, const fs::path& out, std::string& why) {
  std::vector<std::string> args{kPython, script, "--data", data.string(), "--out", out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  pid_t pid = 0;
  if (const int rc = posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), environ); rc != 0) {
    why = std::string("cannot start ") + kPython + ": " + std::strerror(rc);
    return -1;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) {
      why = std::string("waitpid: ") + std::strerror(errno);
      return -1;
    }
  if (WIFEXITED(status)) {
    if (WEXITSTATUS(status) != 0) why = "exited with status " + std::to_string(WEXITSTATUS(status));
    return WEXITSTATUS(status);
  }
  why = "killed by signal " + std::to_string(WTERMSIG(status));
  return -1;
}

// Everything the report runs, loaded and validated before anything is written (InputError names
// the file and the field).
struct ReportInputs {
  fs::path source;
  std::string f_kin, f_dyn, f_stiff, f_lim;
  Scenario kin, dyn, lim, stiff;
  const RobotModel* model = nullptr;      // the paper's arm
  const RobotModel* dyn_model = nullptr;  // the same arm, the published servos
  std::vector<ReportRobot> robots;
  std::vector<SingularRun> singular;
  std::vector<std::pair<std::string, std::string>> sweep_files;  // name, file
  std::vector<Sweep> sweeps;
};

const std::vector<std::string>& paper_pair() {
  static const std::vector<std::string> pair{"qp-pdnn", "dls"};
  return pair;
}

// The external tools the report needs: checked before the ~minute of runs.
void check_tools(const ReportOptions& o, const std::string& script) {
  if (access(kPython, X_OK) != 0)
    throw InputError(std::string("report: ") + kPython + " not found (apt-get install python3 python3-matplotlib)");
  if (!fs::is_regular_file(script))
    throw InputError("report: plotting script " + script + " not found (set IKB_REPORT_SCRIPT to override)");
  render::validate(render::RenderOptions{});  // the stills: refused here if built without the renderer
  if (o.video && render::find_ffmpeg().empty())
    throw InputError("report: --video: ffmpeg not found on PATH (apt-get install ffmpeg)");
}

ReportInputs load_inputs(const fs::path& source) {
  ReportInputs in;
  in.source = source;
  const fs::path scenarios = source / "scenarios";
  in.f_kin = (scenarios / "figure8.yaml").string();
  in.f_dyn = (scenarios / "figure8_robot_lwr.yaml").string();
  in.f_stiff = (scenarios / "figure8_robot.yaml").string();
  in.f_lim = (scenarios / "figure8_limit.yaml").string();
  for (const char* name : {"sweep_k", "solvers", "gamma_mu", "dt", "lag", "steps_dt", "posture", "robot_servo"})
    in.sweep_files.emplace_back(name, (scenarios / "report" / (std::string(name) + ".yaml")).string());
  in.kin = load_scenario(in.f_kin);
  in.dyn = load_scenario(in.f_dyn);
  in.lim = load_scenario(in.f_lim);
  in.stiff = load_scenario(in.f_stiff);
  // the robot sections (report_robots.hpp): the robots of models/ with their scenario files
  in.robots = report_robots(source / "models", scenarios, in.kin.model);
  const auto robot_sweeps = robot_sweep_files(in.robots, scenarios);
  in.sweep_files.insert(in.sweep_files.end(), robot_sweeps.begin(), robot_sweeps.end());
  in.singular = load_singular_scenarios(in.robots, scenarios);
  for (const auto& [name, file] : in.sweep_files) in.sweeps.push_back(load_sweep(file));  // `solver: [all]`: plug-ins too
  in.model = shared_model(in.kin.model).get();  // compiled once, by the loader
  in.model->site_id(in.kin.site);
  if (in.stiff.model != in.kin.model || in.lim.model != in.kin.model)
    throw InputError("report: figure8_robot.yaml and figure8_limit.yaml must use figure8.yaml's model");
  in.dyn_model = shared_model(in.dyn.model).get();
  in.dyn_model->site_id(in.dyn.site);
  return in;
}

// The singular paths from seeded start postures (after the output folder is checked: the IK
// search takes a while): sweep files kept in DATA/posture_sweeps/, loaded like the others.
void add_posture_sweeps(ReportInputs& in, const fs::path& data) {
  const fs::path folder = data / "posture_sweeps";
  fs::create_directories(folder);
  for (const auto& [name, file] : posture_sweep_files(in.singular, folder)) {
    in.sweep_files.emplace_back(name, file);
    in.sweeps.push_back(load_sweep(file));
  }
}

std::vector<RunTask> run_tasks_of(const ReportInputs& in, const fs::path& data) {
  std::vector<RunTask> tasks;
  for (const auto& s : paper_pair()) tasks.push_back({&in.dyn, in.dyn_model, s, data / "dynamic"});  // the longest first
  tasks.push_back({&in.stiff, in.model, "qp-pdnn", data / "dynamic_stiff"});
  for (const auto& s : paper_pair()) tasks.push_back({&in.kin, in.model, s, data / "kinematic"});
  tasks.push_back({&in.kin, in.model, "qp-exact", data / "kinematic"});  // Fig. 5's exact QP
  for (const auto& s : paper_pair()) tasks.push_back({&in.lim, in.model, s, data / "limit"});
  for (const auto& sr : in.singular)
    for (const auto& s : singular_trace_solvers())
      tasks.push_back({&sr.scenario, shared_model(sr.scenario.model).get(), s, data / sr.path / sr.robot});
  return tasks;
}

// One sweep with the engine of `ikbench sweep`: cases in worker processes, so a crashing or
// hanging (plug-in) solver fails its cases (status failed, failed.csv), not the report.
void run_report_sweep(const Sweep& sw, const std::string& name, const fs::path& data, unsigned jobs) {
  SweepRunOptions ro;
  ro.jobs = jobs;
  ro.progress = isatty(STDERR_FILENO) != 0;
  const SweepReport r = run_sweep_in(sw, data / name, ro);
  if (r.failed_cases)
    std::fprintf(stderr, "report: sweep %s: %zu of %zu cases failed (data/%s/failed.csv)\n", name.c_str(),
                 r.failed_cases, sw.cases.size(), name.c_str());
}

// The stills (and with --video the videos) of the paper's pair over the first period.
void render_stills(const ReportInputs& in, const fs::path& data, bool video) {
  for (const auto& solver : paper_pair()) {
    Scenario sc = in.kin;
    sc.solvers = {solver};
    sc.duration = std::min(sc.duration, sc.trajectory->period());  // the first period
    sc.validate();
    const RunResult r = run_kinematic(sc, *in.model, solver);
    render::RenderOptions ro;
    if (!video) {
      ro.video = false;
      ro.every_s = sc.duration;  // two frames: t = 0 and the end of the period
    }
    const fs::path d = data / "renders" / solver;
    render::render_run(sc, *in.model, r, solver, d, ro);
    fs::remove_all(d / "frames");  // the still (and the video) are what the report uses
  }
}

// DATA/manifest.json, before the script (it reads it): a file of the source tree relative to it,
// one the report generated (data/posture_sweeps/) relative to the report's folder.
void write_manifest(const ReportInputs& in, const fs::path& report_dir, const Timings& timings, unsigned jobs,
                    bool video) {
  auto rel = [&](const std::string& f) {
    const fs::path in_report = fs::relative(f, report_dir);
    const bool ours = !in_report.empty() && *in_report.begin() != "..";
    return (ours ? in_report : fs::relative(f, in.source)).generic_string();
  };
  using nlohmann::ordered_json;
  ordered_json m;
  m["scenarios"] = {{"kinematic", rel(in.f_kin)}, {"dynamic", rel(in.f_dyn)}, {"dynamic_stiff", rel(in.f_stiff)},
                    {"limit", rel(in.f_lim)}};
  ordered_json& sweep_list = m["sweeps"] = ordered_json::object();
  for (const auto& [name, file] : in.sweep_files) sweep_list[name] = rel(file);
  ordered_json& times = m["timings_s"] = ordered_json::object();
  for (const auto& [name, s] : timings) times[name] = std::round(s * 1000) / 1000;  // ms
  m["jobs"] = jobs;
  m["video"] = video;
  ordered_json& plugin_list = m["plugin_solvers"] = ordered_json::object();  // name -> "<.so> <hash>"
  for (const std::string& name : plugin_solver_names()) plugin_list[name] = plugin_origin(name);
  m["ikbench_version"] = ikb::kVersion;
  write_file_atomic(report_dir / "data" / "manifest.json", m.dump(2) + "\n");
  write_file_atomic(report_dir / "data" / "robots.json", robots_json(in.robots, in.singular));
}

}  // namespace

int report_command(const ReportOptions& o) {
  const auto t_start = Clock::now();
  const fs::path source = data_dir();
  const char* env_script = std::getenv("IKB_REPORT_SCRIPT");
  const std::string script =
      env_script && *env_script ? std::string(env_script) : (source / "scripts" / "report.py").string();
  const unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  check_tools(o, script);
  const auto t_load = Clock::now();
  ReportInputs in = load_inputs(source);
  Timings timings{{"load", seconds_since(t_load)}};

  PublishedDir pub(o.out, "report");  // DIR's temporary folder
  const fs::path tmp = pub.path(), data = tmp / "data";
  fs::create_directories(data);
  add_posture_sweeps(in, data);

  auto step = [&](const std::string& name, const std::string& what, auto&& fn) {
    std::fprintf(stderr, "report: %s ...\n", what.c_str());
    const auto t0 = Clock::now();
    fn();
    const double s = seconds_since(t0);
    timings.emplace_back(name, s);
    std::fprintf(stderr, "report: %s ... %.1f s\n", what.c_str(), s);
  };
  const std::vector<RunTask> tasks = run_tasks_of(in, data);
  step("runs", "kinematic, dynamic, limit, reach and wrist runs (" + std::to_string(tasks.size()) + " runs, " +
                   std::to_string(jobs) + " jobs)", [&] { run_tasks(tasks, jobs); });
  for (std::size_t i = 0; i < in.sweeps.size(); ++i) {
    const std::string& name = in.sweep_files[i].first;
    step("sweep_" + name, "sweep " + name + " (" + std::to_string(in.sweeps[i].cases.size()) + " cases, " +
                              std::to_string(jobs) + " jobs)",
         [&] { run_report_sweep(in.sweeps[i], name, data, jobs); });
  }
  step("renders", std::string("renders (stills") + (o.video ? " and videos)" : ")"),
       [&] { render_stills(in, data, o.video); });
  write_manifest(in, tmp, timings, jobs, o.video);
  step("script", "report.py", [&] {
    std::string why;
    if (run_script(script, data, tmp, why) != 0)
      throw InputError("report: " + script + " " + why + " (nothing written to " + o.out + ")");
  });
  pub.commit();

  std::fprintf(stderr, "report: total %.1f s ->", seconds_since(t_start));
  for (const auto& [name, s] : timings) std::fprintf(stderr, " %s %.1f s", name.c_str(), s);
  std::fprintf(stderr, "\n");
  std::printf("report -> %s/ (report.md, data/) in %.1f s\n", o.out.c_str(), seconds_since(t_start));
  return 0;
}

}  // namespace ikb::cli
