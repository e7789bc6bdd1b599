// The contract's checks (ikb/contract/contract.hpp): each draws its own seeded problems, runs
// the subject and says what it measured against what passes.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "ikb/contract/alloc_counter.hpp"
#include "ikb/contract/contract.hpp"
#include "ikb/contract/kkt.hpp"
#include "ikb/solvers/qp_exact.hpp"

namespace ikb::contract {

std::string fmt(const char* f, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

Check make(std::string name, bool ok, std::string figure, std::string threshold) {
  return {std::move(name), ok ? Outcome::pass : Outcome::fail, std::move(figure), std::move(threshold)};
}

namespace {

bool bit_equal(const JointVec& a, const JointVec& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

}  // namespace


StepResult settled_step(const SolverEntry& entry, Solver& s, const Problem& p, JointVec& qdot) {
  s.reset();
  StepResult r = s.solve(p, qdot);
  JointVec last = qdot;
  for (int i = 1; i < entry.settle_calls; ++i) {
    r = s.solve(p, qdot);
    if (qdot.size() == last.size() && qdot.allFinite() &&
        (qdot - last).cwiseAbs().maxCoeff() <= kSettled * (1.0 + qdot.cwiseAbs().maxCoeff()))
      break;  // at its fixed point
    last = qdot;
  }
  return r;
}

Check task_position(const Subject& s, RobotProblems& robot) {
  const auto solver = s.make();
  const SolverKind kind = s.entry->kind;
  std::mt19937_64 rng(100);
  double worst = 0, least = INFINITY;  // worst relative miss; least Jθ̇·ṙ / |ṙ|²
  for (int trial = 0; trial < 100; ++trial) {
    const JointVec q = robot.regular_posture(rng);
    const Problem p = robot.at(q, 0.05 * gaussian3(rng).normalized());
    JointVec qdot(robot.dof());
    const StepResult r = settled_step(*s.entry, *solver, p, qdot);
    if (!qdot.allFinite() || r.status == Status::diverged)
      return make("task (position)", false, "trial " + std::to_string(trial) + ": " +
                  (qdot.allFinite() ? "diverged" : "non-finite θ̇"), "finite, not diverged");
    worst = std::max(worst, (p.J * qdot - p.rdot).norm() / p.rdot.norm());
    least = std::min(least, (p.J * qdot).dot(p.rdot) / p.rdot.squaredNorm());
  }
  switch (kind) {
    case SolverKind::exact: return make("task (position)", worst < 1e-6, fmt("worst miss %.2g", worst), "< 1e-06 (exact)");
    case SolverKind::damped: return make("task (position)", worst < 0.05, fmt("worst miss %.2g", worst), "< 0.05 (damped)");
    case SolverKind::descent: break;
  }
  return make("task (position)", least > 0, fmt("least Jθ̇·ṙ/|ṙ|² %.2g", least), "> 0 (descent)");
}

Check task_pose(const Subject& s, RobotProblems& robot) {
  const auto solver = s.make();
  const SolverKind kind = s.entry->kind;
  std::mt19937_64 rng(200);
  int regular = 0, counted = 0;
  double worst = 0;
  for (int draw = 0; draw < 2000 && regular < 30; ++draw) {
    const Problem p = robot.draw(rng, /*regular=*/true, 0.03, /*pose=*/true, 0.05);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd{Eigen::MatrixXd(p.J)};
    const auto& sv = svd.singularValues();
    if (sv.minCoeff() < 0.1 * sv.maxCoeff()) continue;  // regular for the 6-D task too (cond < 10)
    ++regular;
    JointVec qdot(robot.dof());
    settled_step(*s.entry, *solver, p, qdot);
    if (!qdot.allFinite())
      return make("task (pose)", false, "problem " + std::to_string(regular) + ": non-finite θ̇", "finite");
    if (((qdot - p.lower).array() < 1e-9).any() || ((p.upper - qdot).array() < 1e-9).any())
      continue;  // a bound is active: infeasible for the bounded solvers, not a contract case
    ++counted;
    worst = std::max(worst, (p.J * qdot - p.rdot).norm() / p.rdot.norm());
  }
  const std::string figure = fmt("worst miss %.2g", worst) + " (" + std::to_string(counted) + " of 30 without an active bound)";
  if (regular < 30) return make("task (pose)", false, figure, "30 regular problems (cond(J) < 10) in 2000 draws");
  switch (kind) {
    case SolverKind::exact: return make("task (pose)", worst < 1e-6, figure, "< 1e-06 (exact)");
    case SolverKind::damped: return make("task (pose)", worst < 0.1, figure, "< 0.1 (damped)");
    case SolverKind::descent: break;
  }
  return make("task (pose)", true, figure, "finite (descent: no accuracy bound)");
}

Check bounds(const Subject& s, RobotProblems& robot) {
  if (!s.entry->takes_bounds)
    return {"bounds", Outcome::skip, "-", "takes_bounds = false: the runner clamps θ"};
  const auto solver = s.make();
  std::mt19937_64 rng(300);
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Problem p = robot.draw(rng, /*regular=*/false, 2.0);  // often infeasible
    JointVec qdot(robot.dof());
    solver->solve(p, qdot);  // one step from the previous state, as in a run
    const double out = std::max((p.lower - qdot).maxCoeff(), (qdot - p.upper).maxCoeff());
    worst = std::max(worst, std::isnan(out) ? INFINITY : out);
  }
  return make("bounds", worst <= 1e-12, fmt("worst excess %.2g rad/s", std::max(worst, 0.0)), "<= 1e-12");
}

Check singular(const Subject& s, RobotProblems& robot) {
  // θ = 0: the arm points straight up, J loses rank (every axis meets the vertical line).
  const auto solver = s.make();
  double peak = 0;
  int diverged = 0;
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0, 0, 0.1),
                                  Eigen::Vector3d(0.05, -0.05, 0.02)}) {
    for (bool pose : {false, true}) {
      const Problem p = robot.at(JointVec::Zero(robot.dof()), v, pose, Eigen::Vector3d(0.1, 0, 0));
      JointVec qdot(robot.dof());
      solver->reset();
      if (solver->solve(p, qdot).status == Status::diverged) {  // reported, not propagated: allowed
        ++diverged;
        continue;
      }
      peak = std::max(peak, qdot.allFinite() ? qdot.cwiseAbs().maxCoeff() : INFINITY);
    }
  }
  std::string figure = std::isfinite(peak) ? fmt("max |θ̇| %.3g rad/s", peak) : "non-finite θ̇";
  if (diverged) figure += ", " + std::to_string(diverged) + " of 6 diverged (reported)";
  return make("singular J", peak < 100.0, figure, "finite, < 100 rad/s");
}

