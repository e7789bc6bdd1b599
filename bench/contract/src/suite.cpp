// The whole contract in table order, the timing beside dls and qp-exact, and the printed table.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ikb/contract/contract.hpp"

namespace ikb::contract {
namespace {

const SolverEntry& builtin(std::string_view name) {
  for (const auto* e : builtin_solvers())
    if (e->name == name) return *e;
  throw InputError("contract: built-in solver '" + std::string(name) + "' missing");
}

double quantile(std::vector<double>& v, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

std::vector<StepTiming> step_times(const Subject& s, RobotProblems& robot, int rounds) {
  // A smooth joint path around a regular posture with a circular ṙ, as a run's steps follow.
  std::mt19937_64 rng(700);
  const JointVec q0 = robot.regular_posture(rng);
  std::vector<Problem> path;
  for (int k = 0; k < 1000; ++k) {
    const double t = 1e-3 * k;
    JointVec q = q0;
    for (int i = 0; i < robot.dof(); ++i) q(i) += 0.2 * std::sin(2.0 * t + i);
    path.push_back(robot.at(q, 0.05 * Eigen::Vector3d(std::cos(t), std::sin(t), 0.2)));
  }
  std::vector<Subject> subjects{s, default_subject(builtin("dls"), s.context),
                                default_subject(builtin("qp-exact"), s.context)};
  std::vector<std::unique_ptr<Solver>> solvers;
  for (const auto& x : subjects) solvers.push_back(x.make());
  std::vector<std::vector<double>> ns(subjects.size());
  JointVec qdot(robot.dof());
  using Clock = std::chrono::steady_clock;
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t j = 0; j < solvers.size(); ++j) {  // in turns: the same machine load for all
      solvers[j]->reset();
      for (const auto& p : path) {
        const auto t0 = Clock::now();
        solvers[j]->solve(p, qdot);
        ns[j].push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count());
      }
    }
  }
  std::vector<StepTiming> out;
  for (std::size_t j = 0; j < subjects.size(); ++j)
    out.push_back({subjects[j].entry->name, quantile(ns[j], 0.5), quantile(ns[j], 0.99)});
  return out;
}

std::vector<Check> run_contract(const Subject& s, RobotProblems& robot) {
  std::vector<Check> out{task_position(s, robot), task_pose(s, robot), bounds(s, robot),
                         singular(s, robot),      determinism(s, robot), allocations(s, robot),
                         kkt(s, robot)};
  const auto t = step_times(s, robot);
  char buf[256];
  std::snprintf(buf, sizeof buf, "median %.0f ns, p99 %.0f ns", t[0].median_ns, t[0].p99_ns);
  std::string beside;
  for (std::size_t j = 1; j < t.size(); ++j) {
    char b[96];
    std::snprintf(b, sizeof b, "%s%s %.0f / %.0f ns", j > 1 ? ", " : "", t[j].solver.c_str(), t[j].median_ns,
                  t[j].p99_ns);
    beside += b;
  }
  out.push_back({"time per step", Outcome::info, buf, "none (same run: " + beside + ")"});
  return out;
}

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::pass: return "pass";
    case Outcome::fail: return "FAIL";
    case Outcome::skip: return "skip";
    case Outcome::info: return "info";
  }
  return "?";
}

bool passed(const std::vector<Check>& checks) {
  return std::none_of(checks.begin(), checks.end(), [](const Check& c) { return c.outcome == Outcome::fail; });
}

std::string contract_table(const std::vector<Check>& checks) {
  // Columns: UTF-8 code points, less the combining marks U+0300..U+036F (the dot of θ̇).
  auto width = [](const std::string& t) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto c = static_cast<unsigned char>(t[i]);
      const auto next = i + 1 < t.size() ? static_cast<unsigned char>(t[i + 1]) : 0;
      w += (c & 0xC0) != 0x80 && c != 0xCC && !(c == 0xCD && next < 0xB0);
    }
    return w;
  };
  std::size_t w0 = 5, w2 = 8;
  for (const auto& c : checks) w0 = std::max(w0, width(c.name)), w2 = std::max(w2, width(c.figure));
  auto row = [&](const std::string& a, const std::string& b, const std::string& c, const std::string& d) {
    return a + std::string(w0 - width(a) + 2, ' ') + b + std::string(8 - width(b), ' ') + c +
           std::string(w2 - width(c) + 2, ' ') + d + "\n";
  };
  std::string out = row("check", "result", "measured", "threshold");
  for (const auto& c : checks) out += row(c.name, outcome_name(c.outcome), c.figure, c.threshold);
  return out;
}

}  // namespace ikb::contract
