// The metrics table: one entry per summary field (see metrics.hpp). Each entry's accumulator is
// built from the small generic ones below (a mean, a max, a count over the rows of [0, T] or of
// the whole run) or written out where it needs more.
#include "ikb/runner/metrics.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ikb {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Field = double (*)(const StepSample&);
using Test = bool (*)(const StepSample&, const MetricContext&);

bool main_phase(const StepSample& s) { return s.recorded && s.t >= 0; }  // [0, T] of eq. 31

// Mean of a field over the rows of [0, T] (NaN without any).
class MeanOverMain final : public MetricAccumulator {
 public:
  explicit MeanOverMain(Field f) : f_(f) {}
  void add(const StepSample& s) override {
    if (!main_phase(s)) return;
    sum_ += f_(s);
    ++n_;
  }
  double value() const override { return n_ ? sum_ / static_cast<double>(n_) : kNaN; }

 private:
  Field f_;
  double sum_ = 0;
  long long n_ = 0;
};

// Max of a field over the rows of [0, T] (NaN without any; the max starts at 0).
class MaxOverMain final : public MetricAccumulator {
 public:
  explicit MaxOverMain(Field f) : f_(f) {}
  void add(const StepSample& s) override {
    if (!main_phase(s)) return;
    max_ = std::max(max_, f_(s));
    any_ = true;
  }
  double value() const override { return any_ ? max_ : kNaN; }

 private:
  Field f_;
  double max_ = 0;
  bool any_ = false;
};

// Rows (approach included) for which a test holds.
class CountRows final : public MetricAccumulator {
 public:
  CountRows(Test test, const MetricContext& c) : test_(test), c_(c) {}
  void add(const StepSample& s) override { n_ += s.recorded && test_(s, c_); }
  double value() const override { return static_cast<double>(n_); }

 private:
  Test test_;
  MetricContext c_;
  long long n_ = 0;
};

// Time spent in one solver status: solves (the diverged one included) × Δt.
class TimeInStatus final : public MetricAccumulator {
 public:
  TimeInStatus(Status status, double dt) : status_(status), dt_(dt) {}
  void add(const StepSample& s) override { n_ += !s.query && s.status == status_; }
  double value() const override { return static_cast<double>(n_) * dt_; }

 private:
  Status status_;
  double dt_;
  long long n_ = 0;
};

// Over the rows of [0, T] whose target is reachable (`inside`) or not: the mean or the max of
// ‖r − r_d‖, the max of StepSample::beyond, or the time (rows × Δt). NaN (mean, max) without such rows.
class OverReach final : public MetricAccumulator {
 public:
  enum What { mean_error, max_error, max_beyond, time, speed_ratio };
  OverReach(bool inside, What w, const MetricContext& c) : inside_(inside), w_(w), c_(c) {}
  void add(const StepSample& s) override {
    if (!main_phase(s) || !c_.reach.valid()) return;
    const double beyond = s.beyond;  // the distance of r_d from the shoulder's arc − R
    if ((beyond <= 0) != inside_) return;
    ++n_;
    sum_ += s.err;
    const double v = w_ == max_beyond ? beyond : w_ == speed_ratio ? s.speed_ratio : s.err;
    max_ = std::max(max_, v);
  }
  double value() const override {
    if (w_ == time) return static_cast<double>(n_) * c_.dt;
    if (!n_) return kNaN;
    return w_ == mean_error ? sum_ / static_cast<double>(n_) : max_;
  }

 private:
  bool inside_;
  What w_;
  MetricContext c_;
  long long n_ = 0;
  double sum_ = 0, max_ = -INFINITY;
};

// Min over rows and joints of the distance to the nearest position limit (rad).
class MinLimitMargin final : public MetricAccumulator {
 public:
  explicit MinLimitMargin(const MetricContext& c) : c_(c) {}
  void add(const StepSample& s) override {
    if (!s.recorded) return;
    const JointVec margin = (*s.q - c_.limits.lower).cwiseMin(c_.limits.upper - *s.q);
    min_ = std::min(min_, margin.minCoeff());
  }
  double value() const override { return min_; }

