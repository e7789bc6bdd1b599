#pragma once
// The report's robot sections ("Every solver on every robot", "Robust to singularities?", "Pose
// reaching"): the robots they cover, the sweeps they read and the reach runs whose traces the
// ‖θ̇‖-over-time figure draws.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "ikb/runner/robots.hpp"
#include "ikb/runner/scenario.hpp"

namespace ikb::cli {

// A robot of models/ (robot_folders) in the report, with the sweep of its figure-eight row.
struct ReportRobot {
  RobotFolder folder;
  std::string figure8_sweep;  // "solvers" for the paper's robot (the paper's scenario), else robot_<name>
};
// The robots of `models` whose files the sections read are all there: scenarios/<robot>/
// figure8, reach, wrist and pose_reaching.yaml, and scenarios/report/reach_, wrist_ and
// pose_reaching_<robot>.yaml (and robot_<robot>.yaml, but for the paper's robot: the one whose
// scene.xml is `paper_model`, listed first; the others by name). A robot folder without them is
// named on stderr with what is missing (`ikbench bench NAME` benchmarks any robot).
std::vector<ReportRobot> report_robots(const std::filesystem::path& models, const std::filesystem::path& scenarios,
                                       const std::string& paper_model);
// (data folder name, sweep file): robot_<robot>, reach_<robot>, wrist_<robot>, pose_reaching_<robot>.
std::vector<std::pair<std::string, std::string>> robot_sweep_files(const std::vector<ReportRobot>& robots,
                                                                   const std::filesystem::path& scenarios);
// DATA/robots.json for scripts/report_robots.py: [{"robot", "title", "figure8_sweep"}, ...].
// scenarios/<robot>/reach.yaml, elbow.yaml and wrist.yaml per robot, loaded and checked, and the solvers whose
// traces the report keeps (DIR/data/<path>/<robot>/<solver>/, path = reach, elbow or wrist).
struct SingularRun {
  std::string path, robot;
  Scenario scenario;
};
std::vector<SingularRun> load_singular_scenarios(const std::vector<ReportRobot>& robots,
                                                 const std::filesystem::path& scenarios);
const std::vector<std::string>& singular_trace_solvers();
// DATA/robots.json: per robot its name, title, figure-eight sweep, and from its reach scenario's
// arm the velocity and position limits and the reach (shoulder, joint 1's axis, R) the figures draw.
std::string robots_json(const std::vector<ReportRobot>& robots, const std::vector<SingularRun>& runs);
// The singular paths from kSingularPostures seeded start postures (ikb::place): per robot and path a
// sweep file over five solvers (pinv, dls, rtk, qp-exact, qp-pdnn) and, for reach and elbow,
// `initial_posture` (found a few cm from r_d(0)); for wrist, `start`, a joint dimension of the
// posture and the wrist path built around it (place_detail::design_wrist). Written into `folder`;
// returns (sweep name "<path>_postures_<robot>", file).
inline constexpr int kSingularPostures = 10;
std::vector<std::pair<std::string, std::string>> posture_sweep_files(const std::vector<SingularRun>& runs,
                                                                    const std::filesystem::path& folder);

}  // namespace ikb::cli
