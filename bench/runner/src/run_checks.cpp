#include "ikb/runner/run_checks.hpp"

#include <cmath>
#include <cstdio>
#include <mutex>
#include <set>

#include "ikb/core/error.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/step_builder.hpp"
#include "ikb/sim/robot_data.hpp"
#include "run_common.hpp"

namespace ikb {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

std::size_t bytes_per_step() { return sizeof(TraceRow) + sizeof(std::int64_t) + 430; }

bool is_plain_name(const std::string& name) {
  if (name.empty() || name.size() > 200 || name[0] == '.') return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) return false;
  return true;
}

void check_run_size(const Scenario& sc) {
  const std::string at = sc.file + ": ";
  const StepCounts n = step_counts(sc);
  if (n.main < 1)
    throw InputError(at + "duration: " + num(sc.duration) + " s is less than half a control step (dt = " +
                     num(sc.dt) + " s): the run would have no step after t = 0; give duration >= dt");
  const double steps = (sc.approach_duration + sc.duration) / sc.dt;
  if (!(steps <= static_cast<double>(kMaxSteps)))
    throw InputError(at + "duration: (approach.duration + duration) / dt = " + num(steps) +
                     " control steps, more than " + num(static_cast<double>(kMaxSteps)) +
                     "; shorten duration or approach.duration, or raise dt");
  const double mb = steps * static_cast<double>(bytes_per_step()) / 1e6;
  if (mb > sc.max_trace_mb)
    throw InputError(at + "max_trace_mb: the trace of " + num(steps) + " steps needs about " + num(mb) +
                     " MB in memory, more than max_trace_mb = " + num(sc.max_trace_mb) +
                     " MB; raise max_trace_mb, shorten duration or raise dt");
}

int outside_limits(const JointVec& posture, const JointLimits& lim, std::string& why) {
  for (int j = 0; j < posture.size(); ++j) {
    const double q = posture(j);
    if (q >= lim.lower(j) - kStartTolerance && q <= lim.upper(j) + kStartTolerance) continue;
    why = num(q) + " rad (" + num(q * 180 / M_PI) + " deg) is outside joint " + std::to_string(j + 1) +
          "'s limits: allowed [" + num(lim.lower(j)) + ", " + num(lim.upper(j)) + "] rad (" +
          num(lim.lower(j) * 180 / M_PI) + " to " + num(lim.upper(j) * 180 / M_PI) +
          " deg); the start must be within the limits";
    return j;
  }
  return -1;
}

bool joint_excursion(const JointVec& theta, const JointLimits& lim, double t, Divergence& d) {
  for (int j = 0; j < theta.size(); ++j) {
    const double q = theta(j);
    const bool below = q < lim.lower(j) - kDivergedJointExcess, above = q > lim.upper(j) + kDivergedJointExcess;
    if (std::isfinite(q) && !below && !above) continue;
    d.cause = Divergence::Cause::joint_position;
    d.t = t;
    d.joint = j;
    d.value = q;
    d.limit = below ? lim.lower(j) : above ? lim.upper(j) : NAN;
    d.margin = kDivergedJointExcess;
    return true;
  }
  return false;
}

std::string describe(const Divergence& d) {
  using C = Divergence::Cause;
  const std::string at = " at t = " + num(d.t) + " s";
  const std::string joint = "joint " + std::to_string(d.joint + 1);
  switch (d.cause) {
    case C::solver_status: return "the solver returned status diverged" + at;
    case C::output_size:
      return "the solver returned " + num(d.value) + " values for " + num(d.limit) + " joints" + at;
    case C::output_value:
      return "the solver's output for " + joint + " is " + num(d.value) + at +
             (std::isfinite(d.value) ? ", beyond ±" + num(d.limit) : std::string(", not finite"));
    case C::joint_velocity:
      return "the integrated velocity of " + joint + " is " + num(d.value) + " rad/s" + at +
             (std::isfinite(d.value) ? ", beyond ±" + num(d.limit) + " rad/s" : std::string(", not finite"));
    case C::runaway_error:
      return "runaway: the error ‖r − r_d‖ reached " + num(d.value) + " m" + at + ", beyond " + num(d.limit) +
             " m (the larger of " + num(kRunawayError) + " m and twice the error at the start)";
    case C::runaway_speed:
      return "runaway: " + joint + " moved at " + num(d.value) + " times its velocity limit" + at + ", beyond " +
             num(d.limit) + " times";
    case C::joint_position:
      if (!std::isfinite(d.value)) return joint + " at " + num(d.value) + " rad" + at + ": the simulated state is not finite";
      return joint + " at " + num(d.value) + " rad" + at + ", beyond its " + (d.value < d.limit ? "lower" : "upper") +
             " limit " + num(d.limit) + " rad by more than " + num(d.margin) + " rad";
  }
  return "diverged" + at;
}

namespace {
// A start farther than this from r_d(0) (m) is warned about: the approach then sweeps the arm
// across its workspace, and the zero posture (the default) is seldom near a path.
constexpr double kFarStart = 0.25;

}  // namespace

// Once per scenario file: the flange at initial_posture lies more than kFarStart from r_d(0).
void warn_far_start(const Scenario& s, const RobotModel& model) {
  RobotData data(model);
  data.set_positions(s.initial_posture);
  Eigen::Vector3d p, v, a;
  s.trajectory->at(0.0, p, v, a);
  const double d = (data.site_position(model.site_id(s.site)) - p).norm();
  if (!(d > kFarStart)) return;
  static std::mutex m;
  static std::set<std::string> warned;
  std::lock_guard lock(m);
  if (!warned.insert(s.file).second) return;
  std::fprintf(stderr, "ikbench: warning: %s: the flange at initial_posture%s is %.3g m from the path's start r_d(0) "
               "(more than %g m): the %g s approach crosses it; give an initial_posture near the path\n",
               s.file.c_str(), s.initial_posture.isZero() ? " (0, the default)" : "", d, kFarStart, s.approach_duration);
}

}  // namespace ikb
