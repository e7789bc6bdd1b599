#include "ikb/sim/arm_reach.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace ikb {

ArmReach compute_arm_reach(const mjModel* m, int site) {
  ArmReach out;
  const int n = m->nq;
  if (n < 2 || site < 0 || site >= m->nsite) return out;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  for (int j = 0; j < n; ++j) d->qpos[j] = 0;
  mj_kinematics(m, d.get());
  const int joint2 = 1;
  out.shoulder = Eigen::Vector3d(d->xanchor[3 * joint2], d->xanchor[3 * joint2 + 1], d->xanchor[3 * joint2 + 2]);
  out.revolute_base = m->jnt_type[0] == mjJNT_HINGE;
  if (out.revolute_base) {
    out.axis_point = Eigen::Vector3d(d->xanchor[0], d->xanchor[1], d->xanchor[2]);
    out.axis = Eigen::Vector3d(d->xaxis[0], d->xaxis[1], d->xaxis[2]).normalized();
    if (m->jnt_limited[0]) out.lower = m->jnt_range[0], out.upper = m->jnt_range[1];
  }
  // joint 1 is held at 0 when it is a hinge (it only swings the shoulder along its arc)
  // (a shoulder on joint 1's axis keeps its distance whatever joint 1 does: it may move, and the
  // search then has all n joints)
  const int first = out.revolute_base && out.radial(out.shoulder).norm() > 1e-9 ? 1 : 0;

  Eigen::MatrixXd jac(3, n);
  std::vector<double> jp(static_cast<std::size_t>(3 * n));
  std::mt19937 rng(20261213);
  double best = 0;
  std::vector<double> previous(static_cast<std::size_t>(n));
  const auto distance = [&] {
    mj_kinematics(m, d.get());
    return (Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]) -
            out.shoulder).norm();
  };
  for (int start = 0; start < 32; ++start) {
    for (int j = first; j < n; ++j) {
      // an unlimited hinge (continuous joint) is drawn over one turn
      const double lo = m->jnt_limited[j] ? m->jnt_range[2 * j] : -M_PI, hi = m->jnt_limited[j] ? m->jnt_range[2 * j + 1] : M_PI;
      d->qpos[j] = start == 0 ? std::clamp(0.0, lo, hi) : std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    double current = distance(), reach_step = 0.05;
    for (int it = 0; it < 400 && reach_step > 1e-12; ++it) {
      // a damped least-squares step towards reach_step beyond the site, radially from the
      // shoulder; kept if it gets farther, else undone and halved (the optimum is singular)
      mj_comPos(m, d.get());
      mj_jacSite(m, d.get(), jp.data(), nullptr, site);
      for (int a = 0; a < 3; ++a)
        for (int j = 0; j < n; ++j) jac(a, j) = j < first ? 0.0 : jp[static_cast<std::size_t>(a * n + j)];
      const Eigen::Vector3d r =
          Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]) - out.shoulder;
      if (r.norm() < 1e-9) break;
      const Eigen::Matrix3d a = jac * jac.transpose() + 1e-8 * Eigen::Matrix3d::Identity();
      const Eigen::VectorXd step = jac.transpose() * a.ldlt().solve(reach_step * r.normalized());
      for (int j = 0; j < n; ++j) {
        previous[static_cast<std::size_t>(j)] = d->qpos[j];
        d->qpos[j] = m->jnt_limited[j] ? std::clamp(d->qpos[j] + step(j), m->jnt_range[2 * j], m->jnt_range[2 * j + 1])
                                       : d->qpos[j] + step(j);
      }
      const double next = distance();
      if (next > current) {
        current = next;
      } else {
        for (int j = 0; j < n; ++j) d->qpos[j] = previous[static_cast<std::size_t>(j)];
        distance();
        reach_step *= 0.5;
      }
    }
    best = std::max(best, current);
  }
  out.radius = best;
  return out;
}

}  // namespace ikb
