#include "ikb/runner/case_id.hpp"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <vector>

#include "ikb/core/error.hpp"
#include "ikb/core/version.hpp"
#include "ikb/runner/case_record.hpp"
#include "ikb/runner/plugins.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/sim/model_cache.hpp"

namespace ikb {
namespace {

namespace fs = std::filesystem;

// One hash per path for the process (a sweep asks once per case, for the same few files).
template <class F>
std::string cached(const std::string& key, F compute) {
  static std::mutex m;
  static std::map<std::string, std::string> cache;
  {
    std::lock_guard lock(m);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  std::string v = compute();
  std::lock_guard lock(m);
  return cache.emplace(key, std::move(v)).first->second;
}

// The compiled model's bytes, as mj_saveModel writes them.
std::string model_hash(const std::string& path) {
  return cached("model:" + path, [&] {
    const auto model = shared_model(path);
    const int size = mj_sizeModel(model->mj());
    std::vector<char> buf(static_cast<std::size_t>(size));
    mj_saveModel(model->mj(), nullptr, buf.data(), size);
    return hex16(fnv1a64(std::string_view(buf.data(), buf.size())));
  });
}

void line(std::string& out, const char* key, const std::string& v) {
  out += key;
  out += '=';
  out += v;
  out += '\n';
}

void line(std::string& out, const char* key, double v) {
  out += key;
  out += '=';
  append_csv_number(out, v);
  out += '\n';
}

void line(std::string& out, const char* key, const JointVec& v) {
  out += key;
  out += '=';
  for (int i = 0; i < v.size(); ++i) {
    if (i) out += ' ';
    append_csv_number(out, v(i));
  }
  out += '\n';
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string file_hash(const std::string& path) {
  return cached("file:" + path, [&] {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read (for the case id)");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return hex16(fnv1a64(bytes));
  });
}

std::string case_canonical_text(const Scenario& s, const std::string& solver) {
  std::string out;
  line(out, "ikbench", kVersion);
  line(out, "columns", result_columns() + timing_columns());
  line(out, "name", s.name);
  line(out, "model", fs::path(s.model).filename().string() + " " + model_hash(s.model));
  line(out, "urdf", s.urdf.empty() ? std::string() : fs::path(s.urdf).filename().string() + " " + file_hash(s.urdf));
  line(out, "site", s.site);
  line(out, "dof", static_cast<double>(s.dof));
  line(out, "dt", s.dt);
  line(out, "duration", s.duration);
  line(out, "approach.duration", s.approach_duration);
  line(out, "initial_posture", s.initial_posture);
  line(out, "trajectory", s.trajectory_type + ": " + s.trajectory_params.describe());
  line(out, "tracking_gain", s.tracking_gain);
  line(out, "mu_p", s.mu_p);
  line(out, "H", s.h_mode == HMode::mass ? std::string("mass") : std::string("diagonal"));
  line(out, "H.diagonal", s.H_diagonal);
  line(out, "task", s.task == Task::pose ? "pose" : s.task == Task::pose_reaching ? "pose_reaching" : "position");
  if (s.task == Task::pose_reaching) {
    const PoseReachingSettings& p = s.pose_reaching;
    line(out, "pose_reaching.samples", static_cast<double>(p.samples));
    line(out, "pose_reaching.seed", std::to_string(p.seed));
    line(out, "pose_reaching.tolerance", std::string(p.tolerance.per_axis ? "per_axis " : "norm ") +
                                             number_text(p.tolerance.position) + " " + number_text(p.tolerance.orientation));
    line(out, "pose_reaching.time_limit_s", p.time_limit_s);
    line(out, "pose_reaching.max_iterations", static_cast<double>(p.max_iterations));
    line(out, "pose_reaching.seed_posture", std::to_string(static_cast<int>(p.seed_posture)));
    line(out, "pose_reaching.driver", number_text(p.driver.dt) + " " + number_text(p.driver.gain) + " " +
                                          number_text(p.driver.step_cap));
  }
  line(out, "level", s.level == Level::acceleration ? "acceleration" : "velocity");
  const AccelerationSettings& a = s.acceleration;
  line(out, "acceleration.kp", a.kp);
  line(out, "acceleration.kd", a.kd);
  line(out, "acceleration.mu_p", a.mu_p);
  line(out, "acceleration.eta_p", a.eta_p);
  line(out, "acceleration.mu_v", a.mu_v);
  line(out, "acceleration.limit", a.limit);
  line(out, "mode", s.mode == Mode::dynamic ? "dynamic" : "kinematic");
  line(out, "dynamic.noise_std", s.dynamic.noise_std);
  line(out, "dynamic.delay_steps", static_cast<double>(s.dynamic.delay_steps));
  if (s.dynamic.stiffness_scale != 1)  // absent at its default: earlier case ids stay valid
    line(out, "dynamic.stiffness_scale", s.dynamic.stiffness_scale);
  line(out, "dynamic.substeps", static_cast<double>(s.dynamic.substeps));
  line(out, "seed", std::to_string(s.seed));
  const PositionSolverEntry* position = find_position_solver(solver);
  const std::string section = position ? position->section_name() : solver_entry(solver).section_name();
  line(out, "solver", solver);
  if (const std::string origin = plugin_origin(solver); !origin.empty()) line(out, "solver.plugin", origin);
  line(out, ("solver_params." + section).c_str(), s.params_for(section).describe());
  return out;
}

std::string case_id(const Scenario& s, const std::string& solver) {
  return hex16(fnv1a64(case_canonical_text(s, solver)));
}

}  // namespace ikb