 private:
  MetricContext c_;
  double min_ = INFINITY;
};

// Solve times of the recorded steps: mean, or the p99 (the sample at floor(0.99 (N − 1)) in order).
class SolveTime final : public MetricAccumulator {
 public:
  SolveTime(bool p99, const MetricContext& c) : p99_(p99) { times_.reserve(static_cast<std::size_t>(c.steps)); }
  void add(const StepSample& s) override {
    if (s.recorded) times_.push_back(s.solve_ns);
  }
  double value() const override {
    if (times_.empty()) return 0;
    if (!p99_) {
      double sum = 0;
      for (double t : times_) sum += t;
      return sum / static_cast<double>(times_.size());
    }
    std::vector<double> sorted = times_;
    const auto at = sorted.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(sorted.size() - 1));
    std::nth_element(sorted.begin(), at, sorted.end());
    return *at;
  }

 private:
  bool p99_;
  std::vector<double> times_;
};

// Peak ‖θ̈‖ over [0, T], θ̈ by the backward difference of θ̇ between consecutive rows of [0, T].
class PeakJointAcceleration final : public MetricAccumulator {
 public:
  explicit PeakJointAcceleration(const MetricContext& c) : dt_(c.dt) {}
  void add(const StepSample& s) override {
    if (!main_phase(s)) return;
    if (have_) peak_ = std::max(peak_, (*s.dq - previous_).norm() / dt_);
    previous_ = *s.dq;
    have_ = true;
  }
  double value() const override { return have_ ? peak_ : kNaN; }

 private:
  double dt_;
  JointVec previous_;
  bool have_ = false;
  double peak_ = 0;
};

// The longest run of consecutive rows of [0, T] where the arm stands still while its target
// moves within the reach: ‖θ̇‖ ≤ kStallSpeed, ‖r_d − r_d,prev‖/Δt ≥ kMovingTarget and r_d within
// the stretched reach (a stall, not a lag; beyond the reach standing at its edge is the best there is).
class LongestStall final : public MetricAccumulator {
 public:
  static constexpr double kStallSpeed = 1e-3;    // rad/s: "‖θ̇‖ ≈ 0"
  static constexpr double kMovingTarget = 1e-3;  // m/s: the target moves
  explicit LongestStall(const MetricContext& c) : dt_(c.dt) {}
  void add(const StepSample& s) override {
    if (!main_phase(s)) return;
    const bool moving = have_ && (*s.xd - previous_).norm() >= kMovingTarget * dt_ && s.beyond <= 0;
    previous_ = *s.xd;
    have_ = true;
    run_ = moving && s.dq->norm() <= kStallSpeed ? run_ + 1 : 0;
    longest_ = std::max(longest_, run_);
  }
  double value() const override { return have_ ? static_cast<double>(longest_) * dt_ : kNaN; }

 private:
  double dt_;
  Eigen::Vector3d previous_ = Eigen::Vector3d::Zero();
  bool have_ = false;
  long long run_ = 0, longest_ = 0;
};

// A servo statistic of the dynamic mode (NaN in kinematic runs).
class ServoStat final : public MetricAccumulator {
 public:
  enum What { max_joint, max_flange, max_flange_t, mean_flange, max_force };
  explicit ServoStat(What w) : w_(w) {}
  void add(const StepSample& s) override {
    if (!s.servo) return;
    const ServoSample& v = *s.servo;
    any_ = true;
    if (!v.tracked && w_ != max_force) return;
    switch (w_) {
      case max_joint: acc_ = std::max(acc_, v.joint_error); break;
      case max_flange:
      case max_flange_t:
        if (v.flange_error > acc_) acc_ = v.flange_error, t_ = s.t;
        break;
      case mean_flange: acc_ += v.flange_error, ++n_; break;
      case max_force: acc_ = std::max(acc_, v.force_ratio); break;
    }
  }
  double value() const override {
    if (!any_) return kNaN;
    if (w_ == max_flange_t) return t_;
    if (w_ == mean_flange) return n_ ? acc_ / static_cast<double>(n_) : kNaN;
    return acc_;
  }

