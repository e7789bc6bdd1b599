#pragma once
// The report's robot sections ("Every solver on every robot", "Robust to singularities?"): the
// sweeps they read and the reach runs whose traces the ‖θ̇‖-over-time figure draws.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "ikb/runner/scenario.hpp"

namespace ikb::cli {

// The robots, in the report's order (folders of models/ and scenarios/).
const std::vector<std::string>& report_robots();
// (data folder name, sweep file): robot_<robot> (figure8, every solver; the LWR's is the solvers
// sweep), reach_<robot> (reach, every solver), wrist_<robot> (wrist, every solver) and
// pose_reaching_<robot> (1000 pose-reaching queries, the position solvers and qp-exact), under
// scenarios/report/.
std::vector<std::pair<std::string, std::string>> robot_sweep_files(const std::filesystem::path& scenarios);
// scenarios/<robot>/reach.yaml and wrist.yaml per robot, loaded and checked, and the solvers whose
// traces the report keeps (DIR/data/<path>/<robot>/<solver>/, path = reach or wrist).
struct SingularRun {
  std::string path, robot;
  Scenario scenario;
};
std::vector<SingularRun> load_singular_scenarios(const std::filesystem::path& scenarios);
const std::vector<std::string>& singular_trace_solvers();

}  // namespace ikb::cli
