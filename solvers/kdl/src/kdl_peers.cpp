#include "ikb/kdl/kdl_peers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>

#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainiksolvervel_pinv_nso.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include "ikb/core/error.hpp"

namespace ikb {
namespace {

// KDL's defaults for the velocity solvers (see the header).
constexpr double kEps = 1e-5;
constexpr int kMaxIter = 150;

urdf::ModelInterfaceSharedPtr read_urdf(const KdlParams& params) {
  if (params.urdf.empty())
    throw InputError("kdl.urdf: no URDF given; the scenario needs a `urdf:` key for the KDL peers");
  if (!std::filesystem::is_regular_file(params.urdf))
    throw InputError("kdl.urdf: file '" + params.urdf + "' not found");
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(params.urdf);
  if (!model) throw InputError("kdl.urdf: '" + params.urdf + "' is not a valid URDF (urdfdom could not parse it)");
  return model;
}

std::string link_names(const urdf::ModelInterface& model) {
  std::string out;
  for (const auto& [name, link] : model.links_) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

KDL::Chain chain_of(const KdlParams& params, const urdf::ModelInterface& model) {
  KDL::Tree tree;
  if (!kdl_parser::treeFromUrdfModel(model, tree))
    throw InputError("kdl.urdf: kdl_parser could not build a KDL tree from '" + params.urdf + "'");
  const auto& segments = tree.getSegments();
  // kdl_parser makes one segment per URDF link, named after it.
  if (segments.find(params.base) == segments.end())
    throw InputError("kdl.base: link '" + params.base + "' not in " + params.urdf + "; links: " + link_names(model));
  if (segments.find(params.tip) == segments.end())
    throw InputError("kdl.tip: link '" + params.tip + "' not in " + params.urdf + "; links: " + link_names(model));
  KDL::Chain chain;
  if (!tree.getChain(params.base, params.tip, chain))
    throw InputError("kdl.tip: no chain from '" + params.base + "' to '" + params.tip + "' in " + params.urdf);
  if (chain.getNrOfJoints() < static_cast<unsigned>(kMinDof) || chain.getNrOfJoints() > static_cast<unsigned>(kMaxDof))
    throw InputError("kdl.tip: the chain '" + params.base + "' -> '" + params.tip + "' in " + params.urdf + " has " +
                     std::to_string(chain.getNrOfJoints()) + " joints; the KDL peers need " +
                     std::to_string(kMinDof) + " to " + std::to_string(kMaxDof));
  const auto& o = params.tip_offset;
  if (o[0] != 0 || o[1] != 0 || o[2] != 0)  // the flange beyond the tip link's origin
    chain.addSegment(KDL::Segment("tip_offset", KDL::Joint(KDL::Joint::Fixed), KDL::Frame(KDL::Vector(o[0], o[1], o[2]))));
  return chain;
}

KdlJointLimits limits_of(const urdf::ModelInterface& model, const KDL::Chain& chain) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(chain.getNrOfJoints());
  KdlJointLimits lim{JointVec::Constant(n, -inf), JointVec::Constant(n, inf)};
  int i = 0;
  for (const auto& seg : chain.segments) {
    const KDL::Joint& jt = seg.getJoint();
    if (jt.getType() == KDL::Joint::Fixed) continue;
    const auto uj = model.getJoint(jt.getName());
    if (uj && uj->limits && uj->type != urdf::Joint::CONTINUOUS) {
      lim.lower(i) = uj->limits->lower;
      lim.upper(i) = uj->limits->upper;
    }
    ++i;
  }
  return lim;
}

}  // namespace

KDL::Chain kdl_chain_from_urdf(const KdlParams& params) {
  const auto model = read_urdf(params);
  return chain_of(params, *model);
}

KdlJointLimits kdl_joint_limits(const KdlParams& params, const KDL::Chain& chain) {
  const auto model = read_urdf(params);
  return limits_of(*model, chain);
}

// KDL 1.5.1's wdls and pinv_nso index 6 x n blocks and abort on n < 6 (an Eigen assertion:
// orocos_kinematics_dynamics issue 77): refuse such chains with an error instead.
namespace {
void require_six_joints(const char* solver, int n) {
  if (n < 6)
    throw ParamError("tip", std::string(solver) + " needs a chain of at least 6 joints (KDL's solver aborts on fewer), this one has " +
                                std::to_string(n) + "; kdl-pinv and the in-house solvers take any n");
}
}  // namespace

// ---------------------------------------------------------------------------------------------

KdlPeer::KdlPeer(const KdlParams& params)
    : params_(params),
      chain_(std::make_unique<KDL::Chain>(kdl_chain_from_urdf(params))),
      n_(static_cast<int>(chain_->getNrOfJoints())),
      q_(chain_->getNrOfJoints()),
      qdot_(chain_->getNrOfJoints()) {}

KdlPeer::~KdlPeer() = default;

void KdlPeer::load(const Problem& p) {
  for (int i = 0; i < n_; ++i) q_(static_cast<unsigned>(i)) = p.theta(i);
  // Twist rows: vel(0..2) then rot(3..5), as p.rdot; rows ≥ m are 0 (held).
  const int m = static_cast<int>(p.rdot.size());
  for (int i = 0; i < 6; ++i) twist_(i) = i < m ? p.rdot(i) : 0.0;
}

StepResult KdlPeer::finish(int code, JointVec& qdot) {
  qdot.resize(n_);
  for (int i = 0; i < n_; ++i) qdot(i) = qdot_(static_cast<unsigned>(i));
  Status status;
  switch (code) {
    case KDL::SolverI::E_NOERROR: status = Status::ok; break;
    case KDL::ChainIkSolverVel_pinv::E_CONVERGE_PINV_SINGULAR:  // == wdls's, +100
    case KDL::SolverI::E_DEGRADED:
    case KDL::SolverI::E_SVD_FAILED: status = Status::degraded; break;  // KDL zeroes θ̇ on SVD failure
    default:
      qdot.setZero();
      status = Status::degraded;
      break;
  }
  if (!qdot.allFinite()) {
    qdot.setZero();
    return {Status::diverged, 1};
  }
  return {status, 1};
}

// ---------------------------------------------------------------------------------------------

KdlPinv::KdlPinv(const KdlParams& params)
    : KdlPeer(params), ik_(std::make_unique<KDL::ChainIkSolverVel_pinv>(*chain_, kEps, kMaxIter)) {}
KdlPinv::~KdlPinv() = default;

StepResult KdlPinv::solve(const Problem& p, JointVec& qdot) {
  load(p);  // m = 3: (v, ω = 0), the orientation is held
  return finish(ik_->CartToJnt(q_, twist_, qdot_), qdot);
}

// ---------------------------------------------------------------------------------------------

KdlWdls::KdlWdls(const KdlParams& params)
    : KdlPeer(params),
      ik_(std::make_unique<KDL::ChainIkSolverVel_wdls>(*chain_, kEps, kMaxIter)),
      weight_ts_(Eigen::MatrixXd::Identity(6, 6)) {
  require_six_joints("kdl-wdls", n_);
  ik_->setLambda(params.lambda);
  ik_->setWeightTS(weight_ts_);
}
KdlWdls::~KdlWdls() = default;

StepResult KdlWdls::solve(const Problem& p, JointVec& qdot) {
  const int m = static_cast<int>(p.rdot.size());
  if (m != task_dim_) {  // diag(1 for the m task rows, 0 for the others); copied, no allocation
    weight_ts_.setZero();
    for (int i = 0; i < m && i < 6; ++i) weight_ts_(i, i) = 1.0;
    ik_->setWeightTS(weight_ts_);
    task_dim_ = m;
  }
  load(p);
  int code = ik_->CartToJnt(q_, twist_, qdot_);
  // With 6 − m weighted-out rows, n − m zero singular values are expected, not a singularity.
  if (code == KDL::ChainIkSolverVel_wdls::E_CONVERGE_PINV_SINGULAR &&
      ik_->getNrZeroSigmas() <= static_cast<unsigned>(std::max(n_ - m, 0)))
    code = KDL::SolverI::E_NOERROR;
  return finish(code, qdot);
}

// ---------------------------------------------------------------------------------------------

KdlNso::KdlNso(const KdlParams& params) : KdlPeer(params) {
  require_six_joints("kdl-nso", n_);
  const KdlJointLimits lim = kdl_joint_limits(params, *chain_);
  KDL::JntArray opt(chain_->getNrOfJoints()), w(chain_->getNrOfJoints());
  opt_.resize(n_);
  w_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    const bool limited = std::isfinite(lim.lower(i)) && std::isfinite(lim.upper(i)) && lim.upper(i) > lim.lower(i);
    opt_(i) = limited ? 0.5 * (lim.lower(i) + lim.upper(i)) : 0.0;
    const double range = lim.upper(i) - lim.lower(i);
    w_(i) = limited ? 1.0 / (range * range) : 0.0;
    opt(static_cast<unsigned>(i)) = opt_(i);
    w(static_cast<unsigned>(i)) = w_(i);
  }
  ik_ = std::make_unique<KDL::ChainIkSolverVel_pinv_nso>(*chain_, opt, w, kEps, kMaxIter, params.nso_alpha);
}
KdlNso::~KdlNso() = default;

