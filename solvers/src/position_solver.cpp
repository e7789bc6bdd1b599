#include "ikb/solvers/position_solver.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "position_list.hpp"

namespace ikb {

#define IKB_DECLARE(entry) const PositionSolverEntry& entry();
IKB_BUILTIN_POSITION_SOLVERS(IKB_DECLARE)
#undef IKB_DECLARE

std::span<const PositionSolverEntry* const> builtin_position_solvers() {
#define IKB_REF(entry) &entry(),
  static const std::array kList{IKB_BUILTIN_POSITION_SOLVERS(IKB_REF)};
#undef IKB_REF
  return kList;
}

namespace {
// splitmix64 (Steele, Lea, Flood 2014): a 64-bit state, one multiply-xorshift per draw.
double uniform01(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;  // [0, 1)
}
bool bounded(double lo, double hi) { return std::isfinite(lo) && std::isfinite(hi) && hi - lo < 1e9; }
}  // namespace

void random_posture(const JointVec& lower, const JointVec& upper, std::uint64_t& rng, JointVec& theta) {
  theta.resize(lower.size());
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    const bool b = bounded(lower(i), upper(i));
    const double lo = b ? lower(i) : -std::numbers::pi, hi = b ? upper(i) : std::numbers::pi;
    theta(i) = lo + (hi - lo) * uniform01(rng);
  }
}

JointVec mid_range(const JointVec& lower, const JointVec& upper) {
  JointVec mid(lower.size());
  for (Eigen::Index i = 0; i < lower.size(); ++i)
    mid(i) = bounded(lower(i), upper(i)) ? 0.5 * (lower(i) + upper(i)) : 0.0;
  return mid;
}

bool pose_reached(const PoseQuery& q, const JointVec& theta, Eigen::Matrix<double, 6, 1>& error) {
  if (theta.size() != q.chain->dof() || !theta.allFinite()) {
    error.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  error = pose_error(q.chain->forward(theta), q.target);
  return (theta.array() >= q.lower.array()).all() && (theta.array() <= q.upper.array()).all() &&
         q.tolerance.met(error);
}

}  // namespace ikb