 private:
  What w_;
  double acc_ = 0, t_ = 0;
  long long n_ = 0;
  bool any_ = false;
};

// A field of the step that ended the run as diverged (NaN if it did not, or if not defined).
class DivergenceField final : public MetricAccumulator {
 public:
  enum What { at_s, joint_index, crossed_value, crossed_limit };
  explicit DivergenceField(What w) : w_(w) {}
  void add(const StepSample& s) override {
    if (s.divergence) d_ = *s.divergence, any_ = true;
  }
  double value() const override {
    if (!any_) return kNaN;
    switch (w_) {
      case at_s: return d_.t;
      case joint_index: return d_.joint >= 0 ? d_.joint + 1.0 : kNaN;
      case crossed_value: return d_.value;
      case crossed_limit: return d_.limit;
    }
    return kNaN;
  }

 private:
  What w_;
  Divergence d_;
  bool any_ = false;
};

// A statistic over the queries of a pose-reaching run (NaN without queries).
class QueryStat final : public MetricAccumulator {
 public:
  enum What { count, rate, mean_time, mean_time_solved, median_time, p99_time, iterations, restarts,
              max_position_solved, max_orientation_solved, unverified };
  QueryStat(What w, const MetricContext& c) : w_(w) {
    if (w == median_time || w == p99_time) solved_times_.reserve(static_cast<std::size_t>(c.queries));
  }
  void add(const StepSample& s) override {
    if (!s.query) return;
    const QuerySample& q = *s.query;
    ++n_;
    time_ += q.time_s;
    iterations_ += q.iterations;
    restarts_ += q.restarts;
    unverified_ += q.claimed && !q.solved;
    if (!q.solved) return;
    ++solved_;
    max_position_ = std::max(max_position_, q.position_error);
    max_orientation_ = std::max(max_orientation_, q.orientation_error);
    if (w_ == median_time || w_ == p99_time) solved_times_.push_back(q.time_s);
  }
  double value() const override {
    if (!n_) return kNaN;
    const double n = static_cast<double>(n_), solved = static_cast<double>(solved_);
    switch (w_) {
      case count: return n;
      case rate: return solved / n;
      case mean_time: return time_ / n;
      case mean_time_solved: return solved_ ? time_ / solved : kNaN;
      case median_time: return quantile(0.5);
      case p99_time: return quantile(0.99);
      case iterations: return static_cast<double>(iterations_) / n;
      case restarts: return static_cast<double>(restarts_) / n;
      case max_position_solved: return solved_ ? max_position_ : kNaN;
      case max_orientation_solved: return solved_ ? max_orientation_ : kNaN;
      case unverified: return static_cast<double>(unverified_);
    }
    return kNaN;
  }

 private:
  // The sample at floor(p (N − 1)) of the solved queries' times in order (NaN without any).
  double quantile(double p) const {
    if (solved_times_.empty()) return kNaN;
    std::vector<double> sorted = solved_times_;
    const auto at = sorted.begin() + static_cast<std::ptrdiff_t>(p * static_cast<double>(sorted.size() - 1));
    std::nth_element(sorted.begin(), at, sorted.end());
    return *at;
  }
  What w_;
  long long n_ = 0, solved_ = 0, iterations_ = 0, restarts_ = 0, unverified_ = 0;
  double time_ = 0, max_position_ = 0, max_orientation_ = 0;
  std::vector<double> solved_times_;
};

