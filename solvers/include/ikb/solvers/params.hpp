#pragma once
// Solver parameters: plain structs with the paper's defaults and a validate() that throws
// InputError naming the field (prefixed by `where`, e.g. "scenarios/f.yaml: solvers.dls.").
// Values are checked when a scenario is read, never inside the control loop.
#include <string>

namespace ikb {

enum class Integrator { euler, rk4 };

// qp-pdnn, eqs. 11-19.
struct PdnnParams {
  double gamma = 50.0;        // γ of eq. 17, 1/s (paper: 50)
  int iterations = 1;         // network integration steps per control step, each of length Δt
  Integrator integrator = Integrator::euler;  // eq. 19 (paper) or classic Runge-Kutta 4
  double dual_bound = 1e10;   // ṙ⁺ of eq. 12: "a very large number" bounding the dual part of u
  void validate(const std::string& where) const;
};

// dls, eq. 3.
struct DlsParams {
  double lambda = 0.02;       // damping λ, applied when σ_min < threshold
  double threshold = 0.02;    // smallest singular value of J below which J is "near singular"
  void validate(const std::string& where) const;
};

struct SolverOptions {
  PdnnParams pdnn;
  DlsParams dls;
  void validate(const std::string& where) const;
};

}  // namespace ikb
