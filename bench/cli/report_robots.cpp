#include "report_robots.hpp"

namespace ikb::cli {

const std::vector<std::string>& report_robots() {
  static const std::vector<std::string> robots{"kuka_lwr", "kuka_iiwa14", "franka_panda", "ur5e"};
  return robots;
}

std::vector<std::pair<std::string, std::string>> robot_sweep_files(const std::filesystem::path& scenarios) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& r : report_robots())
    if (r != "kuka_lwr") out.emplace_back("robot_" + r, (scenarios / "report" / ("robot_" + r + ".yaml")).string());
  for (const char* path : {"reach", "wrist", "pose_reaching"})
    for (const auto& r : report_robots())
      out.emplace_back(path + ("_" + r), (scenarios / "report" / (path + ("_" + r) + ".yaml")).string());
  return out;
}

std::vector<SingularRun> load_singular_scenarios(const std::filesystem::path& scenarios) {
  std::vector<SingularRun> out;
  for (const char* path : {"reach", "wrist"})
    for (const auto& r : report_robots())
      out.push_back({path, r, load_scenario((scenarios / r / (path + std::string(".yaml"))).string())});
  return out;
}

const std::vector<std::string>& singular_trace_solvers() {
  static const std::vector<std::string> solvers{"pinv", "dls", "qp-exact", "qp-pdnn"};
  return solvers;
}

}  // namespace ikb::cli