// The pose-reaching metrics. Every one but the query count depends on the wall-time limit per
// query, hence on the machine: they go to sweep_timing.csv, not sweep.csv.
void add_pose_reaching_metrics(std::vector<MetricEntry>& t) {
  using Q = QueryStat;
  struct Def {
    const char* key;
    const char* unit;
    const char* description;
    Q::What what;
    // The printed table's column: header, scale, printf format (none by default).
    struct Column {
      const char* header = "";
      double scale = 1;
      const char* format = "";
    } column = {};
  };
  const Def defs[] = {
      {"pose_queries", "", "pose reaching: queries run", Q::count},
      {"solve_rate", "", "pose reaching: share of the queries reached (FK within the tolerance, joints within the limits, checked by the runner)", Q::rate, {"solved[%]", 100, "%9.2f"}},
      {"mean_query_time_s", "s", "pose reaching: mean wall time over all queries (a failure counts at the time it took)", Q::mean_time, {"mean[us]", 1e6, "%9.1f"}},
      {"mean_time_per_solved_s", "s", "pose reaching: total wall time / queries reached (the figure TRAC-IK's test program prints)", Q::mean_time_solved, {"per-solved[us]", 1e6, "%15.1f"}},
      {"median_solved_query_time_s", "s", "pose reaching: median wall time of the queries reached", Q::median_time, {"median[us]", 1e6, "%11.1f"}},
      {"p99_solved_query_time_s", "s", "pose reaching: 99th percentile of the wall time of the queries reached", Q::p99_time, "p99[us]", 1e6, "%9.1f"},
      {"mean_query_iterations", "", "pose reaching: mean iterations per query (all restarts)", Q::iterations, {"iter", 1, "%8.1f"}},
      {"mean_query_restarts", "", "pose reaching: mean random restarts per query", Q::restarts, {"restarts", 1, "%9.2f"}},
      {"max_position_error_solved_m", "m", "pose reaching: max ‖Δp‖ over the queries reached", Q::max_position_solved},
      {"max_orientation_error_solved_rad", "rad", "pose reaching: max rotation angle over the queries reached", Q::max_orientation_solved},
      {"unverified_claims", "", "pose reaching: queries the solver said it reached that the runner's check refused", Q::unverified, {"false+", 1, "%7.0f"}},
  };
  for (const Def& d : defs)
    t.push_back(MetricEntry{.key = d.key,
                            .unit = d.unit,
                            .description = d.description,
                            .kind = d.what == Q::count || d.what == Q::unverified ? MetricKind::count : MetricKind::real,
                            .machine_dependent = d.what != Q::count,
                            .gate = MetricGate::none,
                            .column = d.column.header,
                            .column_scale = d.column.scale,
                            .column_format = d.column.format,
                            .make = [w = d.what](const MetricContext& c) { return std::make_unique<Q>(w, c); },
                            .scope = MetricScope::pose_reaching});
}

template <class A, class... Args>
std::function<std::unique_ptr<MetricAccumulator>(const MetricContext&)> with(Args... args) {
  return [=](const MetricContext&) { return std::make_unique<A>(args...); };
}
template <class A, class... Args>
std::function<std::unique_ptr<MetricAccumulator>(const MetricContext&)> with_context(Args... args) {
  return [=](const MetricContext& c) { return std::make_unique<A>(args..., c); };
}

MetricEntry time_in(Status s) {
  const std::string name(to_string(s));
  std::string key = "time_" + name + "_s";
  std::replace(key.begin(), key.end(), '-', '_');
  return {.key = key,
          .unit = "s",
          .description = "time with solver status " + name + ": solves × Δt (approach included)",
          .gate = MetricGate::exact,
          .make = [s](const MetricContext& c) { return std::make_unique<TimeInStatus>(s, c.dt); }};
}

