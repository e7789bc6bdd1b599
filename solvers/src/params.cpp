#include "ikb/solvers/params.hpp"

#include <cmath>
#include <sstream>

#include "ikb/error.hpp"

namespace ikb {
namespace {

void require(bool ok, const std::string& where, const char* field, const char* allowed,
             double value) {
  if (ok) return;
  std::ostringstream msg;
  msg << where << field << ": must be " << allowed << ", got " << value;
  throw InputError(msg.str());
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

void PdnnParams::validate(const std::string& where) const {
  require(positive(gamma), where, "gamma", "a finite number > 0", gamma);
  require(iterations >= 1 && iterations <= 100000, where, "iterations", "an integer in [1, 100000]",
          iterations);
  require(positive(dual_bound), where, "dual_bound", "a finite number > 0", dual_bound);
}

void DlsParams::validate(const std::string& where) const {
  require(positive(lambda), where, "lambda", "a finite number > 0", lambda);
  require(std::isfinite(threshold) && threshold >= 0.0, where, "threshold", "a finite number >= 0",
          threshold);
}

void SolverOptions::validate(const std::string& where) const {
  pdnn.validate(where + "qp-pdnn.");
  dls.validate(where + "dls.");
}

}  // namespace ikb
