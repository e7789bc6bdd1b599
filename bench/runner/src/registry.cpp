#include "ikb/runner/registry.hpp"

#include <array>

#include "ikb/error.hpp"
#include "ikb/solvers/dls.hpp"
#include "ikb/solvers/qp_pdnn.hpp"

namespace ikb {
namespace {

constexpr std::array kCatalog{
    SolverInfo{"qp-pdnn", "min-kinetic-energy QP by Zhang's primal-dual neural network (eqs. 11-19)", true},
    SolverInfo{"dls", "damped least squares, clamped at the position limits (eq. 3)", false},
};

}  // namespace

std::span<const SolverInfo> solver_catalog() { return kCatalog; }

bool is_solver(std::string_view name) {
  for (const auto& s : kCatalog)
    if (s.name == name) return true;
  return false;
}

std::string solver_names() {
  std::string out;
  for (const auto& s : kCatalog) {
    if (!out.empty()) out += ", ";
    out += s.name;
  }
  return out;
}

std::unique_ptr<Solver> make_solver(std::string_view name, const SolverOptions& options) {
  if (name == "qp-pdnn") return std::make_unique<QpPdnn>(options.pdnn);
  if (name == "dls") return std::make_unique<Dls>(options.dls);
  throw InputError("unknown solver '" + std::string(name) + "'; valid: " + solver_names());
}

}  // namespace ikb