std::vector<MetricEntry> make_table() {
  using K = MetricKind;
  using G = MetricGate;
  std::vector<MetricEntry> t = {
      {.key = "steps", .unit = "", .description = "rows of the trace: control steps taken, approach included",
       .kind = K::count, .gate = G::exact,
       .make = with_context<CountRows>(+[](const StepSample&, const MetricContext&) { return true; })},
      {.key = "mean_error_m", .unit = "m",
       .description = "Δr of eq. 31: mean of ‖r − r_d‖ over the rows of [0, T] (rectangle rule)", .gate = G::tolerance,
       .column = "Δr[mm]", .column_scale = 1e3, .column_format = "%8.3f",
       .make = with<MeanOverMain>(+[](const StepSample& s) { return s.err; })},
      {.key = "max_error_m", .unit = "m", .description = "peak ‖r − r_d‖ over [0, T]", .gate = G::tolerance,
       .column = "peak[mm]", .column_scale = 1e3, .column_format = "%9.3f",
       .make = with<MaxOverMain>(+[](const StepSample& s) { return s.err; })},
      {.key = "mean_kinetic_energy", .unit = "J",
       .description = "mean of ½θ̇ᵀHθ̇ over [0, T], H of the scenario (eq. 5) (θ̇: the realised joint velocity of the row, the trace's dq; cmd_dq is the solver's command)",
       .gate = G::tolerance, .column = "mean KE[J]", .column_format = "%10.5f",
       .make = with<MeanOverMain>(+[](const StepSample& s) { return s.ke; })},
      {.key = "mean_kinetic_energy_true", .unit = "J",
       .description = "mean of ½θ̇ᵀM(θ)θ̇ over [0, T], M the model's joint-space inertia",
       .make = with<MeanOverMain>(+[](const StepSample& s) { return s.ke_true; })},
      {.key = "min_limit_margin_rad", .unit = "rad",
       .description = "min over rows and joints of the distance to the nearest position limit", .gate = G::tolerance,
       .column = "margin[deg]", .column_scale = 180.0 / 3.14159265358979323846, .column_format = "%11.2f",
       .make = with_context<MinLimitMargin>()},
      {.key = "position_limit_violations", .unit = "", .description = "rows with some joint beyond its position limit",
       .kind = K::count, .gate = G::exact, .column = "pos viol", .column_format = "%9.0f",
       .make = with_context<CountRows>(+[](const StepSample& s, const MetricContext& c) {
         return ((*s.q - c.limits.lower).cwiseMin(c.limits.upper - *s.q).array() < 0).any();
       })},
      {.key = "velocity_limit_violations", .unit = "",
       .description = "rows with some realised |θ̇ᵢ| beyond its velocity limit", .kind = K::count, .gate = G::exact,
       .column = "vel viol", .column_format = "%9.0f",
       .make = with_context<CountRows>(+[](const StepSample& s, const MetricContext& c) {
         return (s.dq->cwiseAbs().array() > c.limits.velocity.array()).any();
       })},
      {.key = "peak_joint_speed", .unit = "rad/s",
       .description = "peak ‖θ̇‖₂ of the realised θ̇ over the rows of [0, T]",
       .make = with<MaxOverMain>(+[](const StepSample& s) { return s.dq->norm(); })},
      {.key = "peak_joint_speed_ratio", .unit = "",
       .description = "peak over the rows of [0, T] and the joints of |θ̇ᵢ| / θ̇maxᵢ (the velocity limits)",
       .make = with<MaxOverMain>(+[](const StepSample& s) { return s.speed_ratio; })},
      {.key = "peak_joint_acceleration", .unit = "rad/s^2",
       .description = "peak ‖θ̈‖₂ over [0, T], θ̈ = (θ̇ᵢ − θ̇ᵢ₋₁)/Δt between consecutive rows of [0, T] (smoothness)",
       .make = with_context<PeakJointAcceleration>()},
      {.key = "longest_stall_s", .unit = "s",
       .description = "longest time in [0, T] the arm stood still (‖θ̇‖ ≤ 1e-3 rad/s) while its target moved (‖ṙ_d‖ ≥ 1e-3 m/s, "
           "from consecutive rows) within the stretched reach: a solver stuck, not lagging (rows × Δt)",
       .make = with_context<LongestStall>()},
      {.key = "mean_rotation_error_rad", .unit = "rad",
       .description = "mean over [0, T] of the angle between the flange's orientation and the desired one (pose task: the held "
           "start orientation or the trajectory's orientation path R_d(t); position task: the start orientation, "
           "not tracked)",
       .make = with<MeanOverMain>(+[](const StepSample& s) { return s.err_rot; })},
      {.key = "max_rotation_error_rad", .unit = "rad",
       .description = "peak over [0, T] of that angle (see mean_rotation_error_rad)",
       .make = with<MaxOverMain>(+[](const StepSample& s) { return s.err_rot; })},
      {.key = "mean_error_reachable_m", .unit = "m",
       .description = "Δr over the rows of [0, T] whose r_d is within the stretched reach R of the shoulder (see max_beyond_reach_m)",
       .make = with_context<OverReach>(true, OverReach::mean_error)},
      {.key = "mean_error_unreachable_m", .unit = "m",
       .description = "Δr over the rows of [0, T] whose r_d is beyond the reach (null if none)",
       .make = with_context<OverReach>(false, OverReach::mean_error)},
      {.key = "max_error_unreachable_m", .unit = "m",
       .description = "peak ‖r − r_d‖ over the rows of [0, T] whose r_d is beyond the reach",
       .make = with_context<OverReach>(false, OverReach::max_error)},
      {.key = "max_beyond_reach_m", .unit = "m",
       .description = "max over [0, T] of d(r_d) − R where > 0 (d: the distance from r_d to the shoulder, joint 2's anchor, "
           "on its arc about joint 1's axis; R: the largest shoulder-to-flange distance within the ranges of "
           "joints 2..n); null if r_d never leaves the reach",
       .make = with_context<OverReach>(false, OverReach::max_beyond)},
      {.key = "time_unreachable_s", .unit = "s", .description = "time in [0, T] with r_d beyond the reach (rows × Δt)",
       .make = with_context<OverReach>(false, OverReach::time)},
      {.key = "peak_joint_speed_ratio_reachable", .unit = "",
       .description = "peak_joint_speed_ratio over the rows of [0, T] whose r_d is within the reach (the singularity's own "
           "effect, apart from the geometry's beyond it)",
       .make = with_context<OverReach>(true, OverReach::speed_ratio)},
      {.key = "peak_joint_speed_ratio_unreachable", .unit = "",
       .description = "peak_joint_speed_ratio over the rows of [0, T] whose r_d is beyond the reach (null if none)",
       .make = with_context<OverReach>(false, OverReach::speed_ratio)},
      {.key = "solve_time_ns_mean", .unit = "ns",
       .description = "mean wall-clock time of a solve (steady_clock around the call)", .machine_dependent = true,
       .column = "solve[ns]", .column_format = "%10.0f", .make = with_context<SolveTime>(false)},
      {.key = "solve_time_ns_p99", .unit = "ns", .description = "99th percentile of the solve times",
       .machine_dependent = true, .column = "p99[ns]", .column_format = "%10.0f", .make = with_context<SolveTime>(true)},
      {.key = "completed_s", .unit = "s", .description = "t of the last row + Δt (= T unless the run diverged)",
       .make = [](const MetricContext& c) {
         struct Last final : MetricAccumulator {
           double dt, t = NAN;
           explicit Last(double d) : dt(d) {}
           void add(const StepSample& s) override {
             if (s.recorded) t = s.t;
           }
           double value() const override { return std::isnan(t) ? 0.0 : t + dt; }
         };
         return std::make_unique<Last>(c.dt);
       }},
      {.key = "diverged_at_s", .unit = "s",
       .description = "t where the run ended as diverged: the step whose solve failed, or the time of the simulated state that "
           "left the limits (null if it did not diverge; diverged_reason says why)",
       .make = with<DivergenceField>(DivergenceField::at_s)},
      {.key = "diverged_joint", .unit = "",
       .description = "the joint (1..n) whose value ended the run as diverged (null if none, or no one joint)",
       .kind = K::count, .make = with<DivergenceField>(DivergenceField::joint_index)},
      {.key = "diverged_value", .unit = "rad, rad/s or rad/s^2",
       .description = "the value that ended the run as diverged: θᵢ (rad) of a simulated joint beyond its limit, the solver's "
           "output θ̇ᵢ (rad/s; θ̈ᵢ in rad/s^2 at the acceleration level) or the integrated θ̇ᵢ (rad/s); for a run "
           "that ran away, the error ‖r − r_d‖ (m) or |θ̇ᵢ|/θ̇maxᵢ; null if not finite",
       .make = with<DivergenceField>(DivergenceField::crossed_value)},
      {.key = "diverged_limit", .unit = "rad, rad/s or rad/s^2",
       .description = "the bound diverged_value crossed: the joint's position limit (rad; diverged beyond it by more than 0.05 "
           "rad), or ±1e6 for a solver output or an integrated θ̇; for a wrong-sized output, n; runaway (checked "
           "on every row): max(0.5 m, 2 × the error at the first row) for the error after the approach, 10000 "
           "for |θ̇ᵢ|/θ̇maxᵢ",
       .make = with<DivergenceField>(DivergenceField::crossed_limit)},
  };
  for (int i = 0; i < kStatusCount; ++i) t.push_back(time_in(static_cast<Status>(i)));
  struct ServoDef {
    const char* key;
    const char* unit;
    const char* description;
    ServoStat::What what;
  };
  const ServoDef servo[] = {
      {"servo_max_joint_error_rad", "rad", "dynamic mode: max over steps and joints of |θ − θ_cmd| one control period after the command", ServoStat::max_joint},
      {"servo_max_flange_error_m", "m", "dynamic mode: max over steps of ‖FK(θ) − FK(θ_cmd)‖", ServoStat::max_flange},
      {"servo_max_flange_error_t", "s", "dynamic mode: t of the step where servo_max_flange_error_m happened", ServoStat::max_flange_t},
      {"servo_mean_flange_error_m", "m", "dynamic mode: mean over steps of ‖FK(θ) − FK(θ_cmd)‖", ServoStat::mean_flange},
      {"servo_max_force_ratio", "", "dynamic mode: max |servo force| / its force limit (1 = saturated)", ServoStat::max_force}};
  for (const ServoDef& d : servo)
    t.push_back({.key = d.key, .unit = d.unit, .description = d.description, .make = with<ServoStat>(d.what)});
  add_pose_reaching_metrics(t);
  return t;
}


}  // namespace

