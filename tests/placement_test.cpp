// The placement (bench/place) against the hand-placed scenarios scenarios/<robot>/figure8.yaml of
// every robot of models/: a path that fits where its keys put it stays there, and the start
// posture the placement finds for it tracks as well as the hand-picked one (Δr of eq. 31 within
// 20 % for dls, qp-exact and qp-pdnn); the bench's own figure-eight (the paper's, moved with the
// shoulder) is the hand-placed one wherever that one is the paper's moved with the shoulder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <utility>

#include "ikb/place/placement.hpp"
#include "ikb/runner/robots.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/model_cache.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/trajectories/trajectory.hpp"

namespace ikb {
namespace {

constexpr double kTolerance = 0.2;  // the bench issue's "within 20 %"
const char* const kSolvers[] = {"dls", "qp-exact", "qp-pdnn"};

PlacedPath hand_path(const Scenario& sc) {
  PlacedPath p;
  p.name = "figure_eight";
  p.type = sc.trajectory_type;
  p.params = sc.trajectory_params;
  p.duration = sc.duration;
  p.approach = sc.approach_duration;
  return p;
}

double delta_r(const Scenario& sc, const RobotModel& model, const std::string& solver) {
  return run_kinematic(sc, model, solver, {}, TraceMode::none).summary.metric("mean_error_m");
}

TEST(Placement, KeepsAHandPlacedFigureEightAndItsStartPostureTracksAsWell) {
  int robots = 0;
  for (const RobotFolder& robot : robot_folders(IKB_MODELS_DIR)) {
    const Scenario hand = load_scenario(IKB_SOURCE_DIR "/scenarios/" + robot.name + "/figure8.yaml");
    const auto model = shared_model(hand.model);
    PlaceOptions options;
    const int site = model->site_id(hand.site);
    const DexterousRegion region = place_detail::sample_region(*model, site, options);
    PlacedPath path = hand_path(hand);
    place_detail::fit_path(path, model->reach(), region, Eigen::Vector3d::Constant(NAN));
    SCOPED_TRACE(robot.name);
    EXPECT_GE(path.margin, 0) << "the hand-placed figure-eight fits where it is";
    EXPECT_FALSE(path.params.given("center")) << "so it is not moved";
    place_detail::find_postures(path, *model, site, options);
    ASSERT_FALSE(path.postures.empty());
    Scenario placed = hand;
    placed.initial_posture = path.postures.front();
    for (const char* solver : kSolvers) {
      const double h = delta_r(hand, *model, solver), p = delta_r(placed, *model, solver);
      std::cout << robot.name << " " << solver << ": Δr hand-placed " << 1e3 * h << " mm, placement's posture "
                << 1e3 * p << " mm\n";
      EXPECT_LE(std::abs(p / h - 1), kTolerance) << solver;
    }
    ++robots;
  }
  EXPECT_GE(robots, 4);
}

// The bench's figure-eight is the paper's moved with the shoulder; where a hand-placed scenario
// did that (the LWR: not moved, exactly; the iiwa: C raised by 5 cm, its shoulder's 4.95 cm
// rounded), the placement gives that path.
TEST(Placement, TheStandardFigureEightFollowsTheShoulder) {
  for (const auto& [robot, tolerance] : {std::pair{"kuka_lwr", 1e-12}, std::pair{"kuka_iiwa14", 6e-4}}) {
    const Scenario hand = load_scenario(std::string(IKB_SOURCE_DIR "/scenarios/") + robot + "/figure8.yaml");
    const auto model = shared_model(hand.model);
    PlaceOptions options;
    options.postures = 1;
    const Placement placement = place_robot(*model, hand.site, options, robot);
    const PlacedPath& eight = placement.paths.front();
    ASSERT_EQ(eight.name, "figure_eight");
    SCOPED_TRACE(robot);
    EXPECT_EQ(eight.scale, 1);
    const auto placed = make_trajectory(*find_trajectory(eight.type), eight.params);
    double worst = 0;
    for (int i = 0; i <= 100; ++i) {
      const double t = hand.duration * i / 100;
      worst = std::max(worst, (placed->position(t) - hand.trajectory->position(t)).norm());
    }
    EXPECT_LE(worst, tolerance);
  }
}

// The wrist path of every start posture keeps its wrist joint inside the range: the exact solution
// turns q_j from v + 0.5 through the alignment v to v − 0.5 and back, so both ends must be inside
// (a path whose far side lies beyond a limit is not a singular path but a blocked one). Every
// robot folder of models/ with a wrist scenario, the site of that scenario.
TEST(Placement, TheWristPathOfEveryPostureStaysInsideTheWristJointsRange) {
  for (const RobotFolder& f : robot_folders(IKB_SOURCE_DIR "/models")) {
    SCOPED_TRACE(f.name);
    const std::string file = std::string(IKB_SOURCE_DIR "/scenarios/") + f.name + "/wrist.yaml";
    if (!std::filesystem::is_regular_file(file)) continue;  // a robot folder needs no scenarios
    const Scenario sc = load_scenario(file);
    const auto model = shared_model(sc.model);
    PlacedPath path = hand_path(sc);
    path.name = "wrist";
    path.family = PathFamily::wrist;
    PlaceOptions options;
    options.postures = 4;
    options.attempts = 120;
    place_detail::design_wrist(path, *model, model->site_id(sc.site), options);
    ASSERT_FALSE(path.postures.empty());
    ASSERT_EQ(path.posture_orientation.size(), path.postures.size());
    const JointLimits& lim = model->limits();
    const int n = model->dof();
    for (std::size_t i = 0; i < path.postures.size(); ++i) {
      const JointVec& q = path.postures[i];
      int moved = -1;  // the wrist joint at v + 0.5 for an alignment value v
      double v = 0;
      for (int j = std::max(0, n - 3); j < n && moved < 0; ++j)
        for (const double a : {0.0, std::numbers::pi, -std::numbers::pi})
          if (std::abs(q(j) - (a + 0.5)) < 1e-12) moved = j, v = a;
      ASSERT_GE(moved, 0) << "posture " << i << ": no wrist joint 0.5 rad from an alignment";
      EXPECT_GE(v - 0.5, lim.lower(moved)) << "posture " << i << ", joint " << moved + 1;
      EXPECT_LE(v + 0.5, lim.upper(moved)) << "posture " << i << ", joint " << moved + 1;
      EXPECT_EQ(path.posture_orientation[i].values("angle").front(), -1.0);
    }
  }
}

}  // namespace
}  // namespace ikb