StepResult KdlNso::solve(const Problem& p, JointVec& qdot) {
  load(p);  // m = 3: (v, ω = 0), the orientation is held
  return finish(ik_->CartToJnt(q_, twist_, qdot_), qdot);
}

// ---------------------------------------------------------------------------------------------
// Catalog entries. Like dls, the peers ignore ξ±: the runner clamps θ at its position limits.

std::vector<ParamSpec> kdl_params() {
  const KdlParams d;
  return {text_param("base", d.base, "URDF link the chain starts at"),
          text_param("tip", d.tip, "URDF link the chain ends at (the flange)"),
          number_param("lambda", d.lambda, "", "kdl-wdls damping λ", above(0)),
          number_param("nso_alpha", d.nso_alpha, "", "kdl-nso null-space gain", at_least(0)),
          number_param("eps", 1e-5, "", "kdl-nr-jl, kdl-lma: KDL's stop tolerance on each component of the pose error", above(0)),
          number_param("lma_rotation_weight", 1.0, "", "kdl-lma: task weight of the rotation rows (KDL's default 0.01)", above(0)),
          integer_param("lma_maxiter", 500, "", "kdl-lma: iterations of one CartToJnt call (KDL's default)",
                        at_least(1).at_most(1000000))};
}

KdlParams kdl_params_of(const ParamSet& ps, const SolverContext& ctx) {
  if (ctx.urdf.empty())
    throw InputError("the KDL peers need the robot's URDF: the scenario needs a `urdf:` key (path relative to the scenario file)");
  KdlParams p;
  p.urdf = ctx.urdf;
  p.tip_offset = ctx.tip_offset;
  p.base = ps.text("base");
  p.tip = ps.text("tip");
  p.lambda = ps.number("lambda");
  p.nso_alpha = ps.number("nso_alpha");
  return p;
}

