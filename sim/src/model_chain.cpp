#include "ikb/sim/model_chain.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <vector>

#include "ikb/core/error.hpp"

namespace ikb::sim {
namespace {

Frame frame_of(const mjtNum* pos, const mjtNum* quat) {
  Frame f;
  f.R = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  f.p = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return f;
}

}  // namespace

SerialChain model_chain(const RobotModel& model, int site) {
  const mjModel* m = model.mj();
  std::vector<int> bodies;  // the site's body up to (not including) the world
  for (int b = m->site_bodyid[site]; b > 0; b = m->body_parentid[b]) bodies.push_back(b);
  SerialChain chain;
  Frame pending;  // fixed transform since the last joint
  int next_qpos = 0;
  for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) {
    const int b = *it;
    pending = pending * frame_of(m->body_pos + 3 * b, m->body_quat + 4 * b);
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      if (m->jnt_type[j] != mjJNT_HINGE || m->jnt_qposadr[j] != next_qpos)
        throw InputError(model.path() + ": pose reaching needs the joints in order along the path from the world "
                                        "to the site, hinges only");
      Frame anchor;
      anchor.p = Eigen::Vector3d(m->jnt_pos[3 * j], m->jnt_pos[3 * j + 1], m->jnt_pos[3 * j + 2]);
      chain.add_joint(pending * anchor,
                      Eigen::Vector3d(m->jnt_axis[3 * j], m->jnt_axis[3 * j + 1], m->jnt_axis[3 * j + 2]),
                      m->qpos0[m->jnt_qposadr[j]]);
      pending = Frame{Eigen::Matrix3d::Identity(), -anchor.p};
      ++next_qpos;
    }
  }
  if (next_qpos != model.dof())
    throw InputError(model.path() + ": pose reaching needs every joint on the path from the world to the site; " +
                     std::to_string(model.dof() - next_qpos) + " of " + std::to_string(model.dof()) + " are not");
  chain.set_tip(pending * frame_of(m->site_pos + 3 * site, m->site_quat + 4 * site));
  return chain;
}

}  // namespace ikb::sim
