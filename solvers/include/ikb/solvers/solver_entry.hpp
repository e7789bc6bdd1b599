#pragma once
// One catalog entry per solver, written beside the solver (docs/design.md "Seams: a solver"):
// its name, what it is, the facts the runner and the contract suite need, its declared
// parameters (defaults, ranges, units: read and checked once by the scenario loader) and its
// factory. The in-house solvers are listed in src/solver_list.hpp, one line each.
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ikb/core/param_spec.hpp"
#include "ikb/solvers/solver.hpp"

namespace ikb {

// What "the task is met" means for the solver (the contract suite's tolerance).
enum class SolverKind {
  exact,    // Jθ̇ = ṙ whenever it is reachable inside the bounds (or J has full rank, unbounded)
  damped,   // Jθ̇ ≈ ṙ, off by the damping near singularities
  descent,  // θ̇ only reduces the task error (Jacobian transpose)
};

// Robot facts a factory may need, known when the run is set up.
struct SolverContext {
  int dof = 0;         // n, the arm's joints
  std::string urdf;    // the robot's URDF (scenario `urdf:`), "" if none; the KDL peers need it
  std::array<double, 3> tip_offset{0, 0, 0};  // the flange in the URDF tip link's frame, m (`ee_offset:`)
};

struct SolverEntry {
  std::string name;         // what scenarios and --solver select
  std::string description;  // one line, with the paper's equation
  // Honours ξ± (eq. 10 / eq. 26) itself; if false the runner clamps θ at its position limits
  // after integrating (the abrupt stop of the paper's Fig. 9).
  bool takes_bounds = false;
  SolverKind kind = SolverKind::exact;
  bool solves_qp = false;   // returns the minimiser of eqs. 5, 6, 9 (checked against qp-exact)
  // The `solver_params:` section it reads ("" = its name; the KDL peers share "kdl").
  std::string section{};  // ({}: a table may leave it out without -Wmissing-field-initializers)
  std::vector<ParamSpec> params;
  // Builds the solver from checked values; throws InputError / ParamError at set-up.
  std::unique_ptr<Solver> (*make)(const ParamSet& params, const SolverContext& context);
  // Cross-field checks the ranges cannot express (e.g. rtk's fade > cut), run by the scenario
  // loader on every section it reads; throws ParamError. nullptr: none.
  void (*check)(const ParamSet& params) = nullptr;
  // At most this many solve() calls on one unchanged problem before θ̇ is the solver's answer,
  // for the contract's task checks, which stop earlier once θ̇ stops changing (1; more for a
  // network that converges over control steps, as qp-pdnn).
  int settle_calls = 1;
  // Expected CPU time of one full control step with this solver (kinematics, Jacobian, eqs. 30
  // and 10, the solve), ns, on the reference machine of `ikb_micro --benchmark_filter=
  // FullControlStep`: weights the split of a sweep into shards (`--shard`). 0 = unknown (the
  // split assumes 1000).
  double step_ns = 0;

  const std::string& section_name() const { return section.empty() ? name : section; }
};

// The in-house solvers (Eigen only), in catalog order.
std::span<const SolverEntry* const> builtin_solvers();

}  // namespace ikb
