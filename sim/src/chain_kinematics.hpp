#pragma once
// The part of MuJoCo's mj_kinematics the control loop reads, for a chain (tree) of hinge joints
// (issue 14: mj_kinematics also places every inertial frame and geom, which the loop never reads;
// it was most of a control step). MuJoCo composes quaternions and converts each to a matrix;
// here the frames are composed as rotation matrices: each body's fixed rotation relative to its
// parent is converted once, at construction (a quarter turn, as URDF's rpy = ±π/2 gives, within
// 1e-12 of a signed permutation of the axes is kept as that permutation: the product is then a
// reordering of columns), and a hinge about z (every robot of models/) turns two columns. Same
// quantities as MuJoCo 2.2.2's mj_kinematics, equal to rounding (tests/sim_test.cpp: ≤ 1e-12 on
// every robot and on a model with off-centre, tilted and two-per-body hinges).
#include <mujoco/mujoco.h>

#include <vector>

namespace ikb::sim {

// True when every joint is a hinge and no body is a mocap body: ChainKinematics applies.
bool chain_kinematics_applies(const mjModel* m);

class ChainKinematics {
 public:
  explicit ChainKinematics(const mjModel* m);  // allocates; once per RobotData
  // From d->qpos: body frames (xpos, xmat), joint axes and anchors (xaxis, xanchor) and site
  // frames (site_xpos, site_xmat). Not computed: xquat, xipos, ximat, geom_xpos, geom_xmat.
  // m must be the model given to the constructor (or a copy of it). No allocation.
  void operator()(const mjModel* m, mjData* d) const;
  // ½θ̇ᵀM(θ)θ̇ for θ̇ = qvel (nv values) at the frames operator() last wrote into d: Σ over bodies
  // of ½(m‖v_c‖² + ωᵀIω) plus ½Σ armature·θ̇², from each body's ω and origin velocity propagated
  // down the tree (ωᵢ = ω_p + Σ θ̇ⱼaⱼ, vᵢ = v_p + ω_p × (xᵢ − x_p) + Σ θ̇ⱼ aⱼ × (xᵢ − oⱼ)). The same
  // quadratic form as MuJoCo's mj_crb (which adds the armature to M's diagonal) without M: no
  // mj_kinematics, mj_comPos or mj_crb (issue 11). No allocation.
  double kinetic_energy(const mjData* d, const double* qvel);

 private:
  struct Joint {
    int id, qadr, dofadr;
    double armature;
    double axis[3], pos[3];  // local axis and anchor
    bool z_axis;             // axis = (0, 0, 1): the rotation turns the first two columns
    bool centred;            // anchor at the body origin
  };
  struct Body {
    int parent, first_joint, joints;
    double pos[3], R[9];  // fixed offset and rotation relative to the parent (R row-major)
    // R as a signed permutation (column j of R = sign[j]·e_perm[j]) when it is one
    bool permutation;
    int perm[3];
    double sign[3];
  };
  struct Inertial {  // from MuJoCo's body_mass, body_ipos, body_inertia and body_iquat
    double mass, pos[3];
    double I[9];  // inertia about the centre of mass in the body frame, iR diag(I) iRᵀ
  };
  struct Site {
    int body;
    double pos[3], R[9];
  };
  std::vector<Body> bodies_;  // bodies 1 .. nbody − 1
  std::vector<Joint> joints_;
  std::vector<Site> sites_;
  std::vector<Inertial> inertials_;  // bodies 1 .. nbody − 1
  std::vector<double> velocity_;     // 6 per body (ω, then v of the origin): kinetic_energy's scratch
};

}  // namespace ikb::sim