void check_chain_dof(const KdlParams& p, int chain_dof, const SolverContext& ctx) {
  if (ctx.dof != 0 && chain_dof != ctx.dof)
    throw ParamError("tip", "the chain '" + p.base + "' -> '" + p.tip + "' in " + p.urdf + " has " +
                                std::to_string(chain_dof) + " joints, the model " + std::to_string(ctx.dof));
}

namespace {

template <class Peer>
std::unique_ptr<Solver> make_peer(const ParamSet& ps, const SolverContext& ctx) {
  const KdlParams p = kdl_params_of(ps, ctx);
  auto peer = std::make_unique<Peer>(p);
  check_chain_dof(p, peer->dof(), ctx);
  return peer;
}

}  // namespace

std::span<const SolverEntry* const> kdl_solvers() {
  static const SolverEntry pinv{
      .name = "kdl-pinv",
      .description = "Orocos KDL ChainIkSolverVel_pinv (own Jacobian; m = 3 also holds the orientation), clamped",
      .takes_bounds = false, .kind = SolverKind::exact, .solves_qp = false, .section = "kdl", .params = kdl_params(),
      .make = make_peer<KdlPinv>, .step_ns = 22900};
  static const SolverEntry wdls{
      .name = "kdl-wdls", .description = "Orocos KDL ChainIkSolverVel_wdls, lambda, task weights for m = 3, clamped",
      .takes_bounds = false, .kind = SolverKind::damped, .solves_qp = false, .section = "kdl", .params = kdl_params(),
      .make = make_peer<KdlWdls>, .step_ns = 5300};
  static const SolverEntry nso{
      .name = "kdl-nso",
      .description = "Orocos KDL ChainIkSolverVel_pinv_nso, null space towards mid-range (m = 3 also holds the orientation), clamped",
      .takes_bounds = false, .kind = SolverKind::exact, .solves_qp = false, .section = "kdl", .params = kdl_params(),
      .make = make_peer<KdlNso>, .step_ns = 8200};
  static const std::array<const SolverEntry*, 3> list{&pinv, &wdls, &nso};
  return list;
}

}  // namespace ikb
