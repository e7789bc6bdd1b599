#include "qp_sets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <tuple>

#include "ikb/runner/scenario.hpp"
#include "ikb/sim/robot_model.hpp"
#include "problem_recorder.hpp"

namespace ikb::micro {
namespace {

constexpr std::uint64_t kShuffleSeed = 14;
constexpr double kActiveShare = 0.4;
// Pose: scaling joint 1, 3, 5 or 7 alone reaches 40 % active with no infeasible step (joints 2, 4,
// 6: 33, 40, 23 % infeasible); joint 1 needs the mildest factor (0.13).
constexpr int kPoseTightJoint = 0;
// Paper steps: at ξ± × 0.1 77 % are infeasible, at × 0.05 all of them.
constexpr double kInfeasibleScale = 0.05;

std::vector<Problem> record(const std::string& path, int steps) {
  const Scenario sc = load_scenario(path);
  const RobotModel model(sc.model);
  std::vector<Problem> out;
  for (const RecordedStep& s : record_figure_eight(sc, model, steps)) out.push_back(s.problem);
  return out;
}

// ξ± × c (joint j only when j ≥ 0); 0 stays inside since ξ⁻ ≤ 0 ≤ ξ⁺ away from the limits.
std::vector<Problem> scaled(std::vector<Problem> ps, double c, int j = -1) {
  for (Problem& p : ps) {
    if (j < 0) {
      p.lower *= c;
      p.upper *= c;
    } else {
      p.lower(j) *= c;
      p.upper(j) *= c;
    }
  }
  return ps;
}

struct Share {
  double active = 0, infeasible = 0;
};

// Shares of steps with an active bound at the solution and of infeasible steps (qp-exact,
// warm-started along the sequence as in the control loop).
Share shares(const std::vector<Problem>& ps) {
  QpExact solver;
  JointVec x;
  int active = 0, infeasible = 0;
  for (const Problem& p : ps) {
    infeasible += solver.solve(p, x).status == Status::infeasible;
    const double tol = 1e-12 * (1.0 + p.upper.cwiseAbs().maxCoeff());
    active += ((x - p.lower).array() <= tol).any() || ((p.upper - x).array() <= tol).any();
  }
  const double n = static_cast<double>(ps.size());
  return {active / n, infeasible / n};
}

// The scale c ∈ (0, 1] that gives kActiveShare of steps with an active bound (bisection on log c;
// the share falls as c grows).
double tight_scale(const std::vector<Problem>& ps, int j) {
  double lo = 1e-3, hi = 1.0;
  if (shares(scaled(ps, hi, j)).active >= kActiveShare) return hi;
  for (int it = 0; it < 30; ++it) {
    const double mid = std::sqrt(lo * hi);
    (shares(scaled(ps, mid, j)).active > kActiveShare ? lo : hi) = mid;
  }
  return hi;
}

std::vector<Problem> shuffled(std::vector<Problem> ps) {
  std::mt19937_64 rng(kShuffleSeed);
  for (std::size_t i = ps.size(); i > 1; --i) std::swap(ps[i - 1], ps[rng() % i]);  // Fisher-Yates
  return ps;
}

}  // namespace

std::vector<QpSet> build_qp_sets(const std::string& source_dir, int steps, const std::vector<std::string>& only) {
  const auto wanted = [&](const std::string& set) {
    return only.empty() || std::find(only.begin(), only.end(), set) != only.end();
  };
  std::vector<QpSet> sets;
  const std::string dir = source_dir + "/scenarios/";
  for (const auto& [name, file, joint] : {std::tuple{"paper", "figure8.yaml", -1},
                                          std::tuple{"mass", "figure8_mass.yaml", -1},
                                          std::tuple{"pose", "figure8_pose.yaml", kPoseTightJoint}}) {
    const std::string plain_name = name, tight_name = plain_name + "-tight", shuffled_name = plain_name + "-shuffled";
    const bool infeasible = plain_name == "paper" && wanted("infeasible");
    const bool tight = wanted(tight_name) || wanted(shuffled_name);
    if (!infeasible && !tight && !wanted(plain_name)) continue;
    std::vector<Problem> plain = record(dir + file, steps);
    if (infeasible) {
      std::vector<Problem> inf = scaled(plain, kInfeasibleScale);
      if (shares(inf).infeasible < 1.0) throw std::runtime_error("qp sets: infeasible set has feasible steps");
      sets.push_back({"infeasible", std::move(inf), kInfeasibleScale});
    }
    const double c = tight ? tight_scale(plain, joint) : 1.0;
    std::vector<Problem> tight_set = tight ? scaled(plain, c, joint) : std::vector<Problem>{};
    if (wanted(plain_name)) sets.push_back({plain_name, std::move(plain), 1.0});
    if (wanted(shuffled_name)) sets.push_back({shuffled_name, shuffled(tight_set), c});
    if (wanted(tight_name)) sets.push_back({tight_name, std::move(tight_set), c});
  }
  return sets;
}

}  // namespace ikb::micro