std::span<const MetricEntry> metric_table() {
  static const std::vector<MetricEntry> table = make_table();
  return table;
}

std::size_t metric_index(const std::string& key) {
  const auto t = metric_table();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i].key == key) return i;
  throw std::out_of_range("unknown metric '" + key + "'");
}

MetricSet::MetricSet(const MetricContext& context) {
  for (const auto& m : metric_table()) accumulators_.push_back(m.make(context));
}

std::vector<double> MetricSet::values() const {
  std::vector<double> v;
  v.reserve(accumulators_.size());
  for (const auto& a : accumulators_) v.push_back(a->value());
  return v;
}

std::string metrics_schema_json() {
  using nlohmann::ordered_json;
  ordered_json statuses = ordered_json::array(), metrics = ordered_json::array();
  for (int i = 0; i < kStatusCount; ++i) statuses.push_back(std::string(to_string(static_cast<Status>(i))));
  for (const MetricEntry& m : metric_table())
    metrics.push_back({{"key", m.key}, {"unit", m.unit}, {"kind", m.kind == MetricKind::count ? "count" : "real"},
                       {"machine_dependent", m.machine_dependent},
                       {"gate", m.gate == MetricGate::tolerance ? "tolerance" : m.gate == MetricGate::exact ? "exact" : "none"},
                       {"description", m.description}});
  const ordered_json doc{
      {"descriptors", {"solver", "scenario", "trajectory", "k", "period_s", "dt", "duration", "status", "diverged_reason"}},
      {"statuses", statuses},
      {"metrics", metrics}};
  return doc.dump(2) + "\n";
}

}  // namespace ikb
