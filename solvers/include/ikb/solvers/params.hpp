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

// pinv, eq. 2: SVD pseudo-inverse; singular values below rank_tol · σ_max are cut.
struct PinvParams {
  double rank_tol = 1e-6;
  void validate(const std::string& where) const;
};

// transpose, eq. 4: θ̇ = α Jᵀ ṙ.
struct TransposeParams {
  double alpha = 1.0;         // gain α, rad/(s·m) per m/s of ṙ
  void validate(const std::string& where) const;
};

// rtk: LASA Robot ToolKit IKSubSolver (DESIGN.md): eigenvalue ratios λᵢ/λ₀ of (JW)ᵀ(JW).
struct RtkParams {
  double cut = 0.001;         // ratio below which a direction is dropped (rank cut)
  double fade = 0.005;        // ratio below which the inverse eigenvalue is faded linearly
  void validate(const std::string& where) const;
};

// nullspace-ke: θ̇ = J⁺ṙ − k (I − J⁺J) H J⁺ṙ, a null-space descent of ½θ̇ᵀHθ̇ (paper ref. [4]).
struct NullspaceParams {
  double gain = 1.0;          // k, dimensionless
  void validate(const std::string& where) const;
};

// qp-exact: dense active-set solution of eqs. 5, 6, 9.
struct QpExactParams {
  int max_iter = 50;          // active-set changes per control step
  double kkt_tol = 1e-10;     // KKT residual accepted as solved
  bool warm_start = true;     // start from the previous step's active set
  void validate(const std::string& where) const;
};

// kdl-pinv, kdl-wdls, kdl-nso: Orocos KDL velocity IK, on a chain built from the URDF.
struct KdlParams {
  std::string urdf;           // URDF file (resolved against the scenario file)
  std::string base = "base_link";
  std::string tip = "flange";
  double lambda = 0.02;       // kdl-wdls damping
  double nso_alpha = 0.25;    // kdl-nso null-space gain
  void validate(const std::string& where) const;
};

struct SolverOptions {
  PdnnParams pdnn;
  DlsParams dls;
  PinvParams pinv;
  TransposeParams transpose;
  RtkParams rtk;
  NullspaceParams nullspace;
  QpExactParams qp_exact;
  KdlParams kdl;
  void validate(const std::string& where) const;
};

}  // namespace ikb
