#pragma once
// The metrics table (docs/design.md "Seams: a metric"): every number a run's summary holds —
// key, unit, description, how it is computed — is one entry of metric_table() in
// src/metrics.cpp. The entry drives summary.json, the sweep CSV columns (sweep.csv, or
// sweep_timing.csv for machine-dependent ones), the table `ikbench run` prints, the accuracy
// gate's choice of fields and `ikbench schema` (the JSON the Python scripts read). Adding a
// metric = one entry there (plus its test).
//
// Metrics are streaming: the control loop hands every step to a MetricSet (accumulators made at
// set-up, storage reserved for the run's steps), so no trace needs to be kept for them.
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ikb/core/arm_reach.hpp"
#include "ikb/core/bounds.hpp"
#include "ikb/core/types.hpp"

namespace ikb {

// Dynamic mode: how closely the servos followed the command of the previous control step
// (`tracked` false at the first step, which has no previous command), and how hard they pushed.
struct ServoSample {
  bool tracked = false;
  double joint_error = 0;   // max over joints of |θ − θ_cmd|, rad
  double flange_error = 0;  // ‖FK(θ) − FK(θ_cmd)‖, m
  double force_ratio = 0;   // max over this step's substeps and actuators of |force| / limit
};

// A run has run away, and ends as diverged, when after the approach its error exceeds
// max(kRunawayError, 2 × its error at the first row), or when some |θ̇ᵢ| exceeds kRunawaySpeedRatio
// times joint i's velocity limit: no tracking solver comes near either (pinv, unbounded, peaks at
// a few thousand times the limit at a singularity).
inline constexpr double kRunawayError = 0.5;          // m
inline constexpr double kRunawaySpeedRatio = 1e4;  // |θ̇ᵢ| / θ̇maxᵢ

// Why a run ended as diverged, carried by the sample of the step where it did (the diverged_*
// metrics and Summary::diverged_reason). `joint` is 0-based, -1 when no single joint is to blame.
struct Divergence {
  enum class Cause {
    solver_status,    // the solver itself returned Status::diverged
    output_size,      // the solver returned `value` numbers instead of `limit` (n)
    output_value,     // the solver's output for `joint` is `value`: non-finite or beyond ±`limit`
    joint_velocity,   // acceleration level: the integrated θ̇ of `joint` is non-finite or beyond ±`limit`
    joint_position,   // dynamic mode: θ of `joint` is `value`, non-finite or beyond its position limit `limit`
    runaway_error,    // after the approach, ‖r − r_d‖ = `value` m is beyond `limit` (kRunawayError or 2 e_start)
    runaway_speed,    // |θ̇ of `joint`| is `value` times its velocity limit, beyond `limit` (kRunawaySpeedRatio)
  };
  Cause cause = Cause::solver_status;
  double t = 0;       // s: the step whose solve failed, or the time of the state that is tested
  int joint = -1;
  double value = std::numeric_limits<double>::quiet_NaN();
  double limit = std::numeric_limits<double>::quiet_NaN();
  double margin = 0;  // joint_position: how far beyond `limit` counts as diverged, rad
};

// One query of a pose-reaching run (task: pose_reaching) as the metrics see it: handed to the
// metric set as a StepSample with `recorded` false, so that no tracking metric counts it.
struct QuerySample {
  bool solved = false;   // checked by the runner: FK within the tolerance, θ finite and within the limits
  bool claimed = false;  // the solver said it converged
  double time_s = 0;     // wall time of the query
  int iterations = 0, restarts = 0;
  double position_error = 0;     // ‖Δp‖ at the returned θ, m
  double orientation_error = 0;  // rotation angle at the returned θ, rad
};

// One control step as the metrics see it.
struct StepSample {
  double t = 0;             // s; < 0 during the approach
  bool recorded = true;     // false only for a step whose solve diverged (no trace row)
  Status status = Status::ok;
  double solve_ns = 0;      // wall-clock time of the solve
  const JointVec* q = nullptr;   // θ the solver saw (kinematic) or the measured θ (dynamic)
  const JointVec* dq = nullptr;  // θ̇ of the row (see TraceRow)
  const Eigen::Vector3d* xd = nullptr;  // r_d, the desired flange position
  double err = 0;           // ‖r − r_d‖, m
  double ke = 0;            // ½θ̇ᵀHθ̇ with the scenario's H
  double ke_true = 0;       // ½θ̇ᵀM(θ)θ̇
  double err_rot = 0;       // orientation error angle, rad
  const ServoSample* servo = nullptr;  // dynamic mode only
  const Divergence* divergence = nullptr;  // the step that ended the run as diverged only
  const QuerySample* query = nullptr;      // a pose-reaching query (then recorded = false)
  // Derived once per row where the sample is built, for every metric that needs them:
  // how far r_d lies beyond the arm's reach (> 0: unreachable; ArmReach::beyond; 0 for a model
  // without a reach), and the speed ratio maxᵢ |θ̇ᵢ| / θ̇maxᵢ of dq (the velocity limits).
  double beyond = 0;
  double speed_ratio = 0;
};

struct MetricContext {
  const JointLimits& limits;
  double dt;
  long long steps;          // control steps the run will take at most (for reserving)
  // The arm's reach (core/arm_reach.hpp): r_d is reachable if reach.beyond(r_d) ≤ 0. Invalid
  // (nothing counts as unreachable) for a model without one.
  ArmReach reach;
  long long queries = 0;    // queries of a pose-reaching run (0 otherwise; for reserving)
};

class MetricAccumulator {
 public:
  virtual ~MetricAccumulator() = default;
  virtual void add(const StepSample& s) = 0;
  virtual double value() const = 0;  // NaN when undefined (written as null)
};

enum class MetricKind { real, count };
// Which runs a metric describes: the tracking runs (a trajectory) or pose reaching. The printed
// table shows the columns of the runs' scope; summary.json and the CSVs hold every metric.
enum class MetricScope { tracking, pose_reaching };
// How the accuracy gate (scripts/accuracy_gate.py) compares a metric with its golden value.
enum class MetricGate { tolerance, exact, none };

struct MetricEntry {
  std::string key;          // summary.json key and CSV column
  std::string unit;         // "m", "J", "rad", "ns", "" for counts
  std::string description;  // what it is and how it is computed, with the paper's equation
  MetricKind kind = MetricKind::real;
  bool machine_dependent = false;  // wall-clock: not in sweep.csv (sweep_timing.csv instead)
  MetricGate gate = MetricGate::none;
  // Column of the printed comparison table: header ("" = not printed), scale, printf format.
  // ({}: the table leaves them out, without -Wmissing-field-initializers, for a metric not printed)
  std::string column{};
  double column_scale = 1;
  std::string column_format{};
  std::function<std::unique_ptr<MetricAccumulator>(const MetricContext&)> make;
  MetricScope scope = MetricScope::tracking;
};

std::span<const MetricEntry> metric_table();
// Index of a metric in the table; throws std::out_of_range for an unknown key.
std::size_t metric_index(const std::string& key);

// Every metric of the table for one run.
class MetricSet {
 public:
  explicit MetricSet(const MetricContext& context);
  void add(const StepSample& s) {
    for (auto& a : accumulators_) a->add(s);
  }
  std::vector<double> values() const;

 private:
  std::vector<std::unique_ptr<MetricAccumulator>> accumulators_;
};

// The schema as JSON: the run descriptors, the statuses and every metric entry.
std::string metrics_schema_json();

}  // namespace ikb
