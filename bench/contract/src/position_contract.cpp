#include "ikb/contract/position_contract.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "ikb/contract/alloc_counter.hpp"
#include "ikb/sim/model_chain.hpp"

namespace ikb::contract {
namespace {

constexpr int kQueries = 200;

std::string text(const char* f, double a, double b = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// The query set: query i's target and restart seed (the runner's rule: seeded uniform postures).
struct Queries {
  PoseQuery base;
  std::vector<Frame> targets;
  Queries(const SerialChain& chain, const RobotModel& model) {
    base.chain = &chain;
    base.lower = model.limits().lower;
    base.upper = model.limits().upper;
    base.seed = mid_range(base.lower, base.upper);
    base.max_iterations = 2000;
    std::uint64_t rng = 1;
    JointVec posture;
    for (int i = 0; i < kQueries; ++i) {
      random_posture(base.lower, base.upper, rng, posture);
      targets.push_back(chain.forward(posture));
    }
  }
  const PoseQuery& at(int i) {
    base.target = targets[static_cast<std::size_t>(i)];
    base.seed_rng = static_cast<std::uint64_t>(i) + 1;
    base.deadline = PoseClock::now() + std::chrono::seconds(1);
    return base;
  }
};

}  // namespace

std::vector<Check> run_position_contract(const PositionSubject& s, const RobotModel& model, const std::string& site) {
  const SerialChain chain = sim::model_chain(model, model.site_id(site));
  Queries queries(chain, model);
  std::vector<Check> out;
  auto solver = s.make();
  JointVec theta;
  Eigen::Matrix<double, 6, 1> e;
  int bad = 0, false_claims = 0, reached = 0;
  double seconds = 0;
  for (int i = 0; i < kQueries; ++i) {
    const PoseQuery& q = queries.at(i);
    const auto t0 = PoseClock::now();
    const PoseOutcome o = solver->solve(q, theta);
    seconds += std::chrono::duration<double>(PoseClock::now() - t0).count();
    const bool ok = pose_reached(q, theta, e);
    reached += ok;
    false_claims += o.converged && !ok;
    bad += !(theta.size() == chain.dof() && theta.allFinite() && (theta.array() >= q.lower.array()).all() &&
             (theta.array() <= q.upper.array()).all());
  }
  out.push_back(make("answers", bad == 0, text("%.0f of %.0f outside the limits or not finite", bad, kQueries),
                     "0 (n finite values within the limits)"));
  out.push_back(make("claims", false_claims == 0, text("%.0f claimed but not reached", false_claims),
                     "0 (checked by FK, 1e-5 per axis)"));
  out.push_back(make("reaches", reached > 0, text("%.0f of %.0f reached", reached, kQueries), "> 0"));

  {  // a target far beyond any arm
    PoseQuery q = queries.at(0);
    q.target.p += Eigen::Vector3d(10, 0, 0);
    q.deadline = PoseClock::now() + std::chrono::milliseconds(50);
    const auto t0 = PoseClock::now();
    const PoseOutcome o = solver->solve(q, theta);
    const double took = std::chrono::duration<double>(PoseClock::now() - t0).count();
    const bool sane = theta.size() == chain.dof() && theta.allFinite() && (theta.array() >= q.lower.array()).all() &&
                      (theta.array() <= q.upper.array()).all();
    out.push_back(make("unreachable", !o.converged && sane && took < 0.15,
                       std::string(o.converged ? "claimed reached" : sane ? "not claimed" : "θ not finite or outside") +
                           text(", back after %.3g s", took),
                       "not claimed, θ within the limits, back < 0.1 s after the deadline"));
  }

  {  // determinism: two fresh instances
    auto a = s.make(), b = s.make();
    bool same = true;
    JointVec ta, tb;
    for (int i = 0; i < 30 && same; ++i) {
      a->solve(queries.at(i), ta);
      b->solve(queries.at(i), tb);
      same = ta.size() == tb.size() && std::memcmp(ta.data(), tb.data(), sizeof(double) * ta.size()) == 0;
    }
    out.push_back(make("determinism", same, same ? "30 queries bit-identical" : "θ differs", "bit-identical"));
  }

  {  // heap allocations
    solver->solve(queries.at(0), theta);
    std::size_t n = 0;
    for (int i = 1; i <= 20; ++i) {
      const PoseQuery& q = queries.at(i);
      alloc_counter_start();
      solver->solve(q, theta);
      n += alloc_counter_stop();
    }
    out.push_back(make("heap allocations", n == 0, text("%.0f in 20 queries", static_cast<double>(n)), "0"));
  }
  out.push_back({"time per query", Outcome::info, text("mean %.3g us over %.0f queries", 1e6 * seconds / kQueries, kQueries),
                 "(machine-dependent; not judged)"});
  return out;
}

}  // namespace ikb::contract
