#pragma once
// Solvers by name: what `ikbench list` prints and what scenarios and --solver select. Lives in
// the runner because it also builds the KDL peers, which depend on Orocos KDL.
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "ikb/solvers/params.hpp"
#include "ikb/solvers/solver.hpp"

namespace ikb {

struct SolverInfo {
  std::string_view name;
  std::string_view description;
  bool takes_bounds;  // honours ξ± (eq. 10 / eq. 26); else the runner clamps θ at its limits
};

std::span<const SolverInfo> solver_catalog();
bool is_solver(std::string_view name);
// The catalog entry of a solver; throws InputError for an unknown name.
const SolverInfo& solver_info(std::string_view name);
// The solvers that honour ξ±, comma-separated.
std::string bounded_solver_names();
// "qp-pdnn, dls": for messages that list the valid choices.
std::string solver_names();
// Throws InputError naming the unknown solver and the valid ones.
std::unique_ptr<Solver> make_solver(std::string_view name, const SolverOptions& options);

}  // namespace ikb
