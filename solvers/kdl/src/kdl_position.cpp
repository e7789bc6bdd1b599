#include "ikb/kdl/kdl_position.hpp"

#include <array>
#include <cmath>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include "ikb/core/error.hpp"

namespace ikb {
namespace {

KDL::Frame to_kdl(const Frame& f) {
  return KDL::Frame(KDL::Rotation(f.R(0, 0), f.R(0, 1), f.R(0, 2), f.R(1, 0), f.R(1, 1), f.R(1, 2), f.R(2, 0),
                                  f.R(2, 1), f.R(2, 2)),
                    KDL::Vector(f.p.x(), f.p.y(), f.p.z()));
}

// The chain of the context's URDF with the `kdl` section's base and tip, checked against n.
KDL::Chain context_chain(const ParamSet& ps, const SolverContext& ctx) {
  const KdlParams p = kdl_params_of(ps, ctx);
  KDL::Chain chain = kdl_chain_from_urdf(p);
  check_chain_dof(p, static_cast<int>(chain.getNrOfJoints()), ctx);
  return chain;
}

class KdlPositionPeer : public PositionSolver {
 public:
  explicit KdlPositionPeer(KDL::Chain chain)
      : chain_(std::make_unique<KDL::Chain>(std::move(chain))),
        n_(static_cast<int>(chain_->getNrOfJoints())), q_(chain_->getNrOfJoints()), sol_(chain_->getNrOfJoints()) {}

 protected:
  void load(const JointVec& v, KDL::JntArray& a) const {
    for (int i = 0; i < n_; ++i) a(static_cast<unsigned>(i)) = v(i);
  }
  void store(const KDL::JntArray& a, JointVec& v) const {
    v.resize(n_);
    for (int i = 0; i < n_; ++i) v(i) = a(static_cast<unsigned>(i));
  }
  std::unique_ptr<KDL::Chain> chain_;  // KDL's solvers keep a reference: it must not move
  int n_;
  KDL::JntArray q_, sol_;
};

class KdlNrJl final : public KdlPositionPeer {
 public:
  KdlNrJl(KDL::Chain chain, double eps)
      : KdlPositionPeer(std::move(chain)), lo_(chain_->getNrOfJoints()), hi_(chain_->getNrOfJoints()), eps_(eps),
        fk_(*chain_), vel_(*chain_) {}
  std::string_view name() const override { return "kdl-nr-jl"; }
  PoseOutcome solve(const PoseQuery& q, JointVec& theta) override {
    if (!ik_ || q.lower != lower_ || q.upper != upper_) {  // limits change with the robot only
      lower_ = q.lower, upper_ = q.upper;
      load(q.lower, lo_);
      load(q.upper, hi_);
      ik_ = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(*chain_, lo_, hi_, fk_, vel_, 1, eps_);
    }
    const KDL::Frame target = to_kdl(q.target);
    load(q.seed, sol_);
    PoseOutcome out;
    int rc = -1;
    // TRAC-IK's ik_tests.cpp: do { q = sol; rc = CartToJnt(q, pose, sol); } while (rc < 0 && t < limit)
    do {
      q_ = sol_;
      rc = ik_->CartToJnt(q_, target, sol_);
      ++out.iterations;
    } while (rc < 0 && out.iterations < q.max_iterations && PoseClock::now() < q.deadline);
    out.converged = rc >= 0;
    store(sol_, theta);
    return out;
  }

 private:
  KDL::JntArray lo_, hi_;
  JointVec lower_, upper_;
  double eps_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainIkSolverVel_pinv vel_;
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> ik_;
};

class KdlLma final : public KdlPositionPeer {
 public:
  KdlLma(KDL::Chain chain, double eps, double rotation_weight, int maxiter)
      : KdlPositionPeer(std::move(chain)),
        ik_(*chain_, (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, rotation_weight, rotation_weight, rotation_weight).finished(),
            eps, maxiter) {}
  std::string_view name() const override { return "kdl-lma"; }
  PoseOutcome solve(const PoseQuery& q, JointVec& theta) override {
    load(q.seed, q_);
    const int rc = ik_.CartToJnt(q_, to_kdl(q.target), sol_);
    store(sol_, theta);
    return {rc >= 0, ik_.lastNrOfIter, 0};
  }

 private:
  KDL::ChainIkSolverPos_LMA ik_;
};

}  // namespace

std::span<const PositionSolverEntry* const> kdl_position_solvers() {
  static const PositionSolverEntry nr_jl{
      .name = "kdl-nr-jl",
      .description = "Orocos KDL ChainIkSolverPos_NR_JL (pinv Newton steps clamped at the limits), one iteration per call as TRAC-IK's benchmark runs it",
      .section = "kdl",
      .params = kdl_params(),
      .make = [](const ParamSet& ps, const SolverContext& ctx) -> std::unique_ptr<PositionSolver> {
        return std::make_unique<KdlNrJl>(context_chain(ps, ctx), ps.number("eps"));
      }};
  static const PositionSolverEntry lma{
      .name = "kdl-lma",
      .description = "Orocos KDL ChainIkSolverPos_LMA (Levenberg-Marquardt, no joint limits), one call of at most lma_maxiter iterations",
      .section = "kdl",
      .params = kdl_params(),
      .make = [](const ParamSet& ps, const SolverContext& ctx) -> std::unique_ptr<PositionSolver> {
        return std::make_unique<KdlLma>(context_chain(ps, ctx), ps.number("eps"), ps.number("lma_rotation_weight"),
                                        static_cast<int>(ps.integer("lma_maxiter")));
      }};
  static const std::array<const PositionSolverEntry*, 2> list{&nr_jl, &lma};
  return list;
}

}  // namespace ikb
