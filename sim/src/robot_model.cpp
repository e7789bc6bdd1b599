#include "ikb/sim/robot_model.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>

#include "ikb/core/error.hpp"

namespace ikb {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

}  // namespace

void RobotModel::Deleter::operator()(mjModel_* m) const { mj_deleteModel(m); }

namespace {
// MuJoCo's default warning handler appends to MUJOCO_LOG.TXT in the working folder: warnings go
// to stderr instead, one line each (installed before the first model is loaded).
void mujoco_warning(const char* msg) { std::fprintf(stderr, "ikbench: MuJoCo warning: %s\n", msg); }
void route_mujoco_warnings() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = mujoco_warning; });
}
}  // namespace

RobotModel::RobotModel(const std::string& mjcf_path) : path_(mjcf_path) {
  route_mujoco_warnings();
  std::array<char, 1024> err{};
  model_.reset(mj_loadXML(mjcf_path.c_str(), nullptr, err.data(), static_cast<int>(err.size())));
  if (!model_) {
    std::string why = err.data();  // MuJoCo's message spans lines: one line here
    std::replace(why.begin(), why.end(), '\n', ' ');
    while (!why.empty() && why.back() == ' ') why.pop_back();
    throw InputError(mjcf_path + ": cannot load MJCF model: " + why);
  }
  check();
}

RobotModel::RobotModel(const std::string& label, const std::string& mjcf_text) : path_(label) {
  route_mujoco_warnings();
  // MuJoCo 2.2.2 reads text through its virtual file system only.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "ikb_generated.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf_text.size())) != 0)
    throw InputError(label + ": cannot hold the generated MJCF in MuJoCo's virtual file system");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf_text.data(), mjcf_text.size());
  std::array<char, 1024> err{};
  model_.reset(mj_loadXML(name, vfs.get(), err.data(), static_cast<int>(err.size())));
  mj_deleteVFS(vfs.get());
  if (!model_) throw InputError(label + ": MuJoCo cannot compile the scene generated from it: " + err.data());
  check();
}

void RobotModel::check() {
  const std::string& mjcf_path = path_;
  const mjModel* m = model_.get();

  const int n = m->njnt;
  if (n < kMinDof || n > kMaxDof || m->nq != n || m->nv != n)
    throw InputError(mjcf_path + ": joints: the model must be a chain of " + std::to_string(kMinDof) + " to " +
                     std::to_string(kMaxDof) + " hinge joints, found " + std::to_string(m->njnt) +
                     " joints with nq = " + std::to_string(m->nq));
  limits_.lower.resize(n);
  limits_.upper.resize(n);
  limits_.velocity.resize(n);
  for (int j = 0; j < n; ++j) {
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    joint_names_.emplace_back(name ? name : "joint" + std::to_string(j));
    if (m->jnt_type[j] != mjJNT_HINGE)
      throw InputError(mjcf_path + ": joint " + joint_names_.back() +
                       ": must be a hinge (limited=\"true\" with a range, or limited=\"false\": unbounded)");
    // an unlimited hinge (a URDF continuous joint) has no position limits: ±inf
    limits_.lower(j) = m->jnt_limited[j] ? m->jnt_range[2 * j] : -INFINITY;
    limits_.upper(j) = m->jnt_limited[j] ? m->jnt_range[2 * j + 1] : INFINITY;
  }

  const int vel = mj_name2id(m, mjOBJ_NUMERIC, "velocity_limit");
  if (vel < 0 || m->numeric_size[vel] != n)
    throw InputError(mjcf_path + ": custom/numeric velocity_limit: required, " +
                     std::to_string(n) + " joint velocity limits in rad/s");
  for (int j = 0; j < n; ++j) {
    limits_.velocity(j) = m->numeric_data[m->numeric_adr[vel] + j];
    if (!(limits_.velocity(j) > 0.0))
      throw InputError(mjcf_path + ": custom/numeric velocity_limit: every entry must be > 0");
  }

  if (const int t = mj_name2id(m, mjOBJ_TEXT, "ikb_massless_links"); t >= 0) {
    std::istringstream names(std::string(m->text_data + m->text_adr[t]));  // NUL-terminated
    for (std::string name; names >> name;) massless_.push_back(name);
  }
  moving_.assign(static_cast<std::size_t>(m->nsite), {});
  for (int s = 0; s < m->nsite; ++s)
    for (int b = m->site_bodyid[s]; b > 0; b = m->body_parentid[b])
      for (int j = 0; j < n; ++j)
        if (m->jnt_bodyid[j] == b) moving_[static_cast<std::size_t>(s)][static_cast<std::size_t>(j)] = true;
  reach_ = compute_arm_reach(m, mj_name2id(m, mjOBJ_SITE, "ee"));
}

std::vector<std::string> RobotModel::site_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < model_->nsite; ++i) {
    const char* n = mj_id2name(model_.get(), mjOBJ_SITE, i);
    if (n) names.emplace_back(n);
  }
  return names;
}

int RobotModel::site_id(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_SITE, name.c_str());
  if (id < 0)
    throw InputError(path_ + ": site '" + name + "' does not exist; sites: " + join(site_names()));
  return id;
}

}  // namespace ikb