Check determinism(const Subject& s, RobotProblems& robot) {
  std::mt19937_64 rng(500);
  std::vector<Problem> seq;
  for (int i = 0; i < 40; ++i)
    seq.push_back(robot.draw(rng, /*regular=*/true, 0.1, /*pose=*/i % 3 == 2, 0.05));
  auto pass = [&](Solver& solver) {
    std::vector<JointVec> out;
    for (const auto& p : seq) {
      JointVec qdot = JointVec::Zero(robot.dof());
      solver.solve(p, qdot);
      out.push_back(qdot);
    }
    return out;
  };
  const auto a = s.make();
  const auto first = pass(*a);
  a->reset();
  const auto after_reset = pass(*a);
  const auto fresh = pass(*s.make());
  int reset_diff = 0, fresh_diff = 0;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    reset_diff += !bit_equal(first[i], after_reset[i]);
    fresh_diff += !bit_equal(first[i], fresh[i]);
  }
  return make("determinism, reset()", reset_diff == 0 && fresh_diff == 0,
              std::to_string(reset_diff) + " of 40 steps differ after reset(), " + std::to_string(fresh_diff) +
                  " in a new instance",
              "0 (bit-identical)");
}

Check allocations(const Subject& s, RobotProblems& robot) {
  std::mt19937_64 rng(400);
  std::vector<Problem> problems;
  for (int i = 0; i < 20; ++i) {
    const JointVec q = robot.regular_posture(rng);  // then v: sequenced, as in draw()
    const Eigen::Vector3d v = 0.1 * gaussian3(rng);
    problems.push_back(robot.at(q, v, i % 2 == 1, Eigen::Vector3d(0.0, 0.1, 0.0)));
  }
  const auto solver = s.make();
  JointVec qdot(robot.dof());
  for (const auto& p : problems) solver->solve(p, qdot);  // warm-up: first-use set-up allowed
  alloc_counter_start();
  for (const auto& p : problems) solver->solve(p, qdot);
  const std::size_t n = alloc_counter_stop();
  return make("heap allocations", n == 0,
              std::to_string(n) + " in 20 steps (" + fmt("%.3g per step)", static_cast<double>(n) / 20.0), "0");
}

Check kkt(const Subject& s, RobotProblems& robot) {
  if (!s.entry->solves_qp) return {"KKT vs qp-exact", Outcome::skip, "-", "solves_qp = false"};
  const auto solver = s.make();
  QpExact exact;
  std::mt19937_64 rng(600);
  int solved = 0;
  double worst_x = 0, worst_kkt = 0;
  for (int attempt = 0; attempt < 400 && solved < 40; ++attempt) {
    const Problem p = robot.draw(rng, /*regular=*/false, 0.3);  // bounds often active
    JointVec star(robot.dof()), x(robot.dof());
    exact.reset();
    if (exact.solve(p, star).status != Status::ok) continue;  // infeasible: no minimiser to compare
    ++solved;
    settled_step(*s.entry, *solver, p, x);
    const double dx = x.allFinite() ? (x - star).cwiseAbs().maxCoeff() : INFINITY;
    worst_x = std::max(worst_x, dx);
    worst_kkt = std::max(worst_kkt, x.allFinite() ? kkt_residual(p, x, exact.multiplier()) : INFINITY);
  }
  return make("KKT vs qp-exact", solved >= 20 && worst_x < 1e-6 && worst_kkt < 1e-6,
              fmt("max |θ̇ − θ̇*| %.2g", worst_x) + fmt(", KKT residual %.2g", worst_kkt) + " (" +
                  std::to_string(solved) + " problems)",
              "< 1e-06, < 1e-06");
}

}  // namespace ikb::contract
