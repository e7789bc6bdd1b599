// The trajectory catalog (bench/trajectories): every type's derivatives, period and allocations,
// parameterised over trajectory_catalog() (a new type is tested without editing this file once
// it builds from its defaults, or has an example below); then each type's own geometry and the
// bad-parameter errors; then the orientation path any type can carry.
#include <gtest/gtest.h>

#include "generated_page.hpp"

#include <Eigen/Geometry>  // cross
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>

#include "ikb/contract/alloc_counter.hpp"
#include "ikb/trajectories/orientation.hpp"
#include "ikb/trajectories/trajectory.hpp"

namespace ikb {
namespace {

using Eigen::Vector3d;

const std::vector<double> kPoints = {0.0, 0.5, 0.6, 0.1, 0.5, 0.7, 0.2, 0.45, 0.6, 0.0, 0.5, 0.6};
const std::vector<double> kTimes = {0.0, 2.0, 3.5, 6.0};

// A valid ParamSet of `type`: the defaults, plus values for the keys that have none.
ParamSet example_params(const std::string& type) {
  const TrajectoryEntry* e = find_trajectory(type);
  EXPECT_NE(e, nullptr) << type;
  ParamSet p(e->params);
  if (type == "waypoints") {
    p.set_values("points", kPoints);
    p.set_values("times", kTimes);
  }
  return p;
}

std::unique_ptr<Trajectory> make(const std::string& type, const std::function<void(ParamSet&)>& edit = {}) {
  ParamSet p = example_params(type);
  if (edit) edit(p);
  return make_trajectory(*find_trajectory(type), p);
}

// ---- every type of the catalog ---------------------------------------------------------------

class EveryTrajectory : public ::testing::TestWithParam<const TrajectoryEntry*> {};

TEST_P(EveryTrajectory, DeclaresEachKeyWithADescription) {
  const TrajectoryEntry& e = *GetParam();
  EXPECT_FALSE(e.description.empty());
  EXPECT_NE(e.make, nullptr);
  for (const ParamSpec& s : e.params) EXPECT_FALSE(s.description.empty()) << e.type << "." << s.key;
}

// center / scale / rotation move every type's path as a rigid body about the midpoint of its
// bounding box: r = c + s·R·(r₀ − b₀), ṙ = s·R·ṙ₀, r̈ = s·R·r̈₀; the placed path's box midpoint
// is c; the period is unchanged.
TEST_P(EveryTrajectory, PlacementMovesThePathAsARigidBody) {
  const std::string type = GetParam()->type;
  const auto own = make(type);
  const Vector3d c(0.3, -0.2, 0.9), w(0.1, -0.4, 0.7);
  const auto placed = make(type, [&](ParamSet& p) {
    p.set_values("center", {c.x(), c.y(), c.z()});
    p.set_values("scale", {1.7});
    p.set_values("rotation", {w.x(), w.y(), w.z()});
  });
  const Eigen::Matrix3d R = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  Vector3d lo = Vector3d::Constant(INFINITY), hi = -lo;
  for (int i = 0; i <= 4096; ++i) lo = lo.cwiseMin(own->position(own->period() * i / 4096)),
                                   hi = hi.cwiseMax(own->position(own->period() * i / 4096));
  const Vector3d box = 0.5 * (lo + hi);
  EXPECT_EQ(placed->period(), own->period());
  for (double t : {0.0, 0.37, 1.9, 4.2, 7.7}) {
    SCOPED_TRACE(t);
    EXPECT_LT((placed->position(t) - (c + 1.7 * R * (own->position(t) - box))).norm(), 1e-12);
    EXPECT_LT((placed->velocity(t) - 1.7 * R * own->velocity(t)).norm(), 1e-12);
    EXPECT_LT((placed->acceleration(t) - 1.7 * R * own->acceleration(t)).norm(), 1e-12);
  }
  // without the keys nothing moves, bit for bit
  for (double t : {0.0, 1.3}) EXPECT_EQ(make(type)->position(t), own->position(t));
}

// ṙ_d = the central difference of r_d, r̈_d that of ṙ_d, with h = 1e-5 s (truncation error
// ~h²|r⁽³⁾|/6 ≈ 1e-11, rounding ~1e-16/h ≈ 1e-11): |error| ≤ 1e-6 (1 + |derivative|), over two
// periods (times off the waypoints' last knot, where r̈_d jumps to the hold's 0).
TEST_P(EveryTrajectory, DerivativesMatchCentralDifferences) {
  const auto traj = make(GetParam()->type);
  const double T = traj->period(), h = 1e-5;
  for (int j = 0; j < 97; ++j) {
    const double t = 0.0137 + j * 2 * T / 97;
    Vector3d p, v, a;
    traj->at(t, p, v, a);
    const Vector3d fd_v = (traj->position(t + h) - traj->position(t - h)) / (2 * h);
    const Vector3d fd_a = (traj->velocity(t + h) - traj->velocity(t - h)) / (2 * h);
    EXPECT_LE((v - fd_v).norm(), 1e-6 * (1 + v.norm())) << "t = " << t;
    EXPECT_LE((a - fd_a).norm(), 1e-6 * (1 + a.norm())) << "t = " << t;
  }
}

TEST_P(EveryTrajectory, PeriodIsPositiveAndPeriodicTypesCloseAfterOne) {
  const auto traj = make(GetParam()->type);
  const double T = traj->period();
  ASSERT_TRUE(std::isfinite(T) && T > 0.0) << T;
  if (!traj->periodic()) return;
  for (double t0 : {0.0, 0.41, 1.7, 3.3}) {
    EXPECT_LE((traj->position(t0 + T) - traj->position(t0)).norm(), 1e-9) << t0;
    EXPECT_LE((traj->velocity(t0 + T) - traj->velocity(t0)).norm(), 1e-9) << t0;
  }
}

TEST_P(EveryTrajectory, AtAllocatesNothing) {
  const auto traj = make(GetParam()->type);
  Vector3d p, v, a, sum = Vector3d::Zero();
  contract::alloc_counter_start();
  for (int j = 0; j < 1000; ++j) {
    traj->at(j * 0.013, p, v, a);
    sum += p + v + a;
  }
  EXPECT_EQ(contract::alloc_counter_stop(), 0u);
  EXPECT_TRUE(sum.allFinite());
}

INSTANTIATE_TEST_SUITE_P(Catalog, EveryTrajectory,
                         ::testing::ValuesIn(trajectory_catalog().begin(), trajectory_catalog().end()),
                         [](const auto& param_info) { return param_info.param->type; });

TEST(TrajectoryCatalog, ListsTheTypesAndFindsThem) {
  EXPECT_EQ(trajectory_types(), "figure_eight, circle, line, lissajous, waypoints");
  for (const TrajectoryEntry* e : trajectory_catalog()) EXPECT_EQ(find_trajectory(e->type), e);
  EXPECT_EQ(find_trajectory("spiral"), nullptr);
  EXPECT_EQ(find_trajectory(""), nullptr);
}

// docs/trajectories.md is the catalog rendered by trajectory_docs(): it cannot drift.
TEST(TrajectoryCatalog, DocsFileIsTheRenderedCatalog) {
  test::expect_generated_page("trajectories.md", trajectory_docs(), "trajectory_docs()");
}

// ---- each type ---------------------------------------------------------------------------------

TEST(FigureEightTrajectory, Eq29AtKnownTimes) {
  const auto f = make("figure_eight");  // A = 0.5, C = 0.6, D = 0.2, k = 0.4
  EXPECT_LT((f->position(0.0) - Vector3d(0, 0.5, 0.6)).norm(), 1e-15);
  const double t = std::numbers::pi / (2 * 0.4);  // sin²kt = 1, sin 4kt = 0
  EXPECT_LT((f->position(t) - Vector3d(0.5 * std::sin(1.0), 0.5 * std::cos(1.0), 0.6)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(f->period(), std::numbers::pi / 0.4);
  EXPECT_TRUE(f->periodic());
}

TEST(CircleTrajectory, StaysOnTheCircleInThePlaneNormalToTheNormal) {
  const Vector3d c(0.1, 0.4, 0.5), n = Vector3d(1, -2, 0.5).normalized();
  const auto traj = make("circle", [&](ParamSet& p) {
    p.set_values("center", {c.x(), c.y(), c.z()});
    p.set_values("normal", {2, -4, 1});  // not unit: normalised
    p.set_values("radius", {0.15});
    p.set_values("rate", {-0.7});
    p.set_values("phase", {0.3});
  });
  EXPECT_DOUBLE_EQ(traj->period(), 2 * std::numbers::pi / 0.7);
  for (double t = 0; t < 10; t += 0.31) {
    Vector3d p, v, a;
    traj->at(t, p, v, a);
    EXPECT_NEAR((p - c).norm(), 0.15, 1e-12) << t;
    EXPECT_NEAR((p - c).dot(n), 0.0, 1e-12) << t;
    EXPECT_NEAR(v.norm(), 0.15 * 0.7, 1e-12) << t;
    EXPECT_NEAR(v.dot(p - c), 0.0, 1e-12) << t;
    EXPECT_LE((v.cross(p - c).normalized() - n).norm(), 1e-12) << t;  // rate < 0: clockwise about n
  }
}

TEST(CircleTrajectory, InPlaneBasisAsDocumented) {
  // n = z: u = x, v = y; n = x: u = y, v = z; phase 0 starts at center + radius u, heading to v.
  for (const auto& [normal, u, v] : {std::tuple{Vector3d(0, 0, 1), Vector3d(1, 0, 0), Vector3d(0, 1, 0)},
                                     std::tuple{Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)},
                                     std::tuple{Vector3d(0, 3, 0), Vector3d(1, 0, 0), Vector3d(0, 0, -1)}}) {
    const Vector3d n = normal;  // clang 14 cannot capture a structured binding
    const auto traj = make("circle", [&](ParamSet& p) {
      p.set_values("center", {0, 0, 0});
      p.set_values("radius", {2});
      p.set_values("rate", {0.5});
      p.set_values("normal", {n.x(), n.y(), n.z()});
    });
    EXPECT_LE((traj->position(0) - 2 * u).norm(), 1e-15) << normal.transpose();
    EXPECT_LE((traj->velocity(0) - v).norm(), 1e-15) << normal.transpose();
  }
}

TEST(LineTrajectory, ReachesToAtHalfPeriodAtRestAndComesBack) {
  const Vector3d from(-0.2, 0.5, 0.6), to(0.1, 0.4, 0.8);
  const auto traj = make("line", [&](ParamSet& p) {
    p.set_values("from", {from.x(), from.y(), from.z()});
    p.set_values("to", {to.x(), to.y(), to.z()});
    p.set_values("period", {5.0});
  });
  EXPECT_EQ(traj->period(), 5.0);
  EXPECT_LE((traj->position(2.5) - to).norm(), 1e-15);
  EXPECT_LE(traj->velocity(2.5).norm(), 1e-15);
  EXPECT_LE((traj->position(1.25) - (from + to) / 2).norm(), 1e-15);
  EXPECT_LE((traj->position(0) - from).norm(), 1e-15);
  EXPECT_LE(traj->velocity(0).norm(), 1e-15);
  for (double t = 0; t < 5; t += 0.1) {  // on the segment
    const Vector3d p = traj->position(t);
    EXPECT_LE((p - from).cross(to - from).norm(), 1e-15) << t;
  }
}

TEST(LissajousTrajectory, PeriodIsTheCommonPeriodOfTheMovingAxes) {
  auto with = [](std::vector<double> amplitude, std::vector<double> frequency) {
    return make("lissajous", [&](ParamSet& p) {
      p.set_values("amplitude", amplitude);
      p.set_values("frequency", frequency);
    });
  };
  const double pi = std::numbers::pi;
  EXPECT_NEAR(with({0.2, 0, 0.1}, {0.4, 0, 0.8})->period(), 2 * pi / 0.4, 1e-12);   // 1 : 2
  EXPECT_NEAR(with({0.1, 0.1, 0}, {0.3, 0.5, 0.9})->period(), 20 * pi, 1e-12);     // 3 : 5, z still
  EXPECT_NEAR(with({0.1, 0.1, 0.1}, {0.3, 0.5, 0})->period(), 20 * pi, 1e-12);     // z: ω = 0
  const auto odd = with({0.1, 0.1, 0.1}, {1.0, std::sqrt(2.0), 0});
  EXPECT_FALSE(odd->periodic());
  EXPECT_NEAR(odd->period(), 2 * pi, 1e-12);
  const auto still = with({0, 0, 0}, {0, 0.5, 0});  // a point
  EXPECT_TRUE(still->periodic());
  EXPECT_NEAR(still->period(), 2 * pi / 0.5, 1e-12);
  const auto three = with({0.1, 0.1, 0.1}, {0.3, 0.5, 0.9});
  EXPECT_LE((three->position(1.1 + 20 * pi) - three->position(1.1)).norm(), 1e-9);
  EXPECT_GT((three->position(1.1 + 20 * pi / 3) - three->position(1.1)).norm(), 1e-3);
}

TEST(WaypointsTrajectory, PassesThroughEachPointAtItsTime) {
  const auto traj = make("waypoints");
  EXPECT_FALSE(traj->periodic());
  EXPECT_EQ(traj->period(), 6.0);
  for (std::size_t i = 0; i < kTimes.size(); ++i) {
    const Vector3d point(kPoints[3 * i], kPoints[3 * i + 1], kPoints[3 * i + 2]);
    EXPECT_LE((traj->position(kTimes[i]) - point).norm(), 1e-15) << i;
  }
}

TEST(WaypointsTrajectory, SecondDerivativeIsContinuousAtInteriorKnots) {
  const auto traj = make("waypoints");
  for (std::size_t i = 1; i + 1 < kTimes.size(); ++i) {
    const double t = kTimes[i], e = 1e-9;
    EXPECT_LE((traj->acceleration(t - e) - traj->acceleration(t + e)).norm(), 1e-6) << t;
    EXPECT_LE((traj->velocity(t - e) - traj->velocity(t + e)).norm(), 1e-6) << t;
    EXPECT_GT(traj->acceleration(t).norm(), 1e-3) << t;  // not trivially continuous
  }
}

TEST(WaypointsTrajectory, AtRestAtBothEndsAndHeldAfterTheLast) {
  const auto traj = make("waypoints");
  const Vector3d last(kPoints[9], kPoints[10], kPoints[11]);
  EXPECT_LE(traj->velocity(0).norm(), 1e-15);
  EXPECT_LE(traj->velocity(6.0 - 1e-9).norm(), 1e-6);  // the left limit at the last time
  for (double t : {6.0, 7.5, 100.0}) {
    Vector3d p, v, a;
    traj->at(t, p, v, a);
    EXPECT_EQ(p, last);
    EXPECT_EQ(v, Vector3d::Zero());
    EXPECT_EQ(a, Vector3d::Zero());
  }
}

TEST(WaypointsTrajectory, TwoPointsGiveTheRestToRestCubic) {
  const auto traj = make("waypoints", [](ParamSet& p) {
    p.set_values("points", {0, 0, 0, 1, 2, 3});
    p.set_values("times", {0, 2});
  });
  // p(t) = p0 + (3τ² − 2τ³)(p1 − p0), τ = t/2: the only cubic at rest at both ends.
  for (double t = 0; t <= 2; t += 0.25) {
    const double tau = t / 2, s = 3 * tau * tau - 2 * tau * tau * tau;
    EXPECT_LE((traj->position(t) - s * Vector3d(1, 2, 3)).norm(), 1e-15) << t;
  }
}

// ---- bad parameters: ParamError naming the key ---------------------------------------------------

void expect_param_error(const std::string& type, const std::function<void(ParamSet&)>& edit,
                        const std::string& key, const std::string& fragment) {
  try {
    make(type, edit);
    ADD_FAILURE() << type << ": no ParamError, expected " << key << ": ..." << fragment;
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(TrajectoryParams, BadValuesNameTheKey) {
  expect_param_error("figure_eight", [](ParamSet& p) { p.set_values("k", {-0.4}); }, "k",
                     "must be a finite number > 0 (1/s), got -0.4");
  expect_param_error("circle", [](ParamSet& p) { p.set_values("radius", {0}); }, "radius", "> 0 (m), got 0");
  expect_param_error("circle", [](ParamSet& p) { p.set_values("normal", {0, 0, 0}); }, "normal", "non-zero");
  expect_param_error("circle", [](ParamSet& p) { p.set_values("rate", {0}); }, "rate", "non-zero");
  expect_param_error("circle", [](ParamSet& p) { p.set_values("center", {0, 1}); }, "center",
                     "a list of 3 finite numbers (m), got 2 numbers");
  expect_param_error("line", [](ParamSet& p) { p.set_values("period", {0}); }, "period", "> 0 (s)");
  expect_param_error("lissajous", [](ParamSet& p) { p.set_values("amplitude", {0.1, -0.1, 0}); }, "amplitude",
                     ">= 0 (m), got -0.1");
  expect_param_error("lissajous", [](ParamSet& p) { p.set_values("frequency", {0, 0, 0}); }, "frequency",
                     "at least one entry > 0");
}

TEST(TrajectoryParams, BadWaypoints) {
  expect_param_error("waypoints", [](ParamSet& p) { p.set_values("times", {0, 3.5, 2, 6}); }, "times",
                     "must increase strictly, got 2 after 3.5");
  expect_param_error("waypoints", [](ParamSet& p) { p.set_values("times", {0, 2, 2, 6}); }, "times",
                     "must increase strictly, got 2 after 2");
  expect_param_error("waypoints", [](ParamSet& p) { p.set_values("times", {0, 2, 6}); }, "times",
                     "one time per point: 4 points, 3 times");
  expect_param_error("waypoints", [](ParamSet& p) { p.set_values("times", {0.5, 2, 3.5, 6}); }, "times",
                     "must start at 0, got 0.5");
  expect_param_error("waypoints", [](ParamSet& p) { p.set_values("points", {0, 0, 0}); }, "points",
                     "at least 2 points [x, y, z] (m), got 1 points");
  expect_param_error("waypoints", [](ParamSet& p) { p.set_values("points", {0, 0, 0, 1, 1}); }, "points",
                     "5 numbers, not a multiple of 3");
  ParamSet none(find_trajectory("waypoints")->params);  // points and times are required
  try {
    make_trajectory(*find_trajectory("waypoints"), none);
    ADD_FAILURE() << "no ParamError without points";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "points");
    EXPECT_NE(std::string(e.what()).find("required"), std::string::npos) << e.what();
  }
}

ParamSet orientation_example(const std::string& frame) {
  ParamSet p(orientation_params());
  p.set_values("axis", {0.3, -1.0, 0.4});
  p.set_values("angle", {-1.2});
  p.set_values("period", {5.0});
  p.set_text("frame", frame);
  return p;
}

// The rotation vector of R (log map), for finite differences of rotations.
Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

const Eigen::Matrix3d kStart =
    (Eigen::AngleAxisd(0.7, Vector3d(1, 2, -0.5).normalized()) * Eigen::AngleAxisd(-1.9, Vector3d::UnitZ()))
        .toRotationMatrix();

// ω_d is the angular velocity of R_d: R_d(t + h) R_d(t − h)ᵀ = exp(2h [ω_d]×) + O(h³), in both
// frames; ω̇_d is the central difference of ω_d.
TEST(OrientationPath, OmegaMatchesTheFiniteDifferenceOfTheRotation) {
  for (const std::string frame : {"world", "flange"}) {
    SCOPED_TRACE(frame);
    const auto path = make_orientation(orientation_example(frame));
    const double h = 1e-5;
    for (double t : {0.0, 0.4, 1.3, 2.5, 3.9, 4.99, 7.2}) {
      Eigen::Matrix3d R, Rp, Rm;
      Vector3d w, wd, wp, wm, unused;
      path->at(t, kStart, R, w, wd);
      path->at(t + h, kStart, Rp, wp, unused);
      path->at(t - h, kStart, Rm, wm, unused);
      if (t > 0) {
        EXPECT_LT((rotation_vector(Rp * Rm.transpose()) / (2 * h) - w).norm(), 1e-8) << t;
        EXPECT_LT(((wp - wm) / (2 * h) - wd).norm(), 1e-5) << t;
      }
      EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14) << t;
      EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    }
  }
}

// R_d = Rot(a, φ) R_start: φ = 0 at t = 0 (and before: the approach holds R_start), `angle` at
// period/2 about the axis, back at period; frame: flange turns about R_start · axis.
TEST(OrientationPath, TurnsByTheAngleAboutTheAxisAndBack) {
  const Vector3d axis = Vector3d(0.3, -1.0, 0.4).normalized();
  for (const std::string frame : {"world", "flange"}) {
    SCOPED_TRACE(frame);
    const auto path = make_orientation(orientation_example(frame));
    const Vector3d a = frame == "world" ? axis : Vector3d(kStart * axis);
    EXPECT_LT((path->world_axis(kStart) - a).norm(), 1e-15);
    Eigen::Matrix3d R;
    Vector3d w, wd;
    for (double t : {-1.0, 0.0, 5.0}) {
      path->at(t, kStart, R, w, wd);
      EXPECT_LT((R - kStart).norm(), 1e-14) << t;
      EXPECT_LT(w.norm(), 1e-14) << t;
    }
    path->at(-0.5, kStart, R, w, wd);
    EXPECT_EQ(wd.norm(), 0.0);  // the approach: at rest
    path->at(2.5, kStart, R, w, wd);
    const Eigen::AngleAxisd turn(R * kStart.transpose());
    EXPECT_NEAR(turn.angle(), 1.2, 1e-12);
    EXPECT_LT((turn.axis() + a).norm(), 1e-12);  // angle −1.2 about a = 1.2 about −a
    EXPECT_LT(w.norm(), 1e-12);                  // at rest at the far end
  }
}

TEST(OrientationPath, AtAllocatesNothing) {
  const auto path = make_orientation(orientation_example("flange"));
  Eigen::Matrix3d R;
  Vector3d w, wd;
  contract::alloc_counter_start();
  for (int i = 0; i < 100; ++i) path->at(0.01 * i, kStart, R, w, wd);
  EXPECT_EQ(contract::alloc_counter_stop(), 0u);
}

TEST(OrientationPath, BadParametersNameTheKey) {
  ParamSet zero = orientation_example("world");
  zero.set_values("axis", {0, 0, 0});
  try {
    make_orientation(zero);
    ADD_FAILURE() << "no ParamError for a zero axis";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "axis");
  }
  ParamSet none(orientation_params());  // axis and angle are required
  try {
    make_orientation(none);
    ADD_FAILURE() << "no ParamError without axis";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "axis");
    EXPECT_NE(std::string(e.what()).find("required"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ikb
