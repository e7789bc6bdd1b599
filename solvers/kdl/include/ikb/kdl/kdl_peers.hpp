#pragma once
// The KDL peers: Orocos KDL's velocity IK solvers, run through the same ikb::Solver interface as
// ours so that the benchmark compares them step for step. They are the counter-example of
// docs/design.md ("The solvers"): KDL computes its own Jacobian inside CartToJnt, from the chain built from the URDF
// (kdl_parser), so these solvers read p.theta and p.rdot and ignore p.J (and ξ±).
//
//   kdl-pinv  KDL::ChainIkSolverVel_pinv: truncated-SVD pseudo-inverse of the 6 × 7 Jacobian.
//   kdl-wdls  KDL::ChainIkSolverVel_wdls, setLambda(lambda): weighted damped least squares.
//   kdl-nso   KDL::ChainIkSolverVel_pinv_nso, alpha = nso_alpha: pseudo-inverse plus a null-space
//             descent of g(θ) = ½ Σ wᵢ(θᵢ − θ*ᵢ)² (KDL's built-in cost).
//
// Task convention. p.rdot has m = 3 (tip velocity v) or m = 6 (v then ω), world frame. KDL's
// Jacobian (ChainJntToJacSolver) maps θ̇ to the Twist (vel, rot) of the tip *with reference point
// at the tip origin*, expressed in the chain's base frame; the LWR's base_link is the world frame
// (models/kuka_lwr), so this is exactly MuJoCo's mj_jacSite (jacp; jacr) at the `ee` site
// (tests/kdl_peers_test.cpp checks it to 1e-8).
//   m = 6: all three get the twist (v, ω).
//   m = 3: kdl-wdls gets task weights diag(1,1,1,0,0,0) (setWeightTS), so only v is tracked, the
//          same task as our solvers. kdl-pinv and kdl-nso cannot weight the task: they get the
//          twist (v, ω = 0), i.e. they also HOLD THE ORIENTATION of the flange — a different,
//          harder 6-D task, with one redundant degree of freedom left instead of four. Compare
//          their position error with that in mind.
//
// Fixed choices (not in KdlParams, KDL's defaults): singular-value threshold eps = 1e-5 and
// maxiter = 150 for the SVD. Note that KDL's wdls damps only singular values below eps (with
// λ scaled by √(1 − (σ₆/eps)²)); above it, it is an undamped weighted pseudo-inverse.
// kdl-nso: θ* = the middle of each joint's URDF range (0 for the LWR), wᵢ = 1/(rangeᵢ)², i.e. the
// cost is the squared distance from mid-range in units of the range (joint-limit avoidance); KDL's
// step is invariant to a common scale of w, so only the ratios matter (≈ 2 : 1 for the ±170° vs
// ±120° joints). Joints without limits get wᵢ = 0.
//
// Status: E_NOERROR → ok; E_CONVERGE_PINV_SINGULAR (more near-zero singular values than the
// redundancy allows: a singular posture) and E_SVD_FAILED → degraded; any other KDL error →
// degraded with θ̇ = 0. For kdl-wdls at m = 3 the three weighted-out rows are expected zero
// singular values, so it is ok unless more than 7 − 3 singular values are below eps. Non-finite
// θ̇ → diverged with θ̇ = 0. They ignore ξ±: same clamping at the position limits as dls.
//
// All KDL objects (chain, JntArrays, Twist, solver, wdls task weights) are built in the
// constructor; our solve() allocates nothing. KDL itself: measured with a malloc interposer
// (every malloc/calloc/realloc, Eigen's included, KDL 1.5.1 Debian 12), CartToJnt of kdl-pinv and
// kdl-wdls makes 0 heap allocations per call, kdl-nso's makes 10 (its Eigen product chains
// V * Sinv.asDiagonal() * Uᵀ * ... on dynamic matrices create temporaries, inside KDL). Note that
// counting operator new alone misses these: Eigen allocates with std::malloc.
//
// Set-up errors (URDF missing or unreadable, base or tip not a link, chain not 2..12 joints)
// throw ikb::InputError naming the file, the field and the valid choices.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include "ikb/solvers/solver.hpp"
#include "ikb/solvers/solver_entry.hpp"

