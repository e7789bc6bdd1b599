#include "report_robots.hpp"

#include <nlohmann/json.hpp>

#include "ikb/core/atomic_file.hpp"
#include "ikb/place/placement.hpp"
#include "ikb/sim/model_cache.hpp"
#include "ikb/sim/robot_model.hpp"

#include <algorithm>
#include <fstream>
#include <cstdio>

namespace ikb::cli {

namespace fs = std::filesystem;

std::vector<ReportRobot> report_robots(const fs::path& models, const fs::path& scenarios, const std::string& paper_model) {
  std::vector<ReportRobot> out;
  std::error_code ec;
  for (const RobotFolder& f : robot_folders(models)) {
    const bool paper = fs::equivalent(f.dir / "scene.xml", paper_model, ec);
    std::vector<fs::path> needed;
    for (const char* s : {"figure8", "reach", "elbow", "wrist", "pose_reaching"})
      needed.push_back(scenarios / f.name / (std::string(s) + ".yaml"));
    for (const char* s : {"reach_", "elbow_", "wrist_", "pose_reaching_"})
      needed.push_back(scenarios / "report" / (s + f.name + ".yaml"));
    if (!paper) needed.push_back(scenarios / "report" / ("robot_" + f.name + ".yaml"));
    std::string missing;
    for (const auto& p : needed)
      if (!fs::is_regular_file(p, ec)) missing += (missing.empty() ? "" : ", ") + fs::relative(p, scenarios.parent_path(), ec).string();
    if (!missing.empty()) {
      std::fprintf(stderr, "report: models/%s is not in the robot sections: no %s (`ikbench bench %s` benchmarks it)\n",
                   f.name.c_str(), missing.c_str(), f.name.c_str());
      continue;
    }
    out.push_back({f, paper ? "solvers" : "robot_" + f.name});
  }
  std::stable_partition(out.begin(), out.end(), [](const ReportRobot& r) { return r.figure8_sweep == "solvers"; });
  return out;
}

std::vector<std::pair<std::string, std::string>> robot_sweep_files(const std::vector<ReportRobot>& robots,
                                                                   const fs::path& scenarios) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& r : robots)
    if (r.figure8_sweep != "solvers")
      out.emplace_back(r.figure8_sweep, (scenarios / "report" / (r.figure8_sweep + ".yaml")).string());
  for (const char* path : {"reach", "elbow", "wrist", "pose_reaching"})
    for (const auto& r : robots)
      out.emplace_back(path + ("_" + r.folder.name), (scenarios / "report" / (path + ("_" + r.folder.name) + ".yaml")).string());
  return out;
}

std::string robots_json(const std::vector<ReportRobot>& robots, const std::vector<SingularRun>& runs) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const auto& r : robots) {
    nlohmann::ordered_json e{{"robot", r.folder.name}, {"title", r.folder.title}, {"figure8_sweep", r.figure8_sweep}};
    // the arm of its reach scenario: what the figures draw limits and the reach from
    for (const auto& run : runs) {
      if (run.robot != r.folder.name || run.path != "reach") continue;
      const auto model = shared_model(run.scenario.model);
      const JointVec& v = model->limits().velocity;
      const ArmReach& reach = model->reach();
      auto vec = [](const Eigen::Vector3d& x) { return std::vector<double>{x.x(), x.y(), x.z()}; };
      const JointLimits& lim = model->limits();
      e["velocity_limits"] = std::vector<double>(v.data(), v.data() + v.size());
      e["lower_limits"] = std::vector<double>(lim.lower.data(), lim.lower.data() + lim.lower.size());
      e["upper_limits"] = std::vector<double>(lim.upper.data(), lim.upper.data() + lim.upper.size());
      e["reach"] = {{"shoulder", vec(reach.shoulder)}, {"axis_point", vec(reach.axis_point)}, {"axis", vec(reach.axis)},
                    {"revolute_base", reach.revolute_base}, {"radius", reach.radius}};
    }
    j.push_back(e);
  }
  return j.dump(1) + "\n";
}

std::vector<SingularRun> load_singular_scenarios(const std::vector<ReportRobot>& robots, const fs::path& scenarios) {
  std::vector<SingularRun> out;
  for (const char* path : {"reach", "elbow", "wrist"})
    for (const auto& r : robots)
      out.push_back({path, r.folder.name, load_scenario((scenarios / r.folder.name / (path + std::string(".yaml"))).string())});
  return out;
}

const std::vector<std::string>& singular_trace_solvers() {
  static const std::vector<std::string> solvers{"pinv", "dls", "qp-exact", "qp-pdnn"};
  return solvers;
}

namespace {

// A YAML single-quoted scalar's body: ' doubled.
std::string yaml_quoted(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> posture_sweep_files(const std::vector<SingularRun>& runs,
                                                                    const fs::path& folder) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& run : runs) {
    const Scenario& sc = run.scenario;
    const bool wrist = run.path == "wrist";
    const auto model = shared_model(sc.model);
    PlacedPath path;
    path.name = run.path;
    path.family = wrist ? PathFamily::wrist : PathFamily::stretch;
    path.type = sc.trajectory_type;
    path.params = sc.trajectory_params;
    path.duration = sc.duration;
    path.approach = sc.approach_duration;
    PlaceOptions options;
    options.postures = kSingularPostures;
    options.attempts = 30 * kSingularPostures;  // the report's budget: 300 descents a path
    // the wrist path is built around each posture (held where it puts the flange, turned about its
    // wrist joint's axis), so posture and path are one joint dimension `start`
    if (wrist) place_detail::design_wrist(path, *model, model->site_id(sc.site), options);
    else place_detail::find_postures(path, *model, model->site_id(sc.site), options);
    std::string yaml = "# ikbench report: " + run.path + " of " + run.robot + " from " +
                       std::to_string(path.postures.size()) + " seeded start postures (ikb::place)\nscenario: '" +
                       yaml_quoted(fs::absolute(sc.file).lexically_normal().string()) + "'\ngrid:\n" +
                       (wrist ? "  start:\n" : "  initial_posture:\n");
    for (std::size_t i = 0; i < path.postures.size(); ++i)
      yaml += wrist ? "    - {initial_posture: " + posture_yaml(path.postures[i]) + ", trajectory: " + trajectory_yaml(path, i) + "}\n"
                    : "    - " + posture_yaml(path.postures[i]) + "\n";
    yaml += "  solver: [pinv, dls, rtk, qp-exact, qp-pdnn]\n";
    const std::string name = run.path + "_postures_" + run.robot;
    const fs::path file = folder / (name + ".yaml");
    write_file_atomic(file, yaml);
    out.emplace_back(name, file.string());
  }
  return out;
}

}  // namespace ikb::cli
