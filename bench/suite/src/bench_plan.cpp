// The plan of `ikbench bench`: the placement, one scenario file per path and start posture, and
// the sweep over them (bench.hpp).
#include "ikb/core/error.hpp"
#include "ikb/runner/case_id.hpp"
#include "ikb/core/atomic_file.hpp"
#include "ikb/runner/output.hpp"
#include "ikb/runner/publish.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/model_cache.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/suite/bench.hpp"

namespace ikb {
namespace {

namespace fs = std::filesystem;

}  // namespace

void check_robot_fragment(const std::string& robot_fragment, const fs::path& dir, const std::string& source) {
  const fs::path t = output_target(dir);
  fs::create_directories(t.parent_path());
  // appended, not "." + name + ...: GCC 12's false -Wrestrict (see publish.cpp's hidden_name)
  const ScratchDir probe(t.parent_path() /
                         std::string(".").append(t.filename().string()).append(".tmp").append(temp_suffix()));
  fs::create_directories(probe.path() / "scenarios");
  const std::string file = (probe.path() / "scenarios" / "robot.yaml").string();
  write_file_atomic(file, robot_fragment);
  // the scratch file is no file of the user's: messages name the robot and the options instead
  const Scenario robot =
      load_scenario(file, {.file = "ROBOT " + source, .keys = {{"ee_link", "--ee-link"}, {"base_link", "--base-link"}}});
  shared_model(robot.model)->site_id(robot.site);
}

Placement place_in(const std::string& label, const std::string& robot_fragment, const fs::path& dir,
                   const PlaceOptions& options) {
  const fs::path scenarios = dir / "scenarios";
  fs::create_directories(scenarios);
  write_file_atomic(scenarios / "robot.yaml", robot_fragment);
  const Scenario robot = load_scenario((scenarios / "robot.yaml").string());
  Placement placement = place_robot(*shared_model(robot.model), robot.site, options, label);
  write_file_atomic(dir / "place.yaml", placement_yaml(placement));
  return placement;
}

BenchPlan plan_bench(const std::string& label, const std::string& robot_fragment, const fs::path& dir,
                     const PlaceOptions& options, const std::vector<std::string>& solvers,
                     const std::vector<std::string>& position_solvers, int pose_samples) {
  BenchPlan plan;
  const fs::path scenarios = dir / "scenarios";
  plan.placement = place_in(label, robot_fragment, dir, options);

  Sweep& sw = plan.sweep;
  sw.name = "bench_" + label;
  sw.file = (dir / "place.yaml").string();
  sw.scenario_file = (scenarios / "robot.yaml").string();
  sw.keys = {"path", "posture", "solver"};
  std::string plan_text = robot_fragment;
  const auto add_cases = [&](const std::string& file, const std::string& path, const std::string& family, int posture,
                             const std::vector<std::string>& names) {
    const Scenario sc = load_scenario(file);
    for (const std::string& solver : names) {
      Scenario c = sc;
      c.solvers = {solver};
      c.validate();
      SweepCase k{{path, std::to_string(posture), solver}, c, solver, case_id(c, solver)};
      sw.cases.push_back(std::move(k));
      plan.case_path.push_back(path);
      plan.case_family.push_back(family);
      plan.case_posture.push_back(posture);
    }
  };
  for (const PlacedPath& path : plan.placement.paths) {
    for (std::size_t i = 0; i < path.postures.size(); ++i) {
      std::string text = "# ikbench bench: the standard path " + path.name + " placed on " + label +
                         ", start posture " + std::to_string(i) + " (place.yaml)\n";
      text += "extends: robot.yaml\nname: " + label + "_" + path.name + "_" + std::to_string(i) + "\n";
      text += "duration: " + number_text(path.duration) + "\napproach: {duration: " + number_text(path.approach) + "}\n";
      if (path.pose_task) text += "task: pose\n";
      text += "initial_posture: " + posture_yaml(path.postures[i]) + "\n";
      text += "trajectory: " + trajectory_yaml(path, i) + "\n";
      text += "solvers: [" + (solvers.empty() ? std::string("dls") : solvers.front()) + "]\n";
      const fs::path file = scenarios / (path.name + "_" + std::to_string(i) + ".yaml");
      write_file_atomic(file, text);
      plan_text += text;
      add_cases(file.string(), path.name, to_string(path.family), static_cast<int>(i), solvers);
    }
  }
  if (!position_solvers.empty() && pose_samples > 0) {
    std::string text = "# ikbench bench: the pose-reaching set (TRAC-IK's protocol) on " + label + "\n";
    text += "extends: robot.yaml\nname: " + label + "_pose_reaching\ntask: pose_reaching\n";
    text += "pose_reaching: {samples: " + std::to_string(pose_samples) + "}\nsolvers: [" + position_solvers.front() + "]\n";
    const fs::path file = scenarios / "pose_reaching.yaml";
    write_file_atomic(file, text);
    plan_text += text;
    add_cases(file.string(), "pose_reaching", "pose_reaching", 0, position_solvers);
  }
  sw.file_hash = hex16(fnv1a64(plan_text));
  return plan;
}

}  // namespace ikb