namespace KDL {
class ChainIkSolverVel;
class ChainIkSolverVel_pinv;
class ChainIkSolverVel_wdls;
class ChainIkSolverVel_pinv_nso;
}  // namespace KDL

namespace ikb {

// Parameters of kdl-pinv, kdl-wdls, kdl-nso (the `solver_params.kdl` section, shared by the three).
struct KdlParams {
  std::string urdf;           // URDF file (the scenario's `urdf:`, resolved against the scenario file)
  std::string base = "base_link";
  std::string tip = "flange";
  double lambda = 0.02;       // kdl-wdls damping
  double nso_alpha = 0.25;    // kdl-nso null-space gain
  std::array<double, 3> tip_offset{0, 0, 0};  // the point KDL tracks, in the tip link's frame (m)
};

// The `kdl` section's parameters, shared by every KDL entry (velocity and position).
std::vector<ParamSpec> kdl_params();
// KdlParams from the section's checked values and the robot's facts; InputError without a URDF.
KdlParams kdl_params_of(const ParamSet& ps, const SolverContext& ctx);
// ParamError (tip) when the chain's joint count is not the model's (ctx.dof; 0 = unknown).
void check_chain_dof(const KdlParams& p, int chain_dof, const SolverContext& ctx);

// The KDL peers' catalog entries (kdl-pinv, kdl-wdls, kdl-nso), in that order.
std::span<const SolverEntry* const> kdl_solvers();

// The chain base → tip of the URDF, checked to have kMinDof..kMaxDof joints. Throws InputError.
KDL::Chain kdl_chain_from_urdf(const KdlParams& params);

// Joint limits of the chain's joints, in chain order, from the URDF (±inf where none).
struct KdlJointLimits {
  JointVec lower, upper;
};
KdlJointLimits kdl_joint_limits(const KdlParams& params, const KDL::Chain& chain);

// Common part: the chain, the preallocated JntArrays and Twist, the status mapping.
class KdlPeer : public Solver {
 public:
  explicit KdlPeer(const KdlParams& params);
  ~KdlPeer() override;
  KdlPeer(const KdlPeer&) = delete;
  KdlPeer& operator=(const KdlPeer&) = delete;
  const KDL::Chain& chain() const { return *chain_; }
  int dof() const { return n_; }

 protected:
  // Copies p.theta into q_ and p.rdot into twist_ (ω = 0 when m = 3).
  void load(const Problem& p);
  // Maps CartToJnt's return code to a Status and copies qdot_ into qdot (see the header).
  StepResult finish(int code, JointVec& qdot);

  KdlParams params_;
  std::unique_ptr<KDL::Chain> chain_;  // the KDL solvers keep a reference: it must not move
  int n_;                              // joints of the chain
  KDL::JntArray q_, qdot_;
  KDL::Twist twist_;
};

class KdlPinv final : public KdlPeer {
 public:
  explicit KdlPinv(const KdlParams& params);
  ~KdlPinv() override;
  std::string_view name() const override { return "kdl-pinv"; }
  StepResult solve(const Problem& p, JointVec& qdot) override;

 private:
  std::unique_ptr<KDL::ChainIkSolverVel_pinv> ik_;
};

class KdlWdls final : public KdlPeer {
 public:
  explicit KdlWdls(const KdlParams& params);
  ~KdlWdls() override;
  std::string_view name() const override { return "kdl-wdls"; }
  StepResult solve(const Problem& p, JointVec& qdot) override;

 private:
  std::unique_ptr<KDL::ChainIkSolverVel_wdls> ik_;
  Eigen::MatrixXd weight_ts_;  // 6 × 6 task weights diag(1 (i < m), 0 (i ≥ m)), allocated once
  int task_dim_ = 6;           // the m weight_ts_ was last set for
};

class KdlNso final : public KdlPeer {
 public:
  explicit KdlNso(const KdlParams& params);
  ~KdlNso() override;
  std::string_view name() const override { return "kdl-nso"; }
  StepResult solve(const Problem& p, JointVec& qdot) override;
  // θ* and w of the null-space cost (see the header comment).
  const JointVec& optimal_positions() const { return opt_; }
  const JointVec& weights() const { return w_; }

 private:
  std::unique_ptr<KDL::ChainIkSolverVel_pinv_nso> ik_;
  JointVec opt_, w_;
};

}  // namespace ikb
