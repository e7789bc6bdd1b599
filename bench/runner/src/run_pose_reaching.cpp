// The pose-reaching benchmark (TRAC-IK's protocol by default; docs/design.md "Pose reaching"):
// the same seeded query set for every solver, each query timed on its own and checked here by
// FK, whatever the solver claims.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ikb/core/case_probe.hpp"
#include "ikb/runner/metrics.hpp"
#include "ikb/runner/progress.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/sim/model_chain.hpp"

namespace ikb {
namespace {

// The restart seed of query i: one splitmix64 step of (seed, i), so that a query's random
// restarts do not depend on the queries before it (or on which thread runs it).
std::uint64_t query_seed(std::uint64_t seed, int i) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(i) + 1;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The query set: FK of `samples` postures drawn uniformly within the limits from `seed`.
std::vector<Frame> pose_reaching_targets(const Scenario& sc, const SerialChain& chain, const JointLimits& limits) {
  std::vector<Frame> targets(static_cast<std::size_t>(sc.pose_reaching.samples));
  std::uint64_t rng = sc.pose_reaching.seed;
  JointVec posture;
  for (auto& t : targets) {
    random_posture(limits.lower, limits.upper, rng, posture);
    t = chain.forward(posture);
  }
  return targets;
}

}  // namespace

RunResult run_pose_reaching(const Scenario& sc, const RobotModel& model, const std::string& solver_name,
                            TraceMode trace, bool progress) {
  Progress lines;  // a line every 5 s
  const PoseReachingSettings& pr = sc.pose_reaching;
  const SerialChain chain = sim::model_chain(model, model.site_id(sc.site));
  const JointLimits& limits = model.limits();
  auto solver = make_position_solver(sc, solver_name);
  const std::vector<Frame> targets = pose_reaching_targets(sc, chain, limits);
  const int n = model.dof();

  RunResult result;
  if (trace == TraceMode::keep) result.queries.reserve(targets.size());
  MetricSet metrics(MetricContext{.limits = limits, .dt = sc.dt, .steps = 0, .reach = model.reach(), .queries = pr.samples});
  std::array<long long, kStatusCount> counts{};
  PoseQuery query;
  query.chain = &chain;
  query.lower = limits.lower;
  query.upper = limits.upper;
  query.tolerance = pr.tolerance;
  query.max_iterations = pr.max_iterations;
  const JointVec mid = mid_range(limits.lower, limits.upper);
  std::uint64_t seed_rng = query_seed(pr.seed, -2);  // the `random` seed postures' stream
  const auto limit = std::chrono::duration_cast<PoseClock::duration>(std::chrono::duration<double>(pr.time_limit_s));
  JointVec theta = mid, previous = mid;
  long long diverged_at = -1;

  for (int i = 0; i < pr.samples; ++i) {
    query.target = targets[static_cast<std::size_t>(i)];
    if (pr.seed_posture == SeedPosture::mid) query.seed = mid;
    else if (pr.seed_posture == SeedPosture::random) random_posture(limits.lower, limits.upper, seed_rng, query.seed);
    else query.seed = previous;
    query.seed_rng = query_seed(pr.seed, i);
    const auto start = PoseClock::now();
    query.deadline = start + limit;
    probe_solve_begins(NAN, std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count());
    const PoseOutcome o = solver->solve(query, theta);
    probe_solve_ends();
    const double seconds = std::chrono::duration<double>(PoseClock::now() - start).count();

    QuerySample s;
    s.claimed = o.converged;
    s.time_s = seconds;
    s.iterations = o.iterations;
    s.restarts = o.restarts;
    Eigen::Matrix<double, 6, 1> e;
    s.solved = pose_reached(query, theta, e);
    s.position_error = e.head<3>().norm();
    s.orientation_error = e.tail<3>().norm();
    const bool finite = theta.size() == n && theta.allFinite();
    if (!finite && diverged_at < 0) diverged_at = i;
    const Status status = s.solved ? Status::ok : finite ? Status::max_iter : Status::diverged;
    ++counts[static_cast<std::size_t>(status)];
    StepSample sample;
    sample.recorded = false;
    sample.status = status;
    sample.query = &s;
    metrics.add(sample);
    if (trace == TraceMode::keep)
      result.queries.push_back({i, s.solved, s.claimed, seconds, o.iterations, o.restarts, s.position_error,
                                s.orientation_error, finite ? theta : JointVec::Constant(n, NAN)});
    // the next query's `previous` seed: this answer if it is a posture within the limits
    previous = finite ? JointVec(theta.cwiseMax(limits.lower).cwiseMin(limits.upper)) : mid;
    if (progress && lines.due()) {
      const double elapsed = lines.elapsed(), done = (i + 1.0) / pr.samples;
      std::fprintf(stderr, "run %s: %d of %d queries (%.0f %%), %.0f s elapsed, ETA %.0f s\n", solver_name.c_str(),
                   i + 1, pr.samples, 100 * done, elapsed, Progress::eta(elapsed, done));
    }
  }

  Summary& sum = result.summary;
  sum.solver = solver_name;
  sum.scenario = sc.name;
  sum.trajectory = std::string(kPoseReaching);
  sum.period_s = 0;
  sum.dt = sc.dt;
  sum.duration = 0;
  sum.status_counts = counts;
  Status worst = Status::ok;
  for (int i = 0; i < kStatusCount; ++i)
    if (counts[static_cast<std::size_t>(i)]) worst = static_cast<Status>(i);
  sum.status = std::string(to_string(worst));
  if (diverged_at >= 0)
    sum.diverged_reason = "query " + std::to_string(diverged_at) + " (and " +
                          std::to_string(counts[static_cast<std::size_t>(Status::diverged)] - 1) +
                          " more): the solver returned a non-finite θ or one of the wrong size";
  sum.values = metrics.values();
  return result;
}

}  // namespace ikb
